#include "hostmath/chessboard.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

namespace hostmath {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Candidate {
  Vec2 position;
  double response;
};

// Saddle strength: -det(Hessian) of the smoothed image, positive at X-junctions.
GreyImage saddle_response(const GreyImage& b) {
  GreyImage r(b.width, b.height);
  for (int y = 1; y + 1 < b.height; ++y)
    for (int x = 1; x + 1 < b.width; ++x) {
      double c = b.at(x, y);
      double ixx = b.at(x + 1, y) - 2 * c + b.at(x - 1, y);
      double iyy = b.at(x, y + 1) - 2 * c + b.at(x, y - 1);
      double ixy = (b.at(x + 1, y + 1) - b.at(x + 1, y - 1) - b.at(x - 1, y + 1) +
                    b.at(x - 1, y - 1)) / 4;
      r.at(x, y) = float(ixy * ixy - ixx * iyy);
    }
  return r;
}

// An X-junction seen on a ring around it: two bright and two dark arcs, point-symmetric.
bool looks_like_x_junction(const GreyImage& b, const Vec2& p, double radius) {
  constexpr int kSamples = 32;
  double v[kSamples];
  double lo = 1e300, hi = -1e300, mean = 0;
  for (int k = 0; k < kSamples; ++k) {
    double a = 2 * kPi * k / kSamples;
    v[k] = b.bilinear(p.x() + radius * std::cos(a), p.y() + radius * std::sin(a));
    lo = std::min(lo, v[k]);
    hi = std::max(hi, v[k]);
    mean += v[k];
  }
  mean /= kSamples;
  if (hi - lo < 0.08) return false;  // too little contrast for a board corner
  int transitions = 0;
  for (int k = 0; k < kSamples; ++k)
    transitions += (v[k] > mean) != (v[(k + 1) % kSamples] > mean);
  if (transitions != 4) return false;
  double same = 0, norm = 0;
  for (int k = 0; k < kSamples; ++k) {
    same += (v[k] - mean) * (v[(k + kSamples / 2) % kSamples] - mean);
    norm += (v[k] - mean) * (v[k] - mean);
  }
  return norm > 0 && same / norm > 0.3;
}

// The image lightly smoothed (sigma 1 px): what subpixel refinement and the square colour test
// read, the same at every detection scale.
GreyImage fine_smoothing(const GreyImage& image) { return gaussian_blur(image, 1.0); }

std::vector<Candidate> find_candidates(const GreyImage& image, const GreyImage& fine, double scale) {
  GreyImage b = gaussian_blur(image, scale);
  GreyImage r = saddle_response(b);
  float peak = *std::max_element(r.pixels.begin(), r.pixels.end());
  std::vector<Candidate> out;
  if (!(peak > 0)) return out;
  const int nms = std::max(2, int(std::lround(1.5 * scale)));
  const double ring = std::max(4.0, 3.0 * scale);
  const int margin = int(std::ceil(ring)) + 1;
  const float threshold = 0.01f * peak;
  for (int y = margin; y < image.height - margin; ++y)
    for (int x = margin; x < image.width - margin; ++x) {
      float v = r.at(x, y);
      if (v < threshold) continue;
      bool is_max = true;
      for (int dy = -nms; dy <= nms && is_max; ++dy)
        for (int dx = -nms; dx <= nms; ++dx)
          if ((dx || dy) && r.clamped(x + dx, y + dy) > v) {
            is_max = false;
            break;
          }
      if (!is_max || !looks_like_x_junction(b, Vec2(x, y), ring)) continue;
      Vec2 start(x, y);
      Vec2 refined = refine_corner(fine, start, int(std::ceil(ring)));
      if ((refined - start).norm() > ring / 2) continue;  // drifted off: not a clean junction
      out.push_back({refined, v});
    }
  // Merge duplicates (two maxima that refined onto one junction), keeping the stronger.
  std::sort(out.begin(), out.end(),
            [](const Candidate& a, const Candidate& c) { return a.response > c.response; });
  std::vector<Candidate> unique;
  for (const Candidate& c : out) {
    bool duplicate = false;
    for (const Candidate& u : unique)
      if ((u.position - c.position).norm() < ring / 2) duplicate = true;
    if (!duplicate) unique.push_back(c);
  }
  return unique;
}

// The grid grown from one seed: cell (i, j) -> candidate index.
using Cells = std::map<std::pair<int, int>, int>;

Cells grow_grid(const std::vector<Candidate>& c, int seed) {
  Cells cells;
  const Vec2 p0 = c[size_t(seed)].position;
  std::vector<int> by_distance(c.size());
  std::iota(by_distance.begin(), by_distance.end(), 0);
  std::sort(by_distance.begin(), by_distance.end(), [&](int a, int b) {
    return (c[size_t(a)].position - p0).squaredNorm() < (c[size_t(b)].position - p0).squaredNorm();
  });
  if (c.size() < 3) return cells;
  int na = by_distance[1];
  Vec2 u = c[size_t(na)].position - p0;
  int nb = -1;
  for (size_t k = 2; k < by_distance.size(); ++k) {
    Vec2 w = c[size_t(by_distance[k])].position - p0;
    double n = w.norm();
    if (n > 2 * u.norm()) break;
    double cosine = std::abs(w.dot(u)) / (n * u.norm());
    if (n > 0.5 * u.norm() && cosine < std::cos(50 * kPi / 180)) {
      nb = by_distance[k];
      break;
    }
  }
  if (nb < 0) return cells;
  Vec2 v = c[size_t(nb)].position - p0;
  std::vector<bool> used(c.size(), false);
  auto put = [&](int i, int j, int index) {
    cells[{i, j}] = index;
    used[size_t(index)] = true;
  };
  put(0, 0, seed);
  put(1, 0, na);
  put(0, 1, nb);
  auto at = [&](int i, int j) -> const Vec2* {
    auto it = cells.find({i, j});
    return it == cells.end() ? nullptr : &c[size_t(it->second)].position;
  };
  const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (bool grew = true; grew;) {
    grew = false;
    Cells snapshot = cells;
    for (const auto& [cell, index] : snapshot) {
      (void)index;
      auto [i, j] = cell;
      for (const auto& s : steps) {
        int ti = i + s[0], tj = j + s[1];
        if (cells.count({ti, tj})) continue;
        const Vec2& here = *at(i, j);
        Vec2 step;
        if (const Vec2* back = at(i - s[0], j - s[1])) {
          step = here - *back;  // continue the line (handles perspective foreshortening)
        } else {
          // Borrow the step from a neighbouring parallel line, else the seed's.
          step = s[0] ? Vec2(u * s[0]) : Vec2(v * s[1]);
          for (int side : {-1, 1}) {
            int oi = i + (s[0] ? 0 : side), oj = j + (s[0] ? side : 0);
            const Vec2* a = at(oi, oj);
            const Vec2* b = at(oi + s[0], oj + s[1]);
            if (a && b) {
              step = *b - *a;
              break;
            }
          }
        }
        Vec2 predicted = here + step;
        double best = 0.3 * step.norm();
        int found = -1;
        for (size_t k = 0; k < c.size(); ++k) {
          if (used[k]) continue;
          double d = (c[k].position - predicted).norm();
          if (d < best) best = d, found = int(k);
        }
        if (found >= 0) {
          put(ti, tj, found);
          grew = true;
        }
      }
    }
  }
  return cells;
}

struct GridAttempt {
  std::vector<Vec2> corners;  // complete and ordered when the board was found
  int best_found = 0;         // the largest partial grid, for the error message
};

double square_brightness(const GreyImage& b, const std::vector<Vec2>& g, int columns, int c,
                         int r) {
  Vec2 centre = (g[size_t(r * columns + c)] + g[size_t(r * columns + c + 1)] +
                 g[size_t((r + 1) * columns + c)] + g[size_t((r + 1) * columns + c + 1)]) / 4;
  return b.bilinear(centre.x(), centre.y());
}

GridAttempt assemble_board(const GreyImage& fine, const std::vector<Candidate>& candidates,
                           BoardSize board) {
  GridAttempt attempt;
  const int wanted = board.columns * board.rows;
  // Strong candidates make the best seeds; a handful is enough.
  int seeds = std::min<int>(int(candidates.size()), 12);
  for (int seed = 0; seed < seeds; ++seed) {
    Cells cells = grow_grid(candidates, seed);
    attempt.best_found = std::max(attempt.best_found, int(cells.size()));
    if (int(cells.size()) < wanted) continue;
    // The grid may have leaked past the board's edge onto stray junctions (a striped shirt, a
    // keyboard): the board is the one fully filled window of its size.
    int imin = 1 << 30, imax = -(1 << 30), jmin = 1 << 30, jmax = -(1 << 30);
    for (const auto& [cell, index] : cells) {
      (void)index;
      imin = std::min(imin, cell.first), imax = std::max(imax, cell.first);
      jmin = std::min(jmin, cell.second), jmax = std::max(jmax, cell.second);
    }
    int windows = 0, wi = 0, wj = 0;
    bool transposed = false;
    for (bool t : {false, true}) {
      int ni = t ? board.rows : board.columns, nj = t ? board.columns : board.rows;
      if (t && board.rows == board.columns) break;
      for (int i0 = imin; i0 + ni - 1 <= imax; ++i0)
        for (int j0 = jmin; j0 + nj - 1 <= jmax; ++j0) {
          int filled = 0;
          for (int i = i0; i < i0 + ni; ++i)
            for (int j = j0; j < j0 + nj; ++j) filled += int(cells.count({i, j}));
          if (filled == wanted) ++windows, wi = i0, wj = j0, transposed = t;
        }
    }
    if (windows != 1) continue;
    std::vector<Vec2> g(static_cast<size_t>(wanted));
    for (const auto& [cell, index] : cells) {
      int i = cell.first - wi, j = cell.second - wj;
      int col = transposed ? j : i, row = transposed ? i : j;
      if (col < 0 || row < 0 || col >= board.columns || row >= board.rows) continue;
      g[size_t(row * board.columns + col)] = candidates[size_t(index)].position;
    }
    // Right-handed in the image: flip the rows if column x row points out of the image.
    Vec2 a = g[1] - g[0], b = g[size_t(board.columns)] - g[0];
    if (a.x() * b.y() - a.y() * b.x() < 0)
      for (int r = 0; r < board.rows / 2; ++r)
        for (int col = 0; col < board.columns; ++col)
          std::swap(g[size_t(r * board.columns + col)],
                    g[size_t((board.rows - 1 - r) * board.columns + col)]);
    // Corner 0's diagonal square dark; the 180-degree turn keeps handedness.
    if (board.columns > 2 &&
        square_brightness(fine, g, board.columns, 0, 0) >
            square_brightness(fine, g, board.columns, 1, 0))
      std::reverse(g.begin(), g.end());
    attempt.corners = std::move(g);
    return attempt;
  }
  return attempt;
}

// The assembled board's corners refined again in a window sized by the board itself (up to
// 11 px either side, cornerSubPix's usual window, and under half the distance to the nearest
// corner): the detection window (4 px at the finest scale) sees too few gradient pixels for
// the last tenth of a pixel. A corner that would drift by more than a pixel keeps its place.
std::vector<Vec2> refine_board(const GreyImage& fine, std::vector<Vec2> corners, BoardSize board) {
  const std::vector<Vec2> detected = corners;
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.columns; ++c) {
      size_t k = size_t(r * board.columns + c);
      double nearest = 1e9;
      for (auto [dc, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        int cc = c + dc, rr = r + dr;
        if (cc < 0 || rr < 0 || cc >= board.columns || rr >= board.rows) continue;
        nearest = std::min(nearest, (detected[size_t(rr * board.columns + cc)] - detected[k]).norm());
      }
      int half = std::clamp(int(0.4 * nearest), 4, 11);
      int margin = half + 2;
      const Vec2& p = detected[k];
      if (p.x() < margin || p.y() < margin || p.x() > fine.width - 1 - margin || p.y() > fine.height - 1 - margin)
        continue;
      Vec2 q = refine_corner(fine, p, half);
      if ((q - p).norm() <= 1.0) corners[k] = q;
    }
  return corners;
}

}  // namespace

Vec2 refine_corner(const GreyImage& smoothed, const Vec2& start, int half_window) {
  Vec2 p = start;
  const double sigma = half_window / 2.0 + 0.5;
  for (int iteration = 0; iteration < 40; ++iteration) {
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Vec2 rhs = Vec2::Zero();
    for (int dy = -half_window; dy <= half_window; ++dy)
      for (int dx = -half_window; dx <= half_window; ++dx) {
        double qx = p.x() + dx, qy = p.y() + dy;
        double gx = (smoothed.bilinear(qx + 1, qy) - smoothed.bilinear(qx - 1, qy)) / 2;
        double gy = (smoothed.bilinear(qx, qy + 1) - smoothed.bilinear(qx, qy - 1)) / 2;
        double w = std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma));
        Eigen::Matrix2d gg;
        gg << gx * gx, gx * gy, gx * gy, gy * gy;
        A += w * gg;
        rhs += w * gg * Vec2(qx, qy);
      }
    if (std::abs(A.determinant()) < 1e-12) return p;
    Vec2 next = A.inverse() * rhs;
    double moved = (next - p).norm();
    p = next;
    if (moved < 1e-3) break;
  }
  return p;
}

std::vector<Vec2> chessboard_corner_candidates(const GreyImage& image, double scale) {
  std::vector<Vec2> out;
  for (const Candidate& c : find_candidates(image, fine_smoothing(image), scale))
    out.push_back(c.position);
  return out;
}

Result<std::vector<Vec2>> find_chessboard_corners(const GreyImage& image, BoardSize board,
                                                  const ChessboardOptions& options) {
  if (board.columns < 2 || board.rows < 2)
    return Error{"a chessboard needs at least 2x2 inner corners"};
  if (image.width < 16 || image.height < 16 ||
      image.pixels.size() != size_t(image.width) * size_t(image.height))
    return Error{"image too small (or its size does not match its pixels)"};
  const int wanted = board.columns * board.rows;
  const GreyImage fine = fine_smoothing(image);
  int most_candidates = 0, best_grid = 0;
  for (double scale : options.scales) {
    std::vector<Candidate> candidates = find_candidates(image, fine, scale);
    most_candidates = std::max(most_candidates, int(candidates.size()));
    if (int(candidates.size()) < wanted) continue;
    GridAttempt attempt = assemble_board(fine, candidates, board);
    best_grid = std::max(best_grid, attempt.best_found);
    if (!attempt.corners.empty()) return refine_board(fine, attempt.corners, board);
  }
  std::string size = std::to_string(board.columns) + "x" + std::to_string(board.rows);
  if (most_candidates < wanted)
    return Error{"no " + size + " chessboard: only " + std::to_string(most_candidates) +
                 " corner-like points (is the whole board in view and in focus?)"};
  return Error{"no " + size + " chessboard: the largest grid of corners had " +
               std::to_string(best_grid) + " of " + std::to_string(wanted) +
               " (board partly out of view, occluded, or of another size)"};
}

std::vector<Vec3> chessboard_object_points(BoardSize board, double square_size) {
  std::vector<Vec3> points;
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.columns; ++c) points.emplace_back(c * square_size, r * square_size, 0);
  return points;
}

}  // namespace hostmath
