#include "vision/rectification_proof.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hostmath/matching.h"
#include "vision/canvas.h"
#include "vision/chessboard_calibration.h"

namespace vision {

namespace {

constexpr int kHalfWindow = 7;
constexpr int kBand = 34;  // title band height, pixels

// The right-image position near `guess` whose window correlates best with the left one's.
// Fails (correlation -2) when the best lies on the edge of the +-1 px window.
hostmath::Vec2 refine(const hostmath::GreyImage& l, const hostmath::Vec2& pl,
                      const hostmath::GreyImage& r, hostmath::Vec2 guess, double& correlation) {
  const double step = 0.25;
  auto ncc = [&](double dx, double dy) {
    return hostmath::window_correlation(l, pl, r, guess + hostmath::Vec2(dx, dy), kHalfWindow);
  };
  double best = ncc(0, 0), bx = 0, by = 0;
  for (int iy = -4; iy <= 4; ++iy)
    for (int ix = -4; ix <= 4; ++ix) {
      double c = ncc(ix * step, iy * step);
      if (c > best) best = c, bx = ix * step, by = iy * step;
    }
  if (std::abs(bx) >= 1.0 || std::abs(by) >= 1.0) {
    correlation = -2;
    return guess;
  }
  double ox = hostmath::parabola_peak(ncc(bx - step, by), best, ncc(bx + step, by)) * step;
  double oy = hostmath::parabola_peak(ncc(bx, by - step), best, ncc(bx, by + step)) * step;
  correlation = best;
  return guess + hostmath::Vec2(bx + ox, by + oy);
}

}  // namespace

RowCheck check_rows(const rt::Image& left, const rt::Image& right, double max_dy) {
  RowCheck out;
  hostmath::GreyImage l = to_grey(left), r = to_grey(right);
  auto corners_l = hostmath::detect_corners(l, 600, 8);
  auto corners_r = hostmath::detect_corners(r, 600, 8);
  hostmath::MatchOptions options;
  options.half_window = kHalfWindow;
  options.min_correlation = 0.9;
  options.max_dy = max_dy;
  options.min_dx = -0.5 * l.width;  // right x = left x - disparity, disparity >= 0
  options.max_dx = 2;
  options.min_margin = 0.02;
  std::vector<double> dys;  // |dy| of each match
  for (const auto& m : hostmath::match_corners_ncc(l, corners_l, r, corners_r, options)) {
    RowMatch rm;
    rm.left = corners_l[size_t(m.first)];
    rm.right = refine(l, rm.left, r, corners_r[size_t(m.second)], rm.correlation);
    if (rm.correlation < options.min_correlation) continue;
    dys.push_back(std::abs(rm.right.y() - rm.left.y()));
    out.max_dy = std::max(out.max_dy, dys.back());
    out.matches.push_back(rm);
  }
  if (dys.empty()) return out;
  for (double dy : dys) out.mean_dy += dy;
  out.mean_dy /= double(dys.size());
  std::nth_element(dys.begin(), dys.begin() + long(dys.size() / 2), dys.end());
  out.median_dy = dys[dys.size() / 2];
  return out;
}

rt::Image rectification_proof(const rt::Image& left, const rt::Image& right,
                              const RowCheck& check) {
  const double w = left.width;
  Canvas canvas(left.width + right.width, std::max(left.height, right.height) + kBand,
                {0.08, 0.08, 0.1});
  canvas.paste(left, 0, kBand);
  canvas.paste(right, int(left.width), kBand);
  // Rows every 1/16 of the height, across both images.
  for (int k = 1; k < 16; ++k) {
    double y = kBand + k * (left.height / 16.0);
    canvas.line(0, y, canvas.width() - 1, y, {0.2, 0.9, 1.0, 0.55}, 1.0);
  }
  canvas.line(w - 0.5, kBand, w - 0.5, canvas.height() - 1, {1, 1, 1, 0.8}, 1.0);
  // Matches: green within half a pixel of the row, yellow within one, red beyond.
  for (const RowMatch& m : check.matches) {
    double dy = std::abs(m.right.y() - m.left.y());
    Colour c = dy <= 0.5   ? Colour{0.2, 1.0, 0.3, 0.9}
               : dy <= 1.0 ? Colour{1.0, 0.9, 0.1, 0.9}
                           : Colour{1.0, 0.2, 0.2, 0.9};
    hostmath::Vec2 a = m.left + hostmath::Vec2(0, kBand), b = m.right + hostmath::Vec2(w, kBand);
    canvas.line(a.x(), a.y(), b.x(), b.y(), c, 1.0);
    canvas.circle(a.x(), a.y(), 3, c, 1.5);
    canvas.circle(b.x(), b.y(), 3, c, 1.5);
  }
  char title[200];
  if (check.matches.empty())
    std::snprintf(title, sizeof title,
                  "rectified left | right: no feature matched within the row band");
  else
    std::snprintf(title, sizeof title,
                  "rectified left | right: %zu matches, vertical disparity median %.2f px, mean "
                  "%.2f px, max %.2f px",
                  check.matches.size(), check.median_dy, check.mean_dy, check.max_dy);
  canvas.text(8, 23, title, {1, 1, 1}, 16);
  return canvas.image();
}

}  // namespace vision
