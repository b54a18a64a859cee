#include "render_fixture.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace fx9_test {

void RenderTest::SetUp() {
  std::string error;
  device_ = rt::create_device(GetParam(), error);
  ASSERT_TRUE(device_) << "no " << (GetParam() == rt::DeviceKind::EGL ? "EGL" : "OSMesa")
                       << " device: " << error;
  renderer_ = std::make_unique<rt::Renderer>(*device_);
}

void OSMesaTest::SetUp() {
  std::string error;
  device_ = rt::create_device(rt::DeviceKind::OSMesa, error);
  ASSERT_TRUE(device_) << "no OSMesa device: " << error;
  renderer_ = std::make_unique<rt::Renderer>(*device_);
}

rt::Image OSMesaTest::load(const std::string& data_file) {
  rt::Image image;
  EXPECT_EQ(rt::read_image(std::string(FX9_SOURCE_DIR) + "/data/" + data_file, image), "");
  return image;
}

std::unique_ptr<rt::Effect> RenderTest::effect(const std::string& source) {
  std::string errors;
  fx::CompileOptions options;
  auto e = rt::Effect::create_from_memory(*renderer_, "test.fx", source, options, errors);
  EXPECT_TRUE(e) << errors;
  return e;
}

rt::Image RenderTest::render(rt::Effect& e, uint32_t w, uint32_t h, rt::Format format,
                             const std::string& technique) {
  textures_.push_back(
      std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D, format, w, h));
  EXPECT_EQ(renderer_->set_render_target(0, textures_.back().get()), "");
  EXPECT_EQ(renderer_->check_framebuffer(), "");
  renderer_->clear(rt::kClearTarget, 0, 1.0f, 0);
  if (!technique.empty()) {
    EXPECT_TRUE(e.set_technique(e.technique_by_name(technique)).ok);
  }
  uint32_t passes = 0;
  rt::Status s = e.begin(&passes);
  EXPECT_TRUE(s.ok) << s.message;
  for (uint32_t p = 0; p < passes; ++p) {
    s = e.begin_pass(p);
    EXPECT_TRUE(s.ok) << s.message;
    s = e.draw_quad();
    EXPECT_TRUE(s.ok) << s.message;
    s = e.end_pass();
    EXPECT_TRUE(s.ok) << s.message;
  }
  s = e.end();
  EXPECT_TRUE(s.ok) << s.message;
  return renderer_->read_target(0);
}

rt::Image RenderTest::render_primitive(rt::Effect& e, const std::vector<rt::VertexElement>& layout,
                                       const std::vector<float>& data, uint32_t w, uint32_t h) {
  textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                                    rt::Format::A32B32G32R32F, w, h));
  EXPECT_EQ(renderer_->set_render_target(0, textures_.back().get()), "");
  renderer_->clear(rt::kClearTarget, 0, 1.0f, 0);
  uint32_t passes = 0;
  EXPECT_TRUE(e.begin(&passes).ok);
  EXPECT_TRUE(e.begin_pass(0).ok);
  uint32_t stride = 0;
  for (const auto& el : layout) stride += el.components;
  rt::Status s = e.draw_primitive(layout, data.data(), stride ? data.size() / stride : 0, false);
  EXPECT_TRUE(s.ok) << s.message;
  EXPECT_TRUE(e.end_pass().ok);
  EXPECT_TRUE(e.end().ok);
  return renderer_->read_target(0);
}

std::string device_name(const ::testing::TestParamInfo<rt::DeviceKind>& info) {
  return info.param == rt::DeviceKind::EGL ? "EGL" : "OSMesa";
}

std::string compare_images(const rt::Image& actual, const rt::Image& expected, float max_error,
                           float max_bad_fraction, const std::string& name) {
  if (actual.width != expected.width || actual.height != expected.height ||
      actual.channels != expected.channels)
    return "size mismatch: actual " + std::to_string(actual.width) + "x" +
           std::to_string(actual.height) + "x" + std::to_string(actual.channels) + ", expected " +
           std::to_string(expected.width) + "x" + std::to_string(expected.height) + "x" +
           std::to_string(expected.channels);
  size_t bad = 0, pixels = size_t(actual.width) * actual.height;
  float worst = 0;
  rt::Image diff(actual.width, actual.height, actual.channels);
  for (size_t i = 0; i < pixels; ++i) {
    bool pixel_bad = false;
    for (uint32_t c = 0; c < actual.channels; ++c) {
      float d =
          std::fabs(actual.data[i * actual.channels + c] - expected.data[i * actual.channels + c]);
      if (std::isnan(d)) d = 1e9f;
      diff.data[i * actual.channels + c] = d;
      worst = std::max(worst, d);
      pixel_bad = pixel_bad || d > max_error;
    }
    bad += pixel_bad ? 1 : 0;
  }
  if (double(bad) <= double(max_bad_fraction) * double(pixels)) return "";
  const char* dir_env = std::getenv("FX9_TEST_OUTPUT");
  std::filesystem::path dir = dir_env ? dir_env : ".";
  std::filesystem::create_directories(dir);
  auto save = [&](const rt::Image& img, const std::string& what) {
    std::string base = (dir / (name + "." + what)).string();
    rt::Image three = img.channels == 1 || img.channels == 3 ? img : img.with_channels(3);
    (void)rt::write_image(base + ".pfm", three);
    (void)rt::write_image(base + ".png", img);
  };
  save(actual, "actual");
  save(expected, "expected");
  save(diff, "diff");
  return std::to_string(bad) + " of " + std::to_string(pixels) + " pixels differ by more than " +
         std::to_string(max_error) + " (worst " + std::to_string(worst) + "); wrote " +
         (dir / name).string() + ".{actual,expected,diff}.{pfm,png}";
}

}  // namespace fx9_test
