// The rectification pieces of fx9::vision: the pictures (cairo, no GL), and the stereo
// rectifier on the real chessboard pairs through OSMesa, checked by what rectification is for:
// corners of the same board land on the same row.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>

#include "hostmath/chessboard.h"
#include "render_fixture.h"
#include "runtime/renderer.h"
#include "stereo_data.h"
#include "vision/canvas.h"
#include "vision/chessboard_calibration.h"
#include "vision/copy_floor.h"
#include "vision/gl_rectifier.h"
#include "vision/rectification_proof.h"
#include "vision/stereo_rectifier.h"

namespace {

using namespace vision;

TEST(Canvas, DrawsLinesAndText) {
  Canvas c(120, 40, {0, 0, 0});
  c.line(0, 5, 119, 5, {1, 0, 0});
  c.text(4, 30, "fx9 0.25 px", {1, 1, 1}, 16);
  rt::Image img = c.image();
  EXPECT_GT(img.at(60, 5, 0), 0.9f);  // the line, red, on its row
  EXPECT_LT(img.at(60, 5, 1), 0.1f);
  EXPECT_EQ(img.at(60, 15, 0), 0.0f);
  int lit = 0;  // the text: a font was found and drew something
  for (uint32_t y = 16; y < 40; ++y)
    for (uint32_t x = 0; x < 120; ++x) lit += img.at(x, y, 1) > 0.5f;
  EXPECT_GT(lit, 60);
}

class Rectifier : public fx9_test::OSMesaTest {
 protected:
  void SetUp() override {
    fx9_test::OSMesaTest::SetUp();
    calibration_.stereo = fx9test::stereo_calibration();
    auto r = hostmath::rectify_calibrated(calibration_.stereo);
    ASSERT_TRUE(r.ok()) << r.error();
    calibration_.rectification = *r;
  }
  // The rectified pair of view `id` ("01"), left and right.
  void rectify(RectifyMode mode, const std::string& id, rt::Image out[2]) {
    std::string e;
    auto r = StereoRectifier::create(*renderer_, FX9_EFFECTS_DIR, calibration_, mode, e);
    ASSERT_TRUE(r) << e;
    for (int k = 0; k < 2; ++k) {
      rt::Image raw;
      std::string path = fx9test::data_path((k == 0 ? "left" : "right") + id + ".jpg");
      ASSERT_EQ(rt::read_image(path, raw), "");
      ASSERT_EQ(r->upload(k, raw), "");
      ASSERT_EQ(r->render(k), "");
      out[k] = r->read_back(k);
    }
  }
  hostmath::StereoCalibrationFile calibration_;
};

// Grey levels (of the 8-bit targets) by which b differs from a where `keep` holds: the largest,
// the mean and the fraction of values more than one level apart.
struct Difference {
  long max_levels = 0;
  double mean_levels = 0, beyond_one = 0;
};
Difference grey_difference(const rt::Image& a, const rt::Image& b, const std::vector<bool>& keep) {
  Difference d;
  size_t n = 0;
  for (size_t i = 0; i < a.data.size(); ++i) {
    if (!keep[i / a.channels]) continue;
    long levels = std::labs(std::lround(a.data[i] * 255.0f) - std::lround(b.data[i] * 255.0f));
    d.max_levels = std::max(d.max_levels, levels);
    d.mean_levels += double(levels);
    d.beyond_one += levels > 1;
    ++n;
  }
  d.mean_levels /= double(n), d.beyond_one /= double(n);
  return d;
}

// Rectified pixels whose undistorted source lies inside the image (one pixel in): only there
// does the two-pass way, which keeps the undistorted image at the original size, see anything.
std::vector<bool> inside_undistorted(const hostmath::StereoCalibrationFile& c, int camera) {
  hostmath::Mat3 H = camera == 0 ? c.rectification.rectified_to_original1()
                                 : c.rectification.rectified_to_original2();
  int w = c.stereo.first.size.width, h = c.stereo.first.size.height;
  std::vector<bool> keep(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      hostmath::Vec2 q = (H * hostmath::Vec3(x, y, 1)).hnormalized();
      keep[size_t(y) * size_t(w) + size_t(x)] =
          q.x() >= 1 && q.y() >= 1 && q.x() <= w - 2 && q.y() <= h - 2;
    }
  return keep;
}

TEST_F(Rectifier, TheThreeWaysAgree) {
  rt::Image fused[2], map[2], two_pass[2];
  rectify(RectifyMode::Fused, "01", fused);
  rectify(RectifyMode::Map, "01", map);
  rectify(RectifyMode::TwoPass, "01", two_pass);
  for (int k = 0; k < 2; ++k) {
    // The map holds the same positions (double on the host, float in the shader): the same
    // bilinear fetch, one grey level of rounding at most, everywhere.
    Difference d = grey_difference(fused[k], map[k], std::vector<bool>(fused[k].data.size(), true));
    std::printf("camera %d: map vs fused: max %ld, mean %.4f grey levels\n", k, d.max_levels,
                d.mean_levels);
    EXPECT_LE(d.max_levels, 1);
    // Two passes resample twice (bilinear into a float texture, bilinear again), which blurs
    // edges and the JPEG noise: they agree on average within one level; the values more than a
    // level apart (measured: 14 % and 13 %) are that smoothing, not a misplaced image.
    d = grey_difference(fused[k], two_pass[k], inside_undistorted(calibration_, k));
    std::printf(
        "camera %d: two-pass vs fused (inside the undistorted frame): max %ld, mean %.3f grey "
        "levels, "
        "%.2f %% beyond one level\n",
        k, d.max_levels, d.mean_levels, 100 * d.beyond_one);
    EXPECT_LE(d.mean_levels, 1.0);
    EXPECT_LE(d.beyond_one, 0.20);
  }
}

// fx9 bench's yardstick for the runtime's overhead is only fair if it draws the same picture.
TEST_F(Rectifier, HandWrittenGlDrawsWhatTheEffectDraws) {
  rt::Image fused[2];
  rectify(RectifyMode::Fused, "01", fused);
  std::string e;
  auto by_hand = GlRectifier::create(*device_, calibration_, e);
  ASSERT_TRUE(by_hand) << e;
  for (int k = 0; k < 2; ++k) {
    rt::Image raw = load(k == 0 ? "left01.jpg" : "right01.jpg");
    by_hand->upload(k, raw);
    ASSERT_EQ(by_hand->render(k), "");
    rt::Image ours = by_hand->read_back(k);
    ASSERT_EQ(ours.width, fused[k].width);
    // The same formulas in float, the same bilinear fetch: a level of rounding at most, and
    // the image the right way up (a flip would differ by tens of levels almost everywhere).
    Difference d = grey_difference(fused[k], ours, std::vector<bool>(ours.data.size(), true));
    std::printf("camera %d: hand-written GL vs the effect: max %ld, mean %.4f levels\n", k,
                d.max_levels, d.mean_levels);
    EXPECT_LE(d.max_levels, 1);
  }
  // The renderer draws correctly after the hand-written pass changed GL state behind it.
  renderer_->invalidate_gl_state();
  rt::Image again[2];
  rectify(RectifyMode::Fused, "01", again);
  EXPECT_EQ(grey_difference(fused[0], again[0], std::vector<bool>(again[0].data.size(), true))
                .max_levels,
            0);
}

// fx9 bench's floor is a plain copy: what it draws is the image it was given, level for level.
TEST_F(Rectifier, TheCopyFloorCopiesTheImage) {
  rt::Image raw[2] = {load("left01.jpg"), load("right01.jpg")};
  std::string e;
  auto copy = CopyFloor::create(*renderer_, raw[0].width, raw[0].height, e);
  ASSERT_TRUE(copy) << e;
  for (int k = 0; k < 2; ++k) ASSERT_EQ(copy->upload(k, raw[k]), "");
  ASSERT_EQ(copy->render(), "");
  rt::Image out = copy->read_back();  // the last copied: the right image
  rt::Image expected = raw[1].with_channels(3);
  ASSERT_EQ(out.width, expected.width);
  EXPECT_EQ(grey_difference(expected, out, std::vector<bool>(out.data.size(), true)).max_levels, 0);
}

// Least-squares line through points: the RMS distance of the points from it.
double line_fit_residual(const std::vector<hostmath::Vec2>& p) {
  hostmath::Vec2 mean = hostmath::Vec2::Zero();
  for (const auto& q : p) mean += q;
  mean /= double(p.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& q : p) cov += (q - mean) * (q - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  return std::sqrt(eig.eigenvalues()(0) / double(p.size()));  // the smaller spread
}

double board_straightness(const std::vector<hostmath::Vec2>& corners) {
  double sum = 0;
  int rows = fx9test::kBoard.rows, cols = fx9test::kBoard.columns;
  for (int r = 0; r < rows; ++r)
    sum += line_fit_residual({corners.begin() + r * cols, corners.begin() + (r + 1) * cols});
  return sum / rows;
}

TEST_F(Rectifier, BoardCornersShareRowsAndBoardLinesStraighten) {
  double dy_sum = 0, dy_max = 0, before = 0, after = 0;
  int points = 0, views = 0;
  for (const std::string& id : fx9test::stereo_view_ids()) {
    rt::Image rect[2];
    rectify(RectifyMode::Fused, id, rect);
    auto l = hostmath::find_chessboard_corners(to_grey(rect[0]), fx9test::kBoard);
    auto r = hostmath::find_chessboard_corners(to_grey(rect[1]), fx9test::kBoard);
    if (!l.ok() || !r.ok()) continue;  // the board left the rectified view
    for (size_t i = 0; i < l->size(); ++i) {
      double dy = std::abs((*l)[i].y() - (*r)[i].y());
      dy_sum += dy, dy_max = std::max(dy_max, dy), ++points;
    }
    auto raw = hostmath::find_chessboard_corners(
        fx9test::load_grey(fx9test::data_path("left" + id + ".jpg")), fx9test::kBoard);
    ASSERT_TRUE(raw.ok());
    before += board_straightness(*raw), after += board_straightness(*l), ++views;
  }
  std::printf(
      "rectified board corners, left vs right row: mean %.3f px, max %.3f px (%d corners, %d "
      "views)\n",
      dy_sum / points, dy_max, points, views);
  EXPECT_GE(views, 10);
  std::printf("board rows' line-fit residual: raw %.3f px, undistorted + rectified %.3f px\n",
              before / views, after / views);
  EXPECT_LT(dy_sum / points, 0.5);
  EXPECT_LT(dy_max, 1.5);
  EXPECT_LT(after, 0.5 * before);
}

TEST_F(Rectifier, TheProofMeasuresRows) {
  rt::Image rect[2];
  rectify(RectifyMode::Fused, "01", rect);
  RowCheck rows = check_rows(rect[0], rect[1]);
  std::printf(
      "proof of pair 01: %zu matches, vertical disparity median %.3f px, mean %.3f px, max %.3f "
      "px\n",
      rows.matches.size(), rows.median_dy, rows.mean_dy, rows.max_dy);
  if (getenv("FX9_DEBUG_ROWS"))
    for (const auto& m : rows.matches)
      std::printf("  (%.1f %.1f) -> (%.2f %.2f) dy %.2f ncc %.3f\n", m.left.x(), m.left.y(),
                  m.right.x(), m.right.y(), m.right.y() - m.left.y(), m.correlation);
  EXPECT_GE(rows.matches.size(), 20u);
  EXPECT_LT(rows.median_dy, 0.3);
  EXPECT_LT(rows.mean_dy, 1.0);
  rt::Image proof = rectification_proof(rect[0], rect[1], rows);
  EXPECT_EQ(proof.width, 2 * rect[0].width);
  EXPECT_GT(proof.height, rect[0].height);
  // Unrectified (the raw pair), the same check finds the rows off.
  rt::Image raw[2];
  ASSERT_EQ(rt::read_image(fx9test::data_path("left01.jpg"), raw[0]), "");
  ASSERT_EQ(rt::read_image(fx9test::data_path("right01.jpg"), raw[1]), "");
  RowCheck off = check_rows(raw[0], raw[1], 40.0);
  std::printf("raw pair 01: %zu matches, vertical disparity median %.3f px\n", off.matches.size(),
              off.median_dy);
  EXPECT_GT(off.median_dy, 5 * rows.median_dy);
}

}  // namespace
