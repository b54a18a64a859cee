// OpenCV 4.6 as a test-only oracle on the same real points (built where OpenCV is installed).
#include <gtest/gtest.h>

#include <Eigen/Core>  // before OpenCV's eigen.hpp, which needs it
#include <algorithm>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hostmath/calibration_io.h"
#include "hostmath/epipolar.h"
#include "stereo_data.h"

namespace {

using namespace hostmath;
using fx9test::detected_stereo_corners;
using fx9test::stereo_calibration;

std::vector<cv::Point2f> to_cv(const std::vector<Vec2>& p) {
  std::vector<cv::Point2f> out;
  for (const Vec2& q : p) out.emplace_back(float(q.x()), float(q.y()));
  return out;
}

double up_to_sign(Mat3 a, Mat3 b) {
  a /= a.norm(), b /= b.norm();
  return std::min((a - b).norm(), (a + b).norm());
}

TEST(OpenCVOracle, ChessboardCornersAgreeWithFindChessboardCorners) {
  std::vector<double> distances;
  const auto& c = detected_stereo_corners();
  auto ids = fx9test::stereo_view_ids();
  for (size_t v = 0; v < ids.size(); ++v) {
    cv::Mat image = cv::imread(fx9test::data_path("left" + ids[v] + ".jpg"), cv::IMREAD_GRAYSCALE);
    std::vector<cv::Point2f> corners;
    ASSERT_TRUE(cv::findChessboardCorners(image, {9, 6}, corners));
    cv::cornerSubPix(image, corners, {11, 11}, {-1, -1},
                     {cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01});
    for (size_t i = 0; i < corners.size(); ++i)  // the same order as OpenCV's
      distances.push_back(std::hypot(corners[i].x - c.left[v][i].x(), corners[i].y - c.left[v][i].y()));
  }
  std::sort(distances.begin(), distances.end());
  double median = distances[distances.size() / 2];
  double p95 = distances[distances.size() * 95 / 100];
  std::printf("corner distance to OpenCV: median %.3f px, 95th percentile %.3f px\n", median, p95);
  EXPECT_LT(median, 0.15);
  EXPECT_LT(p95, 0.5);  // the rest: board-edge corners where the two refinements disagree
}

TEST(OpenCVOracle, CalibrateCameraGivesTheSameIntrinsics) {
  const auto& c = detected_stereo_corners();
  auto object = chessboard_object_points(fx9test::kBoard, fx9test::kSquareMm);
  std::vector<std::vector<cv::Point3f>> obj(c.left.size());
  std::vector<std::vector<cv::Point2f>> img;
  for (auto& o : obj)
    for (const Vec3& p : object) o.emplace_back(float(p.x()), float(p.y()), 0.f);
  for (const auto& v : c.left) img.push_back(to_cv(v));
  cv::Mat K, D;
  std::vector<cv::Mat> rv, tv;
  double rms = cv::calibrateCamera(obj, img, {640, 480}, K, D, rv, tv);
  auto single = calibrate_camera(object, c.left, fx9test::kImageSize);
  ASSERT_TRUE(single.ok()) << single.error();
  const CameraCalibration& ours = *single;
  Mat3 k;
  cv::cv2eigen(K, k);
  EXPECT_LT((k - ours.K).cwiseAbs().maxCoeff(), 0.05);  // px
  EXPECT_NEAR(D.at<double>(0), ours.distortion.k1, 1e-4);
  EXPECT_NEAR(D.at<double>(4), ours.distortion.k3, 1e-3);
  EXPECT_NEAR(rms, ours.rms, 1e-3);  // float points on OpenCV's side
}

TEST(OpenCVOracle, JointStereoCalibrationFitsAsWellAsStereoCalibrate) {
  // Both refine everything (flags 0: no CALIB_FIX_INTRINSIC) from their own starting points;
  // compared by how well they fit the same corners, and by the rig they find.
  const auto& c = detected_stereo_corners();
  auto object = chessboard_object_points(fx9test::kBoard, fx9test::kSquareMm);
  std::vector<std::vector<cv::Point3f>> obj(c.left.size());
  std::vector<std::vector<cv::Point2f>> l, r;
  for (auto& o : obj)
    for (const Vec3& p : object) o.emplace_back(float(p.x()), float(p.y()), 0.f);
  for (size_t v = 0; v < c.left.size(); ++v) l.push_back(to_cv(c.left[v])), r.push_back(to_cv(c.right[v]));
  cv::Mat K1, D1, K2, D2, R, T, E, F;
  cv::calibrateCamera(obj, l, {640, 480}, K1, D1, cv::noArray(), cv::noArray());
  cv::calibrateCamera(obj, r, {640, 480}, K2, D2, cv::noArray(), cv::noArray());
  double rms = cv::stereoCalibrate(obj, l, r, K1, D1, K2, D2, {640, 480}, R, T, E, F, 0);
  const StereoCalibration& ours = stereo_calibration();
  std::printf("stereo reprojection RMS: fx9 %.4f px, OpenCV stereoCalibrate %.4f px; baseline %.2f vs %.2f mm\n",
              ours.rms, rms, ours.relative.t.norm(), cv::norm(T));
  EXPECT_LE(ours.rms, rms + 0.005);
  EXPECT_NEAR(ours.relative.t.norm(), cv::norm(T), 0.5);  // mm, of 83
}

TEST(OpenCVOracle, FusielloRectifiesRowsAsWellAsStereoRectify) {
  // Bouguet (OpenCV) and Fusiello (fx9) differ pixel by pixel; both must put the same corner
  // on the same row. Measured on every corner of every view, through each method's own maps.
  const StereoCalibration& s = stereo_calibration();
  auto ours = rectify_calibrated(s);
  ASSERT_TRUE(ours.ok());
  cv::Mat K1, D1, K2, D2, R, T, R1, R2, P1, P2, Q;
  cv::eigen2cv(s.first.K, K1), cv::eigen2cv(s.second.K, K2), cv::eigen2cv(s.relative.R, R);
  cv::eigen2cv(Eigen::Vector3d(s.relative.t), T);
  auto coefficients = [](const Distortion& d) {
    cv::Mat m = (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
    return m;
  };
  D1 = coefficients(s.first.distortion), D2 = coefficients(s.second.distortion);
  cv::stereoRectify(K1, D1, K2, D2, {640, 480}, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, -1);
  const auto& c = detected_stereo_corners();
  double cv_sum = 0, our_sum = 0;
  size_t n = 0;
  for (size_t v = 0; v < c.left.size(); ++v) {
    std::vector<cv::Point2f> l, r;
    // Iterated to convergence: the default 5 iterations leave pixels of error at the corners
    // of these strongly distorted images.
    cv::TermCriteria converged(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12);
    cv::undistortPoints(to_cv(c.left[v]), l, K1, D1, R1, P1, converged);
    cv::undistortPoints(to_cv(c.right[v]), r, K2, D2, R2, P2, converged);
    for (size_t i = 0; i < l.size(); ++i, ++n) {
      cv_sum += std::abs(l[i].y - r[i].y);
      auto a = undistort_pixel(s.first.K, s.first.distortion, c.left[v][i]);
      auto b = undistort_pixel(s.second.K, s.second.distortion, c.right[v][i]);
      ASSERT_TRUE(a.ok() && b.ok());
      our_sum += std::abs((ours->T1 * a->homogeneous()).hnormalized().y() -
                          (ours->T2 * b->homogeneous()).hnormalized().y());
    }
  }
  std::printf("rectified vertical disparity of %zu corners: fx9 (Fusiello) %.4f px, OpenCV (Bouguet) %.4f px\n", n,
              our_sum / double(n), cv_sum / double(n));
  EXPECT_LE(our_sum / double(n), cv_sum / double(n) * 1.05 + 0.005);
}

TEST(OpenCVOracle, EightPointAndEssentialDecompositionAgree) {
  const auto& s = stereo_calibration();
  std::vector<Vec2> a, b;
  fx9test::undistorted_correspondences(a, b);
  std::vector<cv::Point2d> ca, cb;
  for (size_t i = 0; i < a.size(); ++i) ca.emplace_back(a[i].x(), a[i].y()), cb.emplace_back(b[i].x(), b[i].y());
  cv::Mat Fcv = cv::findFundamentalMat(ca, cb, cv::FM_8POINT);
  Mat3 Fo;
  cv::cv2eigen(Fcv, Fo);
  EXPECT_LT(up_to_sign(Fo, *fundamental_eight_point(a, b)), 1e-6);

  cv::Mat Ecv;
  cv::eigen2cv(s.E, Ecv);
  cv::Mat R1, R2, t;
  cv::decomposeEssentialMat(Ecv, R1, R2, t);
  auto ours = decompose_essential(s.E);
  ASSERT_TRUE(ours.ok());
  Mat3 r1, r2;
  Vec3 tt;
  cv::cv2eigen(R1, r1), cv::cv2eigen(R2, r2), cv::cv2eigen(t, tt);
  auto has = [&](const Mat3& R, const Vec3& T) {
    for (const Pose& p : *ours)
      if ((p.R - R).norm() < 1e-9 && (p.t - T).norm() < 1e-9) return true;
    return false;
  };
  EXPECT_TRUE(has(r1, tt) && has(r1, -tt) && has(r2, tt) && has(r2, -tt));
}

TEST(OpenCVOracle, FileStorageReadsOurCalibrationFile) {
  const auto& s = stereo_calibration();
  std::string path = (std::filesystem::temp_directory_path() / "fx9_oracle_stereo.xml").string();
  ASSERT_EQ(write_stereo_calibration(path, s, *rectify_calibrated(s)), "");
  cv::FileStorage fs(path, cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  cv::Mat M1, T, P2;
  fs["M1"] >> M1;
  fs["T"] >> T;
  fs["P2"] >> P2;
  EXPECT_NEAR(M1.at<double>(0, 0), s.first.K(0, 0), 1e-9);
  EXPECT_NEAR(T.at<double>(0), s.relative.t.x(), 1e-9);
  EXPECT_EQ(int(fs["image_width"]), 640);
  // P2's fourth column is A2 * (-baseline in the rectified frame): -fx * |T| in x, like OpenCV's.
  EXPECT_NEAR(P2.at<double>(0, 3), -P2.at<double>(0, 0) * s.relative.t.norm(), 1e-6);
  std::filesystem::remove(path);
}

}  // namespace
