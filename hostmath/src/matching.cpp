#include "hostmath/matching.h"

#include <algorithm>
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

std::vector<Vec2> detect_corners(const GreyImage& image, int max_corners, double min_distance,
                                 double sigma, int border) {
  const int w = image.width, h = image.height;
  GreyImage xx(w, h), yy(w, h), xy(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float gx = (image.clamped(x + 1, y) - image.clamped(x - 1, y)) / 2;
      float gy = (image.clamped(x, y + 1) - image.clamped(x, y - 1)) / 2;
      xx.at(x, y) = gx * gx, yy.at(x, y) = gy * gy, xy.at(x, y) = gx * gy;
    }
  xx = gaussian_blur(xx, sigma), yy = gaussian_blur(yy, sigma), xy = gaussian_blur(xy, sigma);
  struct Scored {
    float score;
    int x, y;
  };
  std::vector<Scored> peaks;
  GreyImage response(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float a = xx.at(x, y), b = xy.at(x, y), c = yy.at(x, y);
      response.at(x, y) = (a + c) / 2 - std::sqrt((a - c) * (a - c) / 4 + b * b);
    }
  for (int y = border; y < h - border; ++y)
    for (int x = border; x < w - border; ++x) {
      float v = response.at(x, y);
      bool is_max = v > 0;
      for (int dy = -1; dy <= 1 && is_max; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if ((dx || dy) && response.at(x + dx, y + dy) >= v) is_max = false;
      if (is_max) peaks.push_back({v, x, y});
    }
  std::sort(peaks.begin(), peaks.end(), [](const Scored& a, const Scored& b) { return a.score > b.score; });
  std::vector<Vec2> out;
  for (const Scored& p : peaks) {
    if (int(out.size()) >= max_corners) break;
    Vec2 q(p.x, p.y);
    bool far_enough = true;
    for (const Vec2& o : out)
      if ((o - q).norm() < min_distance) {
        far_enough = false;
        break;
      }
    if (far_enough) out.push_back(q);
  }
  return out;
}

double parabola_peak(double before, double centre, double after) {
  double curvature = before - 2 * centre + after;
  if (curvature >= 0) return 0;
  return std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5);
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
  std::vector<double> second12(corners1.size(), kNoMatch);
  for (size_t i = 0; i < corners1.size(); ++i)
    for (size_t j = 0; j < corners2.size(); ++j) {
      if (!allowed(i, j)) continue;
      double s = dot(w1[i], w2[j]);
      if (s > score12[i]) second12[i] = score12[i], score12[i] = s, best12[i] = int(j);
      else if (s > second12[i]) second12[i] = s;
      if (s > score21[j]) score21[j] = s, best21[j] = int(i);
    }
  std::vector<CornerMatch> out;
  for (size_t i = 0; i < corners1.size(); ++i) {
    int j = best12[i];
    if (j >= 0 && best21[size_t(j)] == int(i) && score12[i] >= o.min_correlation &&
        score12[i] - second12[i] >= o.min_margin)
      out.push_back({int(i), j, score12[i]});
  }
  return out;
}

}  // namespace hostmath
