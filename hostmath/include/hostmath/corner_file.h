// fx9's corner file: chessboard corners of stereo views, so a calibration can be rerun, checked
// or fed from another detector. Text, '#' starts a comment, blank lines are ignored:
//
//   fx9-corners 1
//   board 9 6 25            inner corners per row, rows, square size (any unit: T comes out in it)
//   image-size 640 480
//   view left01.jpg right01.jpg      one block per stereo view (names are informational)
//   244.41 94.13 127.87 110.34       columns * rows lines: x1 y1 x2 y2, in board order
//   ...
//
// Board order is row-major from the board's corner 0 (see chessboard.h), the same in both images.
#pragma once

#include <string>
#include <vector>

#include "hostmath/chessboard.h"
#include "hostmath/rectify.h"

namespace hostmath {

struct CornerFile {
  BoardSize board;
  double square_size = 1;
  ImageSize size;
  std::vector<std::string> names1, names2;
  std::vector<std::vector<Vec2>> first, second;  // per view, board order
};

// Fails with "path:line: error: message".
Result<CornerFile> parse_corner_file(const std::string& text, const std::string& path);
Result<CornerFile> read_corner_file(const std::string& path);
std::string format_corner_file(const CornerFile& corners);
// Atomic; returns "" or the error.
std::string write_corner_file(const std::string& path, const CornerFile& corners);

}  // namespace hostmath
