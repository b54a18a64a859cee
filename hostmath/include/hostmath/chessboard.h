// Chessboard inner-corner detection on the host (calibration is offline work): saddle points of
// the smoothed image, confirmed by the X-junction's alternating ring, ordered into the board's
// grid by growing it from a seed corner, refined to subpixel accuracy.
//
// Order: corners[row * columns + column]; columns run along the board's longer side when it has
// one (the given BoardSize), the grid is right-handed in the image (column direction x row
// direction points into the image, like x right / y down), and corner 0 is the one whose
// diagonal square is dark. Boards with columns + rows odd (e.g. 9x6) are unambiguous under all
// of these, so left and right views of one board get the same labels.
#pragma once

#include <string>
#include <vector>

#include "hostmath/camera.h"
#include "hostmath/grey_image.h"

namespace hostmath {

struct BoardSize {
  int columns = 9, rows = 6;  // inner corners
};

struct ChessboardOptions {
  // Smoothing scales (px) tried in order; the first that yields the whole board wins.
  std::vector<double> scales = {1.5, 2.5, 3.5, 1.0};
};

// Fails with the reason (too few corners found, a partial grid, an image too small).
Result<std::vector<Vec2>> find_chessboard_corners(const GreyImage& image, BoardSize board,
                                                  const ChessboardOptions& options = {});

// Saddle-point candidates (before grid ordering), for diagnostics and tests.
std::vector<Vec2> chessboard_corner_candidates(const GreyImage& image, double scale);

// Iterative subpixel refinement of a corner (the gradient at every window pixel is orthogonal to
// the vector from the corner to it; as OpenCV's cornerSubPix). Returns the start unchanged when
// the window has no structure.
Vec2 refine_corner(const GreyImage& smoothed, const Vec2& start, int half_window);

// The board's corners in board coordinates (z = 0), in the detector's order.
std::vector<Vec3> chessboard_object_points(BoardSize board, double square_size);

}  // namespace hostmath
