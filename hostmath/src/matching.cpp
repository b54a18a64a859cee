#include "hostmath/matching.h"

#include <cmath>

namespace hostmath {

namespace {

constexpr double kNoMatch = -2.0;

bool window_inside(const GreyImage& image, const Vec2& p, int h) {
  return p.x() - h >= 0 && p.y() - h >= 0 && p.x() + h + 1 < image.width &&
         p.y() + h + 1 < image.height;
}

// The window's samples, zero-mean and unit norm; empty when it leaves the image or is flat.
std::vector<double> normalized_window(const GreyImage& image, const Vec2& p, int h) {
  std::vector<double> w;
  if (!window_inside(image, p, h)) return w;
  w.reserve(size_t((2 * h + 1) * (2 * h + 1)));
  double mean = 0;
  for (int dy = -h; dy <= h; ++dy)
    for (int dx = -h; dx <= h; ++dx) {
      w.push_back(image.bilinear(p.x() + dx, p.y() + dy));
      mean += w.back();
    }
  mean /= double(w.size());
  double norm = 0;
  for (double& v : w) v -= mean, norm += v * v;
  if (norm < 1e-12) return {};
  norm = std::sqrt(norm);
  for (double& v : w) v /= norm;
  return w;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return kNoMatch;
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

double window_correlation(const GreyImage& image1, const Vec2& p1, const GreyImage& image2,
                          const Vec2& p2, int half_window) {
  return dot(normalized_window(image1, p1, half_window), normalized_window(image2, p2, half_window));
}

std::vector<CornerMatch> match_corners_ncc(const GreyImage& image1, const std::vector<Vec2>& corners1,
                                           const GreyImage& image2, const std::vector<Vec2>& corners2,
                                           const MatchOptions& o) {
  std::vector<std::vector<double>> w1, w2;
  for (const Vec2& p : corners1) w1.push_back(normalized_window(image1, p, o.half_window));
  for (const Vec2& p : corners2) w2.push_back(normalized_window(image2, p, o.half_window));
  auto allowed = [&](size_t i, size_t j) {
    Vec2 d = corners2[j] - corners1[i];
    return d.x() >= o.min_dx && d.x() <= o.max_dx && std::abs(d.y()) <= o.max_dy;
  };
  // Score matrix over allowed pairs; best partner in each direction.
  std::vector<int> best12(corners1.size(), -1), best21(corners2.size(), -1);
  std::vector<double> score12(corners1.size(), kNoMatch), score21(corners2.size(), kNoMatch);
  for (size_t i = 0; i < corners1.size(); ++i)
    for (size_t j = 0; j < corners2.size(); ++j) {
      if (!allowed(i, j)) continue;
      double s = dot(w1[i], w2[j]);
      if (s > score12[i]) score12[i] = s, best12[i] = int(j);
      if (s > score21[j]) score21[j] = s, best21[j] = int(i);
    }
  std::vector<CornerMatch> out;
  for (size_t i = 0; i < corners1.size(); ++i) {
    int j = best12[i];
    if (j >= 0 && best21[size_t(j)] == int(i) && score12[i] >= o.min_correlation)
      out.push_back({int(i), j, score12[i]});
  }
  return out;
}

}  // namespace hostmath
