// A GL device, a renderer and helpers for runtime tests. Parameterised over the device kinds so
// every render test runs on OSMesa and on EGL.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "runtime/device.h"
#include "runtime/effect.h"
#include "runtime/renderer.h"

namespace rt {
// gtest prints test parameters with this: "OSMesa" rather than "4-byte object <00-00 00-00>".
inline void PrintTo(DeviceKind k, std::ostream* os) { *os << (k == DeviceKind::EGL ? "EGL" : "OSMesa"); }
}  // namespace rt

namespace fx9_test {

class RenderTest : public ::testing::TestWithParam<rt::DeviceKind> {
 protected:
  void SetUp() override;
  // Creates an effect from source; fails the test with the diagnostics when it does not compile.
  std::unique_ptr<rt::Effect> effect(const std::string& source);
  // Renders every pass of technique 0 (or `technique`) as a D3D9 quad into a new target.
  rt::Image render(rt::Effect& e, uint32_t w, uint32_t h,
                   rt::Format format = rt::Format::A32B32G32R32F,
                   const std::string& technique = "");
  // Draws `data` (a triangle list of `layout` vertices) with pass 0 of the current technique
  // into a new, cleared W x H float target (DrawPrimitiveUP with a vertex declaration).
  rt::Image render_primitive(rt::Effect& e, const std::vector<rt::VertexElement>& layout,
                             const std::vector<float>& data, uint32_t w, uint32_t h);

  std::unique_ptr<rt::Device> device_;
  std::unique_ptr<rt::Renderer> renderer_;
  std::vector<std::unique_ptr<rt::Texture>> textures_;
};

std::string device_name(const ::testing::TestParamInfo<rt::DeviceKind>& info);

// One OSMesa device and renderer, for tests of whole pipelines (the tools' rectifier, matcher,
// synthesizer) that need a context but not both device kinds; `load` reads an image of data/.
class OSMesaTest : public ::testing::Test {
 protected:
  void SetUp() override;
  rt::Image load(const std::string& data_file);

  std::unique_ptr<rt::Device> device_;
  std::unique_ptr<rt::Renderer> renderer_;
};

// Compares against a float reference: passes when no channel differs by more than
// `max_error`, except for at most `max_bad_fraction` of the pixels. On failure writes
// <name>.actual.pfm/.png, <name>.expected.*, <name>.diff.* into FX9_TEST_OUTPUT (or the cwd)
// and returns a message naming them; "" on success.
std::string compare_images(const rt::Image& actual, const rt::Image& expected, float max_error,
                           float max_bad_fraction, const std::string& name);

}  // namespace fx9_test
