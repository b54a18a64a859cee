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
  const auto& ours = stereo_calibration().first;
  Mat3 k;
  cv::cv2eigen(K, k);
  EXPECT_LT((k - ours.K).cwiseAbs().maxCoeff(), 0.05);  // px
  EXPECT_NEAR(D.at<double>(0), ours.distortion.k1, 1e-4);
  EXPECT_NEAR(D.at<double>(4), ours.distortion.k3, 1e-3);
  EXPECT_NEAR(rms, ours.rms, 1e-3);  // float points on OpenCV's side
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
