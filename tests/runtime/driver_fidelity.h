// The fixture of the driver-fidelity tests (issue 20): draws into A8R8G8B8 targets as Wine's
// d3d9 visual tests (dlls/d3d9/tests/visual.c) draw into their back buffer, and compares pixels
// with visual.c's color_match rule. Shared by driver_fidelity_test.cpp and
// driver_fidelity_stages_test.cpp.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render_fixture.h"

namespace fx9_test {

// A D3DCOLOR as the four floats of a COLOR vertex element (r, g, b, a).
inline std::array<float, 4> rgba(uint32_t c) {
  return {float((c >> 16) & 255) / 255.0f, float((c >> 8) & 255) / 255.0f, float(c & 255) / 255.0f,
          float(c >> 24) / 255.0f};
}

class DriverFidelity : public RenderTest {
 protected:
  // Draws the triangle list `data` with pass 0 into a new W x H A8R8G8B8 target cleared to the
  // D3DCOLOR `clear`.
  rt::Image draw(rt::Effect& e, const std::vector<rt::VertexElement>& layout,
                 const std::vector<float>& data, uint32_t clear, uint32_t w = 4, uint32_t h = 4,
                 rt::Format format = rt::Format::A8R8G8B8) {
    textures_.push_back(
        std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D, format, w, h));
    EXPECT_EQ(renderer_->set_render_target(0, textures_.back().get()), "");
    renderer_->clear(rt::kClearTarget, clear, 1.0f, 0);
    uint32_t passes = 0;
    EXPECT_TRUE(e.begin(&passes).ok);
    EXPECT_TRUE(e.begin_pass(0).ok);
    uint32_t stride = 0;
    for (const auto& el : layout) stride += el.components;
    rt::Status s = e.draw_primitive(layout, data.data(), data.size() / stride, false);
    EXPECT_TRUE(s.ok) << s.message;
    EXPECT_TRUE(e.end_pass().ok);
    EXPECT_TRUE(e.end().ok);
    return renderer_->read_target(0);
  }

  // visual.c's color_match on pixel (x, y): "" or what differs.
  static std::string match(const rt::Image& img, uint32_t x, uint32_t y, uint32_t expected,
                           int tolerance) {
    int got[3],
        want[3] = {int((expected >> 16) & 255), int((expected >> 8) & 255), int(expected & 255)};
    bool ok = true;
    for (int c = 0; c < 3; ++c) {
      got[c] = int(std::lround(img.at(x, y, uint32_t(c)) * 255.0f));
      ok = ok && std::abs(got[c] - want[c]) <= tolerance;
    }
    if (ok) return "";
    char b[96];
    std::snprintf(b, sizeof b, "pixel %u,%u is 0x%02x%02x%02x, expected 0x%06x (tolerance %d)", x,
                  y, got[0], got[1], got[2], expected & 0xffffff, tolerance);
    return b;
  }

  // A quad over the whole target as two triangles: `corner(x, y)` (x, y in 0/1) appends a vertex.
  template <typename F>
  static std::vector<float> quad(F corner) {
    std::vector<float> d;
    for (auto [x, y] : {std::pair{0, 0}, {1, 0}, {0, 1}, {1, 0}, {1, 1}, {0, 1}}) corner(x, y, d);
    return d;
  }
  // visual.c's untransformed quad (FVF XYZ | DIFFUSE | SPECULAR) at depth z, covering the target.
  static std::vector<float> untransformed(float z, uint32_t diffuse, uint32_t specular) {
    return quad([&](int x, int y, std::vector<float>& d) {
      for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, z}) d.push_back(f);
      for (float f : rgba(diffuse)) d.push_back(f);
      for (float f : rgba(specular)) d.push_back(f);
    });
  }
  // visual.c's transformed quad (FVF XYZRHW | DIFFUSE | SPECULAR) over a 4x4 target.
  static std::vector<float> transformed(float z, uint32_t diffuse, uint32_t specular) {
    return quad([&](int x, int y, std::vector<float>& d) {
      for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, z, 1.0f}) d.push_back(f);
      for (float f : rgba(diffuse)) d.push_back(f);
      for (float f : rgba(specular)) d.push_back(f);
    });
  }
  const std::vector<rt::VertexElement> kXyz = {{"POSITION0", 3}, {"COLOR0", 4}, {"COLOR1", 4}};
  const std::vector<rt::VertexElement> kXyzrhw = {{"POSITION0", 4}, {"COLOR0", 4}, {"COLOR1", 4}};

  // A 4x4 texture of distinct colours (texel x, y: r = x/3, g = y/3, b = 1).
  rt::Texture& grid() {
    rt::Image img(4, 4, 4);
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x) {
        img.at(x, y, 0) = float(x) / 3.0f;
        img.at(x, y, 1) = float(y) / 3.0f;
        img.at(x, y, 2) = 1.0f;
        img.at(x, y, 3) = 1.0f;
      }
    return texture(rt::Format::A8R8G8B8, img);
  }
  rt::Texture& texture(rt::Format format, const rt::Image& img) {
    textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D, format,
                                                      img.width, img.height));
    EXPECT_EQ(textures_.back()->upload(img), "");
    return *textures_.back();
  }
  static uint32_t grid_color(uint32_t x, uint32_t y) {
    return (x * 85) << 16 | (y * 85) << 8 | 0xff;
  }
};

}  // namespace fx9_test
