// scene/resources.h: textures named by annotations, placeholders for missing files, and
// procedural textures filled by tx_1_0 texture shaders, checked texel by texel.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "render_fixture.h"
#include "runtime/image.h"
#include "scene/resources.h"

namespace {

const std::string kEffects = std::string(FX9_SOURCE_DIR) + "/tests/scene/effects/";

class ResourcesTest : public fx9_test::RenderTest {
 protected:
  std::unique_ptr<rt::Effect> load(const std::string& file) {
    std::string errors;
    auto e = rt::Effect::create_from_file(*renderer_, kEffects + file, {}, errors);
    EXPECT_TRUE(e) << errors;
    return e;
  }
};

const scene::ResourceBinding* find(const scene::Resources& r, const std::string& name) {
  for (const auto& b : r.report)
    if (b.name == name) return &b;
  return nullptr;
}

// The SDK-style effect names its texture with a Windows relative path from its own folder.
TEST_P(ResourcesTest, LoadsThePngAnAnnotationNamesRelativeToTheEffect) {
  auto e = load("sdk_sample.fx");
  ASSERT_TRUE(e);
  scene::Resources res = scene::load_resources(*e, *renderer_);
  const scene::ResourceBinding* b = find(res, "g_MeshTexture");
  ASSERT_TRUE(b);
  ASSERT_EQ(b->status, scene::ResourceBinding::Status::File) << b->note;
  EXPECT_EQ(std::filesystem::canonical(b->path),
            std::filesystem::canonical(std::string(FX9_SOURCE_DIR) + "/data/aloeGT.png"));
  rt::Texture* t = e->get_texture(b->parameter);
  ASSERT_TRUE(t);
  rt::Image want;
  ASSERT_EQ(rt::read_image(std::string(FX9_SOURCE_DIR) + "/data/aloeGT.png", want), "");
  EXPECT_EQ(t->width(), want.width);
  EXPECT_EQ(t->height(), want.height);
  rt::Image got = t->download();
  rt::Image w4 = want.with_channels(got.channels);
  // 8-bit file into an 8-bit texture: exact up to rounding.
  for (uint32_t y = 0; y < want.height; y += 37)
    for (uint32_t x = 0; x < want.width; x += 29)
      EXPECT_NEAR(got.at(x, y, 0), w4.at(x, y, 0), 0.5f / 255) << x << "," << y;
  EXPECT_TRUE(res.warnings.empty()) << res.warnings[0];
  std::string text = scene::format_resources(res.report);
  EXPECT_NE(text.find("g_MeshTexture"), std::string::npos);
  EXPECT_NE(text.find("aloeGT.png"), std::string::npos) << text;
}

// Missing files: a checker (a flat normal map for a normal map) and a warning naming the file.
TEST_P(ResourcesTest, MissingFilesGetPlaceholdersAndWarnings) {
  auto e = load("fxcomposer_material.fx");
  ASSERT_TRUE(e);
  scene::ResourceOptions options;
  options.search_dirs.push_back(std::string(FX9_SOURCE_DIR) + "/data");
  scene::Resources res = scene::load_resources(*e, *renderer_, options);
  ASSERT_EQ(res.warnings.size(), 2u);
  EXPECT_NE(res.warnings[0].find("default_color.dds"), std::string::npos) << res.warnings[0];
  EXPECT_NE(res.warnings[0].find("fxcomposer_material.fx"), std::string::npos);
  EXPECT_NE(res.warnings[1].find("missing_normal.dds"), std::string::npos) << res.warnings[1];
  const scene::ResourceBinding* color = find(res, "gColorTexture");
  const scene::ResourceBinding* normal = find(res, "gNormalTexture");
  ASSERT_TRUE(color && normal);
  EXPECT_EQ(color->status, scene::ResourceBinding::Status::Placeholder);
  EXPECT_EQ(normal->status, scene::ResourceBinding::Status::Placeholder);
  EXPECT_NE(color->note.find("checker"), std::string::npos) << color->note;
  EXPECT_NE(normal->note.find("flat normal"), std::string::npos) << normal->note;
  rt::Texture* nt = e->get_texture(normal->parameter);
  ASSERT_TRUE(nt);
  rt::Image n = nt->download();
  EXPECT_NEAR(n.at(0, 0, 0), 0.5f, 1.0f / 255);
  EXPECT_NEAR(n.at(0, 0, 1), 0.5f, 1.0f / 255);
  EXPECT_NEAR(n.at(0, 0, 2), 1.0f, 1.0f / 255);
  rt::Image c = e->get_texture(color->parameter)->download();
  bool varies = false;
  for (uint32_t y = 0; y < c.height; ++y)
    for (uint32_t x = 0; x < c.width; ++x) varies |= c.at(x, y, 0) != c.at(0, 0, 0);
  EXPECT_TRUE(varies) << "a checker has two greys";
}

// The type follows the sampler that reads a texture when the declaration does not say.
TEST_P(ResourcesTest, TypeFromSamplersAndAnnotations) {
  auto e = effect(
      "texture a < string ResourceName = \"nothing_a.dds\"; >;\n"
      "texture b < string ResourceName = \"nothing_b.dds\"; >;\n"
      "texture c < string File = \"nothing_c.dds\"; string TextureType = \"VOLUME\"; >;\n"
      "textureCUBE d < string name = \"nothing_d.dds\"; >;\n"
      "texture u;\n"
      "sampler sa = sampler_state { Texture = <a>; };\n"
      "sampler3D sb = sampler_state { Texture = <b>; };\n"
      "sampler sc = sampler_state { Texture = <c>; };\n"
      "sampler sd = sampler_state { Texture = <d>; };\n"
      "float4 PS(float3 t : TEXCOORD0) : COLOR { return texCUBE(sa, t) + tex3D(sb, t) + tex3D(sc, t)"
      " + texCUBE(sd, t); }\n"
      "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }\n");
  ASSERT_TRUE(e);
  scene::Resources res = scene::load_resources(*e, *renderer_);
  EXPECT_EQ(find(res, "a")->type, rt::TextureType::Cube);
  EXPECT_EQ(find(res, "b")->type, rt::TextureType::Tex3D);
  EXPECT_EQ(find(res, "c")->type, rt::TextureType::Tex3D);
  EXPECT_EQ(find(res, "d")->type, rt::TextureType::Cube);
  EXPECT_EQ(find(res, "u")->status, scene::ResourceBinding::Status::Unnamed);
  EXPECT_EQ(res.warnings.size(), 4u);
  for (const char* n : {"a", "b", "c", "d"}) {
    rt::Texture* t = e->get_texture(find(res, n)->parameter);
    ASSERT_TRUE(t) << n;
    EXPECT_EQ(t->type(), find(res, n)->type) << n;
  }
  EXPECT_EQ(e->get_texture(find(res, "u")->parameter), nullptr);
}

TEST_P(ResourcesTest, TheShadersReadingWinsOverATypeAnnotation) {
  // The DirectX SDK's StateManager snow.fx annotates a 2D texture type = "CUBE": D3D9 binds the
  // file the host loaded, and a cube texture behind tex2D is a failed draw.
  auto e = effect(
      "texture t < string type = \"CUBE\"; string name = \"nothing.dds\"; >;\n"
      "sampler s = sampler_state { Texture = (t); };\n"
      "float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }\n"
      "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }\n");
  ASSERT_TRUE(e);
  scene::Resources res = scene::load_resources(*e, *renderer_);
  EXPECT_EQ(find(res, "t")->type, rt::TextureType::Tex2D);
  ASSERT_EQ(res.warnings.size(), 2u);  // the disagreement, the missing file
  EXPECT_NE(res.warnings[0].find("type = \"CUBE\", but the shader reads it as a 2D texture"),
            std::string::npos)
      << res.warnings[0];
  rt::Texture* t = e->get_texture(find(res, "t")->parameter);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->type(), rt::TextureType::Tex2D);
  // And it draws.
  rt::Image out = render(*e, 4, 4);
  EXPECT_GT(out.width, 0u);
}

// D3DXFillTextureTX: every texel is the function at the texel's centre with the texel size.
TEST_P(ResourcesTest, ProceduralTexturesMatchTheFunction) {
  auto e = load("sdk_sample.fx");
  ASSERT_TRUE(e);
  scene::Resources res = scene::load_resources(*e, *renderer_);
  auto ramp = [](float u, float v, float su) {
    return std::array<float, 4>{u, v, su * 8, 1 - u * v};
  };
  {  // through a TextureShader variable, float texels
    const scene::ResourceBinding* b = find(res, "g_RampTexture");
    ASSERT_TRUE(b);
    ASSERT_EQ(b->status, scene::ResourceBinding::Status::Procedural) << b->note;
    EXPECT_EQ(b->requested, "GenerateRamp");
    rt::Texture* t = e->get_texture(b->parameter);
    ASSERT_TRUE(t);
    ASSERT_EQ(t->width(), 16u);
    ASSERT_EQ(t->height(), 8u);
    EXPECT_EQ(t->format(), rt::Format::A32B32G32R32F);
    rt::Image img = t->download();
    for (uint32_t y = 0; y < 8; ++y)
      for (uint32_t x = 0; x < 16; ++x) {
        auto want = ramp((float(x) + 0.5f) / 16, (float(y) + 0.5f) / 8, 1.0f / 16);
        for (uint32_t c = 0; c < 4; ++c)
          EXPECT_NEAR(img.at(x, y, c), want[c], 1e-6f) << x << "," << y << " channel " << c;
      }
    // level 1 (8x4) holds the function over its own texels
    rt::Image l1 = t->download(1);
    ASSERT_EQ(l1.width, 8u);
    auto want = ramp(2.5f / 8, 1.5f / 4, 1.0f / 8);
    EXPECT_NEAR(l1.at(2, 1, 0), want[0], 1e-6f);
    EXPECT_NEAR(l1.at(2, 1, 2), want[2], 1e-6f);
  }
  {  // function annotation, Dimensions, the default 8-bit format, two levels
    const scene::ResourceBinding* b = find(res, "g_Ramp8");
    ASSERT_EQ(b->status, scene::ResourceBinding::Status::Procedural) << b->note;
    rt::Texture* t = e->get_texture(b->parameter);
    ASSERT_EQ(t->width(), 32u);
    ASSERT_EQ(t->height(), 4u);
    EXPECT_EQ(t->levels(), 2u);
    EXPECT_EQ(t->format(), rt::Format::A8R8G8B8);
    rt::Image img = t->download();
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 32; ++x) {
        auto want = ramp((float(x) + 0.5f) / 32, (float(y) + 0.5f) / 4, 1.0f / 32);
        for (uint32_t c = 0; c < 4; ++c)  // quantised to 8 bits: half a step
          EXPECT_NEAR(img.at(x, y, c), want[c], 0.5f / 255 + 1e-6f) << x << "," << y;
      }
  }
  {  // a volume: float3 coordinates, w at the slice's texel centres, float3 texel returned
    const scene::ResourceBinding* b = find(res, "g_Volume");
    ASSERT_EQ(b->status, scene::ResourceBinding::Status::Procedural) << b->note;
    rt::Texture* t = e->get_texture(b->parameter);
    ASSERT_EQ(t->type(), rt::TextureType::Tex3D);
    ASSERT_EQ(t->depth(), 4u);
    rt::Image slices = t->download();  // 4 slices of 4 rows, stacked
    ASSERT_EQ(slices.height, 16u);
    for (uint32_t z = 0; z < 4; ++z)
      for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
          float p[3] = {(float(x) + 0.5f) / 4, (float(y) + 0.5f) / 4, (float(z) + 0.5f) / 4};
          for (uint32_t c = 0; c < 3; ++c)  // Pos * 0.5 + Size, the texel size 1/4
            EXPECT_NEAR(slices.at(x, z * 4 + y, c), p[c] * 0.5f + 0.25f, 1e-6f) << x << y << z;
          EXPECT_EQ(slices.at(x, z * 4 + y, 3), 1.0f);
        }
  }
  {  // a cube (read by texCUBE): each face's texel directions, D3D9's face layout
    const scene::ResourceBinding* b = find(res, "g_Cube");
    ASSERT_EQ(b->status, scene::ResourceBinding::Status::Procedural) << b->note;
    rt::Texture* t = e->get_texture(b->parameter);
    ASSERT_EQ(t->type(), rt::TextureType::Cube);
    for (uint32_t f = 0; f < 6; ++f) {
      rt::Image face = t->download(0, f);
      uint32_t x = 1, y = 6;
      float s = 2 * (float(x) + 0.5f) / 8 - 1, tt = 2 * (float(y) + 0.5f) / 8 - 1;
      float d[6][3] = {{1, -tt, -s}, {-1, -tt, s}, {s, 1, tt},
                       {s, -1, -tt}, {s, -tt, 1},  {-s, -tt, -1}};
      for (uint32_t c = 0; c < 3; ++c)
        EXPECT_NEAR(face.at(x, y, c), d[f][c] * 0.5f + 0.5f, 1e-6f) << "face " << f;
    }
  }
  EXPECT_TRUE(res.warnings.empty()) << res.warnings[0];
}

// A fill function with the wrong signature: a warning, the placeholder, no failure.
TEST_P(ResourcesTest, BadFillFunctionWarns) {
  auto e = effect(
      "float4 Bad(float2 p : TEXCOORD0) : COLOR { return 1; }\n"
      "texture t < string function = \"Bad\"; >;\n"
      "texture n < string function = \"Nowhere\"; >;\n"
      "sampler s = sampler_state { Texture = <t>; };\n"
      "sampler sn = sampler_state { Texture = <n>; };\n"
      "float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv) + tex2D(sn, uv); }\n"
      "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }\n");
  ASSERT_TRUE(e);
  scene::Resources res = scene::load_resources(*e, *renderer_);
  ASSERT_EQ(res.warnings.size(), 2u);
  EXPECT_NE(res.warnings[0].find("POSITION and PSIZE"), std::string::npos) << res.warnings[0];
  EXPECT_NE(res.warnings[1].find("'Nowhere' is not defined"), std::string::npos) << res.warnings[1];
  EXPECT_EQ(find(res, "t")->status, scene::ResourceBinding::Status::Placeholder);
  EXPECT_TRUE(e->get_texture(find(res, "t")->parameter));
}

INSTANTIATE_TEST_SUITE_P(Devices, ResourcesTest,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
