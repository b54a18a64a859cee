// Corner matching as in the thesis's section 5.4: a window around each corner of image 1 is
// compared by normalized cross-correlation with the windows around candidate corners of image 2;
// a pair is accepted only when each is the other's best match (the two-way check) and the
// correlation is high enough.
#pragma once

#include <vector>

#include "hostmath/camera.h"
#include "hostmath/grey_image.h"

namespace hostmath {

struct MatchOptions {
  int half_window = 7;         // windows of (2 h + 1)^2 pixels
  double min_correlation = 0.8;
  // Search region of a corner's partner, relative to its position: x2 - x1 in
  // [min_dx, max_dx], |y2 - y1| <= max_dy (a rectified pair: max_dy of a few pixels).
  double min_dx = -1e9, max_dx = 1e9, max_dy = 1e9;
  // Uniqueness: the best partner's correlation must beat the second best candidate's by this
  // much (repetitive texture such as a chessboard offers several near-equal partners).
  double min_margin = 0;
};

struct CornerMatch {
  int first = 0, second = 0;  // indices into the two corner lists
  double correlation = 0;
};

// Corners to match (Shi and Tomasi, "Good features to track", 1994): local maxima of the
// structure tensor's smaller eigenvalue (gradients smoothed over `sigma`), strongest first, at
// least `min_distance` px apart, at most `max_corners`, none within `border` px of the edge.
std::vector<Vec2> detect_corners(const GreyImage& image, int max_corners, double min_distance,
                                 double sigma = 1.5, int border = 8);

// Windows that leave the image or have no contrast never match.
std::vector<CornerMatch> match_corners_ncc(const GreyImage& image1, const std::vector<Vec2>& corners1,
                                           const GreyImage& image2, const std::vector<Vec2>& corners2,
                                           const MatchOptions& options = {});

// Sub-pixel peak of three samples at -1, 0, 1: the offset of the parabola's apex, clamped to
// [-0.5, 0.5]; 0 when they do not curve downwards (no maximum).
double parabola_peak(double before, double centre, double after);

// NCC in [-1, 1] of the windows around p1 and p2 (bilinear samples); -2 when a window leaves
// the image or is flat.
double window_correlation(const GreyImage& image1, const Vec2& p1, const GreyImage& image2,
                          const Vec2& p2, int half_window);

}  // namespace hostmath
