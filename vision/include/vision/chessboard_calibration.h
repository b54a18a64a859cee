// Chessboard detection over stereo image pairs and the stereo calibration it leads to (host
// detector and calibration from hostmath): what fx9 calibrate does, and what fx9 preprocess and
// fx9 bench do first when given no calibration (the bundled pairs).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "hostmath/calibration_io.h"
#include "hostmath/corner_file.h"
#include "runtime/image.h"

namespace vision {

// Detects `board` in every pair of `images` (LEFT RIGHT LEFT RIGHT ...) into `out`; a view where
// either image shows no board is skipped with a line on `log`, each kept view gets a line too.
// Returns "" or the error (unreadable image, sizes that differ).
std::string detect_board_pairs(const std::vector<std::string>& images, hostmath::BoardSize board,
                               double square_size, hostmath::CornerFile& out, std::ostream& log);

// The stereo calibration of detected corners and its rectification (at least 3 views).
hostmath::Result<hostmath::StereoCalibrationFile> calibrate_corners(
    const hostmath::CornerFile& corners);

// The stereo calibration of the 13 chessboard pairs bundled in fx9's data/ folder, `data_dir`
// (opencv-doc's left/right 01..14 without 10: 9x6 inner corners, 25 mm squares); fails when
// they are not there.
hostmath::Result<hostmath::StereoCalibrationFile> calibrate_bundled_pairs(
    const std::string& data_dir);

// An image file as a grey image for the host-side detectors.
hostmath::GreyImage to_grey(const rt::Image& image);

}  // namespace vision
