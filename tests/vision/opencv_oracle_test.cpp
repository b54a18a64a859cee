// The GPU paths against OpenCV 4.6 on the real images (built where OpenCV is installed; a
// test-only oracle): undistortion + rectification against initUndistortRectifyMap + remap, the
// thesis's Gaussian against GaussianBlur, Harris corners against goodFeaturesToTrack.
#include <gtest/gtest.h>

#include <Eigen/Core>  // before OpenCV's eigen.hpp, which needs it
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "render_fixture.h"
#include "runtime/renderer.h"
#include "stereo_data.h"
#include "vision/effects.h"
#include "vision/harris_detector.h"
#include "vision/opencv_rectifier.h"
#include "vision/stereo_matcher.h"
#include "vision/stereo_rectifier.h"

namespace {

using namespace vision;

cv::Mat to_cv_grey(const rt::Image& image) {
  rt::Image g = image.with_channels(1);
  cv::Mat m(int(g.height), int(g.width), CV_32F);
  std::copy(g.data.begin(), g.data.end(), m.ptr<float>());
  return m;
}

using OpenCVOracle = fx9_test::OSMesaTest;

TEST_F(OpenCVOracle, UndistortRectifyMatchesInitUndistortRectifyMapAndRemap) {
  hostmath::StereoCalibrationFile c;
  c.stereo = fx9test::stereo_calibration();
  c.rectification = *hostmath::rectify_calibrated(c.stereo);
  std::string e;
  auto rectifier = StereoRectifier::create(*renderer_, FX9_EFFECTS_DIR, c, RectifyMode::Fused, e);
  ASSERT_TRUE(rectifier) << e;
  // fx9 bench's CPU comparison: OpenCV's R_i and A_i through initUndistortRectifyMap, remap.
  OpenCvRectifier opencv(c);
  for (int camera = 0; camera < 2; ++camera) {
    rt::Image raw = load(camera == 0 ? "left01.jpg" : "right01.jpg").with_channels(3);
    ASSERT_EQ(rectifier->upload(camera, raw), "");
    ASSERT_EQ(rectifier->render(camera), "");
    rt::Image ours = rectifier->read_back(camera);
    opencv.set_image(camera, raw);
    opencv.rectify(camera);
    rt::Image theirs = opencv.result(camera);
    ASSERT_EQ(theirs.width, ours.width);
    ASSERT_EQ(theirs.height, ours.height);
    // Pixels whose source lies a pixel inside the raw image (the border blends differently).
    rt::Image map = backward_map(c, camera);
    long worst = 0, beyond_one = 0, n = 0;
    for (uint32_t y = 0; y < ours.height; ++y)
      for (uint32_t x = 0; x < ours.width; ++x) {
        float sx = map.at(x, y, 0), sy = map.at(x, y, 1);
        if (sx < 1 || sy < 1 || sx > 638 || sy > 478) continue;
        for (uint32_t ch = 0; ch < 3; ++ch) {
          long d = std::labs(std::lround(ours.at(x, y, ch) * 255) -
                             std::lround(theirs.at(x, y, ch) * 255));
          worst = std::max(worst, d), beyond_one += d > 1, ++n;
        }
      }
    std::printf(
        "camera %d: fused GPU pass vs initUndistortRectifyMap + remap: max %ld levels, "
        "%.3f %% of %ld values beyond one\n",
        camera, worst, 100.0 * double(beyond_one) / double(n), n);
    // OpenCV quantises remap positions to 1/32 px (INTER_BITS): up to ~2.4 levels at edges.
    EXPECT_LE(worst, 3);
    EXPECT_LE(double(beyond_one) / double(n), 0.0034);
  }
}

TEST_F(OpenCVOracle, ThesisGaussianMatchesGaussianBlurWithReplicatedBorders) {
  fx::CompileOptions options;
  options.preprocess.include_dirs = {FX9_EFFECTS_DIR};
  std::string e;
  auto fx = rt::Effect::create_from_file(*renderer_, std::string(FX9_EFFECTS_DIR) + "/gaussian.fx",
                                         options, e);
  ASSERT_TRUE(fx) << e;
  rt::Image grey = load("aloeL.jpg").with_channels(1);
  const uint32_t w = grey.width, h = grey.height;
  ASSERT_TRUE(
      fx->set_float(fx->parameter_by_name(rt::kNoHandle, "horConv_horTexelStride"), 1.0f / float(w))
          .ok);
  ASSERT_TRUE(
      fx->set_float(fx->parameter_by_name(rt::kNoHandle, "verConv_verTexelStride"), 1.0f / float(h))
          .ok);
  rt::Texture input(*device_, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, w, h);
  ASSERT_EQ(input.upload(grey), "");
  rt::PingPong targets(*device_, rt::Format::A32B32G32R32F, w, h);
  rt::Texture* source = &input;
  for (const char* technique : {"aLive_HorizontalConvolution", "aLive_VerticalConvolution"}) {
    ASSERT_TRUE(fx->set_texture(fx->parameter_by_name(rt::kNoHandle, "inputImage"), source).ok);
    ASSERT_EQ(targets.bind(*renderer_), "");
    ASSERT_EQ(vision::draw_technique(*fx, fx->technique_by_name(technique)), "");
    targets.swap();
    source = &targets.read();
  }
  ASSERT_EQ(renderer_->set_render_target(0, source), "");
  cv::Mat ours = to_cv_grey(renderer_->read_target(0));
  // ksize 5 with sigma 0 is OpenCV's fixed [1 4 6 4 1] / 16 table, the thesis's kernel.
  cv::Mat theirs;
  cv::GaussianBlur(to_cv_grey(grey), theirs, {5, 5}, 0, 0, cv::BORDER_REPLICATE);
  double worst = cv::norm(ours, theirs, cv::NORM_INF);
  std::printf("thesis Gaussian vs GaussianBlur (BORDER_REPLICATE) on %ux%u: max %.2g\n", w, h,
              worst);
  EXPECT_LT(worst, 1e-5);  // float arithmetic in a different order
}

TEST_F(OpenCVOracle, HarrisCornersAreGoodFeaturesToTracksCorners) {
  std::string e;
  auto detector = HarrisDetector::create(*renderer_, FX9_EFFECTS_DIR, e);
  ASSERT_TRUE(detector) << e;
  for (const char* name : {"left01.jpg", "right07.jpg"}) {
    rt::Image image = load(name);
    HarrisOptions o;
    o.subpixel = true;
    std::vector<Corner> ours;
    ASSERT_EQ(detector->detect(image, o, ours), "");
    // OpenCV's Harris (Sobel, box window) ranks corners by a response of another scale; the
    // same strongest corners must be found, not the same values.
    std::vector<cv::Point2f> theirs;
    cv::goodFeaturesToTrack(to_cv_grey(image), theirs, 200, 0.01, 4, cv::noArray(), 5, true, 0.04);
    const size_t strongest = 30;
    ASSERT_GE(ours.size(), strongest);
    size_t found = 0, within_one = 0;
    double sum = 0;
    for (size_t i = 0; i < strongest; ++i) {
      double best = 1e9;
      for (const auto& p : theirs)
        best = std::min(best, double(std::hypot(p.x - ours[i].x, p.y - ours[i].y)));
      within_one += best <= 1.0;
      if (best <= 2.0) ++found, sum += best;
    }
    std::printf(
        "%s: of fx9's %zu strongest corners %zu lie within 2 px of an OpenCV corner (mean %.2f "
        "px), "
        "%zu within 1 px\n",
        name, strongest, found, found ? sum / double(found) : 0.0, within_one);
    // goodFeaturesToTrack returns whole pixels (up to 0.7 px off), and its Sobel + box window
    // puts the response peak of these X-junctions up to a pixel from the Prewitt + Gaussian
    // one (measured: no mean offset, 0.13 / 0.06 px): 2 px, for 80 % of them (measured 29 and
    // 26 of 30; the rest are corners OpenCV's quality and distance filters left out).
    EXPECT_GE(found, strongest * 8 / 10);
    EXPECT_LT(sum / double(found), 1.2);
  }
}

TEST_F(OpenCVOracle, StereoBeatsStereoBMOnTheMiddleburyPairs) {
  struct Case {
    const char *left, *right, *gt;
    uint32_t width, height;
    int disparities;  // a multiple of 16, as StereoBM wants
    double gt_scale;
  } cases[] = {
      {"aloeL.jpg", "aloeR.jpg", "aloeGT.png", 427, 370, 80, 255.0 / 3},
      {"motorcycle_left.png", "motorcycle_right.png", "motorcycleGT.pfm", 741, 500, 64, 1.0}};
  std::printf("%-20s %-16s %10s %10s %8s %18s\n", "pair", "method", "bad > 1px", "bad > 2px",
              "density", "bad > 1px (est.)");
  for (const Case& c : cases) {
    rt::Image l = load(c.left), r = load(c.right), gt = load(c.gt);
    if (l.width != c.width)
      l = resize_image(l, c.width, c.height), r = resize_image(r, c.width, c.height);
    StereoOptions o;
    o.disparities = c.disparities;
    std::string e;
    auto matcher = StereoMatcher::create(*renderer_, FX9_EFFECTS_DIR, c.width, c.height, e);
    ASSERT_TRUE(matcher) << e;
    rt::Image ours;
    ASSERT_EQ(matcher->match(l, r, o, ours), "");
    DisparityQuality fx9 = disparity_quality(ours, gt, c.gt_scale);
    // OpenCV on the same 8-bit grey images; its invalid pixels (< 0) count as bad, as ours would.
    cv::Mat lg, rg;
    to_cv_grey(l).convertTo(lg, CV_8U, 255.0);
    to_cv_grey(r).convertTo(rg, CV_8U, 255.0);
    auto score = [&](const cv::Mat& fixed16) {
      rt::Image d(c.width, c.height, 1);
      for (uint32_t y = 0; y < c.height; ++y)
        for (uint32_t x = 0; x < c.width; ++x) {
          short v = fixed16.at<short>(int(y), int(x));
          d.at(x, y, 0) = v < 0 ? -1.0f : float(v) / 16.0f;
        }
      return disparity_quality(d, gt, c.gt_scale);
    };
    cv::Mat bm_out, sgbm_out;
    cv::StereoBM::create(c.disparities, 9)->compute(lg, rg, bm_out);
    cv::StereoSGBM::create(0, c.disparities, 5, 8 * 25, 32 * 25, 1, 63, 10, 100, 2,
                           cv::StereoSGBM::MODE_SGBM)
        ->compute(lg, rg, sgbm_out);
    DisparityQuality bm = score(bm_out), sgbm = score(sgbm_out);
    for (auto [name, q] : {std::pair{"fx9 (GPU)", fx9}, std::pair{"cv::StereoBM", bm},
                           std::pair{"cv::StereoSGBM", sgbm}})
      std::printf("%-20s %-16s %9.2f%% %9.2f%% %7.1f%% %17.2f%%\n", c.left, name, 100 * q.bad1,
                  100 * q.bad2, 100 * q.density, 100 * q.bad1_estimated);
    EXPECT_LT(fx9.bad1, bm.bad1) << c.left;
    EXPECT_LT(fx9.bad2, bm.bad2) << c.left;
  }
}

}  // namespace
