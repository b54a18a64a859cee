// rt::Shader: stand-alone vertex and pixel shader files run without an effect, as a D3D9
// program runs them (SetVertexShader / SetPixelShader, SetTexture(stage),
// SetShaderConstantF, per-stage constant tables). References are exact values the inputs
// determine; the tolerance is float round-off.
#include <fstream>

#include "render_fixture.h"
#include "runtime/shader.h"

namespace {

class ShaderTest : public fx9_test::RenderTest {
 protected:
  // ctest runs the OSMesa and EGL instances as separate processes at once: a file per instance.
  std::string write(const std::string& name, const std::string& text) {
    std::string path = ::testing::TempDir() + "fx9_shader_test_" +
                       fx9_test::device_name({GetParam(), 0}) + "_" + name;
    std::ofstream(path) << text;
    return path;
  }
  std::unique_ptr<rt::Shader> shader(const rt::Shader::Source& vs, const rt::Shader::Source& ps) {
    std::string errors;
    fx::CompileOptions options;
    options.translate.use_cache = false;
    auto s = rt::Shader::create(*renderer_, vs, ps, options, errors);
    EXPECT_TRUE(s) << errors;
    return s;
  }
  rt::Image draw(rt::Shader& s, uint32_t w, uint32_t h) {
    target_ = std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                            rt::Format::A32B32G32R32F, w, h);
    EXPECT_EQ(renderer_->set_render_target(0, target_.get()), "");
    rt::Status st = s.draw_quad();
    EXPECT_TRUE(st.ok) << st.message;
    return renderer_->read_target(0);
  }
  std::unique_ptr<rt::Texture> target_;
};

TEST_P(ShaderTest, PixelShaderAloneReadsTheDevicesTextureAndRegisters) {
  auto s = shader({}, {write("ps.psh", R"(
sampler2D image : register(s0);
float4 tint : register(c2);
float4 main(float2 uv : TEXCOORD0) : COLOR { return tex2D(image, uv) * tint; }
)"),
                       "ps_2_0"});
  ASSERT_TRUE(s);
  rt::Image img(4, 4, 4);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x)
      for (uint32_t c = 0; c < 4; ++c) img.at(x, y, c) = float(x + 4 * y + c) / 32.0f;
  rt::Texture tex(*device_, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, 4, 4);
  ASSERT_EQ(tex.upload(img), "");
  ASSERT_EQ(renderer_->set_texture(0, &tex), "");
  const float tint[4] = {1, 0.5f, 2, 1};
  ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Pixel, 2, tint, 1), "");
  rt::Image got = draw(*s, 4, 4);
  // D3D9's default sampler is point-filtered and the quad maps texel centres to pixel centres.
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x)
      for (uint32_t c = 0; c < 4; ++c)
        EXPECT_NEAR(got.at(x, y, c), img.at(x, y, c) * tint[c], 1e-6) << x << "," << y << "," << c;
}

TEST_P(ShaderTest, VertexAndPixelFilesLinkWithTheirOwnConstantTables) {
  auto s = shader({write("vs.vsh", R"(
float4x4 wvp;
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; float4 colour : COLOR0; };
VSOut main(float4 p : POSITION, float2 uv : TEXCOORD0) {
  VSOut o; o.pos = mul(p, wvp); o.uv = uv; o.colour = float4(uv, 0.5, 1); return o;
}
)"),
                   "vs_2_0"},
                  {write("vs_ps.psh", R"(
float scale = 2;
float4 main(float2 uv : TEXCOORD0, float4 colour : COLOR0) : COLOR { return float4(uv, 0, 1) * scale + colour.z; }
)"),
                   "ps_2_0"});
  ASSERT_TRUE(s);
  rt::Parameters& vs = s->constants(rt::ShaderStage::Vertex);
  rt::Parameters& ps = s->constants(rt::ShaderStage::Pixel);
  EXPECT_EQ(vs.parameter_by_name(rt::kNoHandle, "scale"), rt::kNoHandle);  // tables are per stage
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  ASSERT_TRUE(vs.set_matrix(vs.parameter_by_name(rt::kNoHandle, "wvp"), identity).ok);
  ASSERT_TRUE(ps.set_float(ps.parameter_by_name(rt::kNoHandle, "scale"), 0.5f).ok);
  rt::Image got = draw(*s, 8, 4);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      float u = (x + 0.5f) / 8, v = (y + 0.5f) / 4;  // D3D9's pixel centres, exactly
      EXPECT_NEAR(got.at(x, y, 0), u * 0.5f + 0.5f, 1e-6) << x << "," << y;
      EXPECT_NEAR(got.at(x, y, 1), v * 0.5f + 0.5f, 1e-6) << x << "," << y;
      EXPECT_NEAR(got.at(x, y, 3), 1.0f, 1e-6);
    }
}

TEST_P(ShaderTest, TheLaterOfATableWriteAndADeviceRegisterWriteWins) {
  auto s = shader({}, {write("order.psh", R"(
float4 k : register(c0);
float4 main() : COLOR { return k; }
)"),
                       "ps_3_0"});
  ASSERT_TRUE(s);
  rt::Parameters& ps = s->constants(rt::ShaderStage::Pixel);
  rt::Handle k = ps.parameter_by_name(rt::kNoHandle, "k");
  ASSERT_TRUE(ps.set_vector(k, {1, 1, 1, 1}).ok);
  const float device[4] = {0.25f, 0.25f, 0.25f, 0.25f};
  ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Pixel, 0, device, 1), "");
  EXPECT_NEAR(draw(*s, 2, 2).at(1, 1, 0), 0.25f, 1e-6);
  ASSERT_TRUE(ps.set_vector(k, {0.75f, 0, 0, 0}).ok);
  EXPECT_NEAR(draw(*s, 2, 2).at(1, 1, 0), 0.75f, 1e-6);
}

TEST_P(ShaderTest, BadFilesFailWithLocatedErrors) {
  std::string errors;
  fx::CompileOptions options;
  EXPECT_FALSE(rt::Shader::create(*renderer_, {}, {}, options, errors));
  EXPECT_NE(errors.find("a vertex or a pixel shader"), std::string::npos) << errors;
  std::string path = write("broken.psh", "float4 main() : COLOR {\n  return undefined_thing;\n}\n");
  EXPECT_FALSE(rt::Shader::create(*renderer_, {}, {path, "ps_2_0"}, options, errors));
  EXPECT_NE(errors.find(path + ":2:"), std::string::npos) << errors;
}

INSTANTIATE_TEST_SUITE_P(Devices, ShaderTest,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
