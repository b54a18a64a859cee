#include "hostmath/calibration_io.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "fx9/atomic_file.h"
#include "hostmath/epipolar.h"
#include "opencv_yaml.h"

namespace hostmath {

namespace {

std::string where(const std::string& path, const tinyxml2::XMLElement* e) {
  return path + ":" + std::to_string(e ? e->GetLineNum() : 0) + ": ";
}

Result<Eigen::MatrixXd> read_matrix(const std::string& path, const tinyxml2::XMLElement* node) {
  const char* name = node->Name();
  auto child_int = [&](const char* tag, int& out) {
    const tinyxml2::XMLElement* c = node->FirstChildElement(tag);
    return c && c->QueryIntText(&out) == tinyxml2::XML_SUCCESS;
  };
  int rows = 0, cols = 0;
  if (!child_int("rows", rows) || !child_int("cols", cols) || rows <= 0 || cols <= 0 ||
      rows > 10000 || cols > 10000)
    return Error{where(path, node) + "error: matrix '" + name + "' needs positive <rows> and <cols>"};
  const tinyxml2::XMLElement* dt = node->FirstChildElement("dt");
  std::string type = dt && dt->GetText() ? dt->GetText() : "";
  if (!is_opencv_scalar_type(type))
    return Error{where(path, dt ? dt : node) + "error: matrix '" + name +
                 "' has unsupported element type '" + type + "' (one channel: d f i u s w c)"};
  const tinyxml2::XMLElement* data = node->FirstChildElement("data");
  std::istringstream in(data && data->GetText() ? data->GetText() : "");
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      std::string word;
      if (!(in >> word))
        return Error{where(path, data ? data : node) + "error: matrix '" + name + "' has fewer than " +
                     std::to_string(rows * cols) + " values"};
      char* end = nullptr;
      m(r, c) = std::strtod(word.c_str(), &end);
      if (*end != '\0' || !std::isfinite(m(r, c)))
        return Error{where(path, data) + "error: matrix '" + name + "': '" + word +
                     "' is not a finite number"};
    }
  std::string extra;
  if (in >> extra)
    return Error{where(path, data) + "error: matrix '" + name + "' has more than " +
                 std::to_string(rows * cols) + " values"};
  return m;
}

}  // namespace

Result<StorageEntries> read_opencv_storage(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Error{path + ": error: a folder, not a calibration file"};
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return Error{path + ": error: cannot open the file"};
  // Calibrations are a few kilobytes; a huge file is not one (and would only cost memory).
  constexpr std::streamoff kMaxStorageBytes = 64 << 20;
  std::streamoff bytes = in.tellg();
  if (bytes < 0) return Error{path + ": error: cannot read the file"};
  if (bytes > kMaxStorageBytes) return Error{path + ": error: larger than 64 MiB, not a calibration file"};
  std::string text(size_t(bytes), '\0');
  in.seekg(0);
  if (!in.read(text.data(), bytes)) return Error{path + ": error: cannot read the file"};
  // cv::FileStorage picks the form by content too: YAML starts with its directive or "---".
  if (text.rfind("%YAML", 0) == 0 || text.rfind("---", 0) == 0) return parse_opencv_yaml(path, std::move(text));
  tinyxml2::XMLDocument doc;
  tinyxml2::XMLError status = doc.Parse(text.data(), text.size());
  if (status != tinyxml2::XML_SUCCESS)
    return Error{path + ":" + std::to_string(doc.ErrorLineNum()) + ": error: " +
                 (doc.ErrorStr() ? doc.ErrorStr() : "malformed XML")};
  const tinyxml2::XMLElement* root = doc.FirstChildElement("opencv_storage");
  if (!root) return Error{path + ":1: error: not an OpenCV FileStorage file (no <opencv_storage>)"};
  StorageEntries out;
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* type = e->Attribute("type_id");
    if (type && std::strcmp(type, "opencv-matrix") == 0) {
      auto m = read_matrix(path, e);
      if (!m) return Error{m.error()};
      out[e->Name()] = *m;
    } else if (!e->FirstChildElement()) {
      double v;
      if (e->QueryDoubleText(&v) == tinyxml2::XML_SUCCESS) out[e->Name()] = Eigen::MatrixXd::Constant(1, 1, v);
      // Other scalars (strings) are not calibration data: ignored.
    }
  }
  return out;
}

std::string write_opencv_storage(const std::string& path,
                                 const std::vector<std::pair<std::string, Eigen::MatrixXd>>& entries) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<opencv_storage>\n" << std::setprecision(17);
  for (const auto& [name, m] : entries) {
    if (m.rows() == 1 && m.cols() == 1 && (name == "image_width" || name == "image_height")) {
      s << "<" << name << ">" << int(m(0, 0)) << "</" << name << ">\n";
    } else if (m.rows() == 1 && m.cols() == 1) {
      s << "<" << name << ">" << m(0, 0) << "</" << name << ">\n";
    } else {
      s << "<" << name << " type_id=\"opencv-matrix\">\n  <rows>" << m.rows() << "</rows>\n  <cols>"
        << m.cols() << "</cols>\n  <dt>d</dt>\n  <data>\n   ";
      for (Eigen::Index r = 0; r < m.rows(); ++r)
        for (Eigen::Index c = 0; c < m.cols(); ++c) s << " " << m(r, c);
      s << "</data></" << name << ">\n";
    }
  }
  s << "</opencv_storage>\n";
  if (!fx9::write_file_atomically(path, s.str())) return path + ": error: cannot write the file";
  return "";
}

namespace {

const Eigen::MatrixXd* find_any(const StorageEntries& e, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    auto it = e.find(n);
    if (it != e.end()) return &it->second;
  }
  return nullptr;
}

Result<Mat3> get_mat3(const std::string& path, const StorageEntries& e,
                      std::initializer_list<const char*> names) {
  const Eigen::MatrixXd* m = find_any(e, names);
  if (!m) return Error{path + ": error: no '" + std::string(*names.begin()) + "' matrix"};
  if (m->rows() != 3 || m->cols() != 3)
    return Error{path + ": error: '" + std::string(*names.begin()) + "' must be 3x3"};
  return Mat3(*m);
}

Result<Distortion> get_distortion(const std::string& path, const StorageEntries& e,
                                  std::initializer_list<const char*> names) {
  const Eigen::MatrixXd* m = find_any(e, names);
  if (!m) return Error{path + ": error: no '" + std::string(*names.begin()) + "' coefficients"};
  Eigen::Index n = m->size();
  if ((m->rows() != 1 && m->cols() != 1) || (n != 4 && n != 5 && n != 8))
    return Error{path + ": error: '" + std::string(*names.begin()) +
                 "' must be a vector of 4, 5 or 8 coefficients (k1 k2 p1 p2 [k3 ...])"};
  Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(m->data(), n);
  if (n == 8 && (v(5) != 0 || v(6) != 0 || v(7) != 0))
    return Error{path + ": error: the rational model (k4 k5 k6) is not supported"};
  return Distortion{v(0), v(1), v(2), v(3), n > 4 ? v(4) : 0.0};
}

Result<Mat3> checked_intrinsics(const std::string& path, Result<Mat3> K, const char* name) {
  if (!K) return K;
  auto inv = inverse_intrinsics(*K);
  if (!inv) return Error{path + ": error: '" + name + "': " + inv.error()};
  return K;
}

ImageSize get_size(const StorageEntries& e) {
  const Eigen::MatrixXd* w = find_any(e, {"image_width"});
  const Eigen::MatrixXd* h = find_any(e, {"image_height"});
  return {w ? int((*w)(0, 0)) : 0, h ? int((*h)(0, 0)) : 0};
}

Eigen::MatrixXd scalar(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }
Eigen::MatrixXd coefficients(const Distortion& d) {
  Eigen::MatrixXd m(1, 5);
  m << d.k1, d.k2, d.p1, d.p2, d.k3;
  return m;
}

}  // namespace

Result<CameraIntrinsics> read_camera_intrinsics(const std::string& path) {
  auto e = read_opencv_storage(path);
  if (!e) return Error{e.error()};
  auto K = checked_intrinsics(path, get_mat3(path, *e, {"camera_matrix", "K", "M1"}), "camera_matrix");
  if (!K) return Error{K.error()};
  auto D = get_distortion(path, *e, {"distortion_coefficients", "D", "D1"});
  if (!D) return Error{D.error()};
  return CameraIntrinsics{*K, *D, get_size(*e)};
}

std::string write_camera_intrinsics(const std::string& path, const CameraCalibration& camera) {
  return write_opencv_storage(path, {{"image_width", scalar(camera.size.width)},
                                     {"image_height", scalar(camera.size.height)},
                                     {"camera_matrix", camera.K},
                                     {"distortion_coefficients", coefficients(camera.distortion)},
                                     {"avg_reprojection_error", scalar(camera.rms)}});
}

Result<StereoCalibrationFile> read_stereo_calibration(const std::string& path) {
  auto e = read_opencv_storage(path);
  if (!e) return Error{e.error()};
  StereoCalibrationFile out;
  auto& s = out.stereo;
  auto K1 = checked_intrinsics(path, get_mat3(path, *e, {"M1"}), "M1");
  auto K2 = checked_intrinsics(path, get_mat3(path, *e, {"M2"}), "M2");
  auto D1 = get_distortion(path, *e, {"D1"});
  auto D2 = get_distortion(path, *e, {"D2"});
  auto R = get_mat3(path, *e, {"R"});
  for (const std::string* err : {&K1.error(), &K2.error(), &D1.error(), &D2.error(), &R.error()})
    if (!err->empty()) return Error{*err};
  const Eigen::MatrixXd* T = find_any(*e, {"T"});
  if (!T || T->size() != 3) return Error{path + ": error: 'T' must be a 3-vector"};
  if (std::abs(R->determinant() - 1) > 1e-6 || (*R * R->transpose() - Mat3::Identity()).norm() > 1e-6)
    return Error{path + ": error: 'R' is not a rotation"};
  s.first.K = *K1, s.second.K = *K2;
  s.first.distortion = *D1, s.second.distortion = *D2;
  s.first.size = s.second.size = get_size(*e);
  if (s.first.size.width <= 0 || s.first.size.height <= 0)
    return Error{path + ": error: needs image_width and image_height"};
  s.relative = {*R, Vec3(T->data()[0], T->data()[1], T->data()[2])};
  if (s.relative.t.norm() == 0) return Error{path + ": error: 'T' is zero (no baseline)"};
  s.E = essential_from_pose(s.relative);
  s.F = *fundamental_from_essential(s.E, s.first.K, s.second.K);
  if (auto* r = find_any(*e, {"rms_first"})) s.first.rms = (*r)(0, 0);
  if (auto* r = find_any(*e, {"rms_second"})) s.second.rms = (*r)(0, 0);
  if (auto* r = find_any(*e, {"rms"})) s.rms = (*r)(0, 0);
  // The rectification is recomputed from the calibration rather than trusted from the file.
  auto rect = rectify_calibrated(s);
  if (!rect) return Error{path + ": error: " + rect.error()};
  out.rectification = *rect;
  return out;
}

std::string write_stereo_calibration(const std::string& path, const StereoCalibration& s,
                                     const Rectification& r) {
  // OpenCV's R1/R2: rotation from each original camera frame into the rectified one.
  Mat3 R1 = r.R, R2 = r.R * s.relative.R.transpose();
  // P1, P2 in the rectified frame, as OpenCV's stereoRectify: [A1 | 0] and A2 [I | -R c2].
  Mat34 P1, P2;
  P1 << r.A1, Vec3::Zero();
  P2 << r.A2, r.A2 * (-r.R * (-s.relative.R.transpose() * s.relative.t));
  return write_opencv_storage(
      path, {{"image_width", scalar(s.first.size.width)},
             {"image_height", scalar(s.first.size.height)},
             {"M1", s.first.K},
             {"D1", coefficients(s.first.distortion)},
             {"M2", s.second.K},
             {"D2", coefficients(s.second.distortion)},
             {"R", s.relative.R},
             {"T", s.relative.t},
             {"E", s.E},
             {"F", s.F},
             {"R1", R1},
             {"R2", R2},
             {"P1", P1},
             {"P2", P2},
             {"rectifiedToOriginal1", r.rectified_to_original1()},
             {"rectifiedToOriginal2", r.rectified_to_original2()},
             {"rms_first", scalar(s.first.rms)},
             {"rms_second", scalar(s.second.rms)},
             {"rms", scalar(s.rms)}});
}

}  // namespace hostmath
