// The picture that shows a rectification worked (the thesis's figure 7.11): both rectified
// images side by side with evenly spaced rows drawn across, and features matched between them
// joined by lines, which lie along the rows when the rectification is right. The vertical
// disparity of the matches is measured to a fraction of a pixel and written into the picture.
#pragma once

#include <cstddef>
#include <vector>

#include "hostmath/camera.h"
#include "runtime/image.h"

namespace vision {

struct RowMatch {
  hostmath::Vec2 left, right;  // pixels of each rectified image
  double correlation = 0;
};

struct RowCheck {
  std::vector<RowMatch> matches;
  // |y_right - y_left| over the matches, pixels. The median says where the rows are; the mean
  // and the max also count the few matches that paired the wrong features.
  double mean_dy = 0, median_dy = 0, max_dy = 0;
};

// Shi-Tomasi corners matched by two-way normalised cross-correlation within a band of rows
// (|dy| <= max_dy) and positive disparity; each match's right position refined to a quarter
// pixel and then by a parabola through the correlations (a match whose best correlation lies on
// the edge of the refinement window is dropped: its peak is not where the corners put it).
RowCheck check_rows(const rt::Image& left, const rt::Image& right, double max_dy = 4.0);

// The proof picture (RGB): a title band, then left | right.
rt::Image rectification_proof(const rt::Image& left, const rt::Image& right, const RowCheck& check);

}  // namespace vision
