// Calibration files and corner files: round trips, OpenCV's own files, malformed input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hostmath/calibration_io.h"
#include "hostmath/corner_file.h"
#include "stereo_data.h"

namespace {

using namespace hostmath;
namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("fx9_hostmath_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(CalibrationFile, StereoRoundTrips) {
  const StereoCalibration& s = fx9test::stereo_calibration();
  auto rect = rectify_calibrated(s);
  ASSERT_TRUE(rect.ok());
  std::string path = temp_path("stereo.xml");
  ASSERT_EQ(write_stereo_calibration(path, s, *rect), "");
  auto back = read_stereo_calibration(path);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_LT((back->stereo.first.K - s.first.K).norm(), 1e-9);
  EXPECT_LT((back->stereo.second.K - s.second.K).norm(), 1e-9);
  EXPECT_NEAR(back->stereo.second.distortion.k3, s.second.distortion.k3, 1e-12);
  EXPECT_LT((back->stereo.relative.R - s.relative.R).norm(), 1e-12);
  EXPECT_LT((back->stereo.relative.t - s.relative.t).norm(), 1e-9);
  EXPECT_LT((back->rectification.T2 - rect->T2).norm(), 1e-9);
  EXPECT_NEAR(back->stereo.rms, s.rms, 1e-12);
  EXPECT_EQ(back->stereo.first.size.width, 640);
  // Every stored matrix is an opencv-matrix node OpenCV's FileStorage reads.
  auto entries = read_opencv_storage(path);
  ASSERT_TRUE(entries.ok());
  for (const char* name : {"M1", "D1", "M2", "D2", "R", "T", "E", "F", "R1", "R2", "P1", "P2",
                           "rectifiedToOriginal1", "rectifiedToOriginal2"})
    EXPECT_EQ(entries->count(name), 1u) << name;
  EXPECT_LT(((*entries)["rectifiedToOriginal1"] - rect->rectified_to_original1()).norm(), 1e-9);
}

TEST(CalibrationFile, ReadsOpenCVStyleIntrinsics) {
  // As cv::FileStorage writes them (data/left_intrinsics.yml's values, in XML).
  std::string path = temp_path("left.xml");
  write_text(path, R"(<?xml version="1.0"?>
<opencv_storage>
<image_width>640</image_width>
<image_height>480</image_height>
<camera_matrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    5.3591573396163199e+02 0. 3.4228315473308373e+02 0.
    5.3591573396163199e+02 2.3557082909788173e+02 0. 0. 1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix">
  <rows>5</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>
    -2.6637260909660682e-01 -3.8588898922304653e-02 1.7831947042852964e-03
    -2.8122100441115472e-04 2.3839153080878486e-01</data></distortion_coefficients>
<avg_reprojection_error>3.9259098975581364e-01</avg_reprojection_error>
</opencv_storage>
)");
  auto c = read_camera_intrinsics(path);
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_DOUBLE_EQ(c->K(0, 2), 342.28315473308373);
  EXPECT_DOUBLE_EQ(c->distortion.k3, 0.23839153080878486);
  EXPECT_EQ(c->size.height, 480);
  CameraCalibration cam;
  cam.K = c->K, cam.distortion = c->distortion, cam.size = c->size;
  std::string again = temp_path("again.xml");
  ASSERT_EQ(write_camera_intrinsics(again, cam), "");
  EXPECT_EQ(read_camera_intrinsics(again)->K, c->K);
}

TEST(CalibrationFile, ReadsOpenCVYaml) {
  // The file OpenCV's calibration sample wrote for the bundled left camera (opencv-doc).
  auto c = read_camera_intrinsics(fx9test::data_path("left_intrinsics.yml"));
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_DOUBLE_EQ(c->K(0, 0), 535.91573396163199);
  EXPECT_DOUBLE_EQ(c->K(1, 2), 235.57082909788173);
  EXPECT_DOUBLE_EQ(c->distortion.p1, 1.7831947042852964e-03);
  EXPECT_DOUBLE_EQ(c->distortion.k3, 2.3839153080878486e-01);
  EXPECT_EQ(c->size.width, 640);
  auto all = read_opencv_storage(fx9test::data_path("left_intrinsics.yml"));
  ASSERT_TRUE(all.ok());
  EXPECT_EQ((*all)["extrinsic_parameters"].rows(), 13);  // row-major, 13x6
  EXPECT_DOUBLE_EQ((*all)["extrinsic_parameters"](1, 0), 4.1331287656496363e-01);
  EXPECT_DOUBLE_EQ((*all)["nframes"](0, 0), 13);

  // A stereo calibration in OpenCV's stereo_calib names, as YAML, reads like the XML one.
  const StereoCalibration& s = fx9test::stereo_calibration();
  auto matrix = [](const char* name, const Eigen::MatrixXd& m) {
    std::ostringstream o;
    o.precision(17);
    o << name << ": !!opencv-matrix\n   rows: " << m.rows() << "\n   cols: " << m.cols()
      << "\n   dt: d\n   data: [";
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index k = 0; k < m.cols(); ++k) o << (r || k ? ", " : " ") << m(r, k);
    o << " ]\n";
    return o.str();
  };
  auto coefficients = [](const Distortion& d) {
    Eigen::MatrixXd m(5, 1);
    m << d.k1, d.k2, d.p1, d.p2, d.k3;
    return m;
  };
  std::string yml = temp_path("stereo.yml");
  write_text(yml, "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncalibration_time: \"today\"\n" +
                      matrix("M1", s.first.K) + matrix("D1", coefficients(s.first.distortion)) +
                      matrix("M2", s.second.K) + matrix("D2", coefficients(s.second.distortion)) +
                      matrix("R", s.relative.R) + matrix("T", s.relative.t));
  auto from_yaml = read_stereo_calibration(yml);
  ASSERT_TRUE(from_yaml.ok()) << from_yaml.error();
  EXPECT_LT((from_yaml->stereo.second.K - s.second.K).norm(), 1e-9);
  EXPECT_LT((from_yaml->stereo.relative.t - s.relative.t).norm(), 1e-9);
  auto rect = rectify_calibrated(s);
  ASSERT_TRUE(rect.ok());
  EXPECT_LT((from_yaml->rectification.T1 - rect->T1).norm(), 1e-9);
}

TEST(CalibrationFile, MalformedYamlIsALocatedError) {
  struct Case {
    const char* text;
    const char* error;
  } cases[] = {
      {"%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: 3\n   cols: [ 3\n", ":6: error:"},
      {"%YAML:1.0\n---\n- 1\n- 2\n", "no top-level mapping"},
      {"%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1, 0 ]\n",
       ":7: error: matrix 'K' has 2 values, 9 expected"},
      {"%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: 3d\n   data: [ 1 ]\n",
       ":6: error: matrix 'K' has unsupported element type '3d'"},
      {"%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: 1\n   cols: 2\n   dt: d\n   data: [ 1, .nan ]\n",
       "'.nan' is not a finite number"},
      {"%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: -1\n   cols: 2\n   dt: d\n   data: [ 1 ]\n",
       ":3: error: matrix 'K' needs positive rows and cols"},
      {"%YAML:1.0\n---\nK: !!opencv-matrix [ 1, 2 ]\n", "must be a mapping"},
  };
  for (const Case& c : cases) {
    std::string path = temp_path("bad.yml");
    write_text(path, c.text);
    auto r = read_opencv_storage(path);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_NE(r.error().find(c.error), std::string::npos) << r.error();
    EXPECT_EQ(r.error().rfind(path, 0), 0u) << r.error();
  }
}

TEST(CalibrationFile, MalformedFilesAreLocatedErrors) {
  struct Case {
    const char* text;
    const char* error;
  } cases[] = {
      {"<opencv_storage><camera_matrix type_id=\"opencv-matrix\"><rows>3</rows>", ":1: error:"},
      {"<other/>", "not an OpenCV FileStorage"},
      {"<opencv_storage>\n<camera_matrix type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols>"
       "<dt>d</dt><data>1 0 0 0 1 0 0 0</data></camera_matrix></opencv_storage>",
       ":2: error: matrix 'camera_matrix' has fewer than 9 values"},
      {"<opencv_storage><camera_matrix type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols>"
       "<dt>d</dt><data>1 0 0 0 1 0 0 0 1</data></camera_matrix></opencv_storage>",
       "no 'distortion_coefficients'"},
      {"<opencv_storage><camera_matrix type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols>"
       "<dt>d</dt><data>0 0 0 0 1 0 0 0 1</data></camera_matrix></opencv_storage>",
       "singular"},
      {"<opencv_storage><K type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols><dt>3d</dt>"
       "<data>1 0 0 0 1 0 0 0 1</data></K></opencv_storage>",
       "unsupported element type '3d'"},
      {"<opencv_storage><K type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols><dt>d</dt>"
       "<data>1 0 0 0 1 0 0 0 nan</data></K></opencv_storage>",
       "'nan' is not a finite number"},
  };
  for (const Case& c : cases) {
    std::string path = temp_path("bad.xml");
    write_text(path, c.text);
    auto r = read_camera_intrinsics(path);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_NE(r.error().find(c.error), std::string::npos) << r.error();
    EXPECT_EQ(r.error().rfind(path, 0), 0u) << r.error();  // starts with the file name
  }
  EXPECT_NE(read_stereo_calibration(temp_path("missing.xml")).error().find("cannot open"), std::string::npos);
}

TEST(CornerFile, RoundTripsAndLocatesErrors) {
  CornerFile c;
  c.board = {2, 2};
  c.square_size = 25;
  c.size = {640, 480};
  c.names1 = {"l.jpg"}, c.names2 = {"r.jpg"};
  c.first = {{Vec2(1, 2), Vec2(3, 4), Vec2(5, 6), Vec2(7, 8)}};
  c.second = {{Vec2(0.5, 2), Vec2(2.5, 4), Vec2(4.5, 6), Vec2(6.5, 8)}};
  auto back = parse_corner_file(format_corner_file(c), "c.txt");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->first, c.first);
  EXPECT_EQ(back->second, c.second);
  EXPECT_EQ(back->names2[0], "r.jpg");
  struct Case {
    const char* text;
    const char* error;
  } cases[] = {
      {"", "c.txt:1: error: empty corner file"},
      {"fx9-corners 2\n", "c.txt:1: error: unsupported corner file version 2"},
      {"fx9-corners 1\nview a b\n", "c.txt:2: error: 'view' before"},
      {"fx9-corners 1\nboard 1 2 3\n", "c.txt:2: error: expected 'board"},
      {"fx9-corners 1\nboard 2 2 1\nimage-size 10 10\nview a b\n1 2 3\n", "c.txt:5: error: expected four numbers"},
      {"fx9-corners 1\nboard 2 2 1\nimage-size 10 10\nview a b\n1 2 3 x\n", "c.txt:5: error: 'x' is not"},
      {"fx9-corners 1\nboard 2 2 1\nimage-size 10 10\nview a b\n1 2 3 4\n", "the last view has 1 corners"},
      {"fx9-corners 1\nboard 2 2 1\nimage-size 10 10\nview a b\n1 2 3 4\nview c d\n", "c.txt:6: error: the previous view has 1"},
      {"fx9-corners 1\nbogus\n", "c.txt:2: error: unknown keyword 'bogus'"},
  };
  for (const Case& k : cases) {
    auto r = parse_corner_file(k.text, "c.txt");
    ASSERT_FALSE(r.ok()) << k.text;
    EXPECT_NE(r.error().find(k.error), std::string::npos) << r.error();
  }
}

}  // namespace
