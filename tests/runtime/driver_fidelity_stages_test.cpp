// What Windows' D3D9 drivers draw through the texture stages, the alpha test, blending and ps_1_x
// / ps_2_0 arithmetic (issue 20, continued from driver_fidelity_test.cpp). The expected colours
// are the measurements Wine's d3d9 visual tests record (dlls/d3d9/tests/visual.c: each
// color_match(..., expected, tolerance) there passed on Windows drivers); each test names the
// visual.c test and rows it follows, and takes visual.c's tolerance. visual.c draws 640x480 quads
// and probes their centres; here the same quads cover a 4x4 or 8x8 target.
#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "driver_fidelity.h"

namespace {

using fx9_test::rgba;

class DriverFidelityStages : public fx9_test::DriverFidelity {
 protected:
  // A new W x H target of `format`, bound as render target 0 and cleared to `clear`.
  rt::Texture& target(uint32_t clear, uint32_t w = 4, uint32_t h = 4,
                      rt::Format format = rt::Format::A8R8G8B8) {
    textures_.push_back(
        std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D, format, w, h));
    EXPECT_EQ(renderer_->set_render_target(0, textures_.back().get()), "");
    renderer_->clear(rt::kClearTarget, clear, 1.0f, 0);
    return *textures_.back();
  }
  // Draws the triangle list `data` with pass 0 into the bound target.
  void draw_on(rt::Effect& e, const std::vector<rt::VertexElement>& layout,
               const std::vector<float>& data) {
    uint32_t passes = 0, stride = 0;
    ASSERT_TRUE(e.begin(&passes).ok);
    ASSERT_TRUE(e.begin_pass(0).ok);
    for (const auto& el : layout) stride += el.components;
    rt::Status s = e.draw_primitive(layout, data.data(), data.size() / stride, false);
    EXPECT_TRUE(s.ok) << s.message;
    EXPECT_TRUE(e.end_pass().ok);
    EXPECT_TRUE(e.end().ok);
  }
  // visual.c's color_match on all four channels (the tests that read the target without
  // getPixelColor's mask, as test_texture_blending does).
  static std::string match4(const rt::Image& img, uint32_t x, uint32_t y, uint32_t expected,
                            int tolerance) {
    int got[4], want[4] = {int((expected >> 16) & 255), int((expected >> 8) & 255),
                           int(expected & 255), int(expected >> 24)};
    bool ok = true;
    for (int c = 0; c < 4; ++c) {
      got[c] = int(std::lround(img.at(x, y, uint32_t(c)) * 255.0f));
      ok = ok && std::abs(got[c] - want[c]) <= tolerance;
    }
    if (ok) return "";
    char b[112];
    std::snprintf(b, sizeof b, "pixel %u,%u is 0x%02x%02x%02x%02x, expected 0x%08x (tolerance %d)",
                  x, y, got[3], got[0], got[1], got[2], expected, tolerance);
    return b;
  }
  // A 1x1 texture of one D3DCOLOR.
  rt::Texture& texel(uint32_t c, rt::Format format = rt::Format::A8R8G8B8) {
    rt::Image img(1, 1, 4);
    auto f = rgba(c);
    for (uint32_t k = 0; k < 4; ++k) img.data[k] = f[k];
    return texture(format, img);
  }
  // visual.c's untransformed quad over the target with a diffuse colour (FVF XYZ | DIFFUSE).
  static std::vector<float> diffuse_quad(uint32_t diffuse, float z = 0.1f) {
    return quad([&](int x, int y, std::vector<float>& d) {
      for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, z}) d.push_back(f);
      for (float f : rgba(diffuse)) d.push_back(f);
    });
  }
  // The quad with no colour (FVF XYZ).
  static std::vector<float> plain_quad() {
    return quad([&](int x, int y, std::vector<float>& d) {
      for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f}) d.push_back(f);
    });
  }
  const std::vector<rt::VertexElement> kDiffuse = {{"POSITION0", 3}, {"COLOR0", 4}};
  const std::vector<rt::VertexElement> kPlain = {{"POSITION0", 3}};
  static constexpr const char* kUnlit = "Lighting = FALSE; ZEnable = FALSE; CullMode = NONE; ";
};

// ---- vertex processing ----

// test_vertex_blending on a 10x10 target: VertexBlend = 3WEIGHTS over world matrices 0..3
// translating by (-4, 4), (-4, -4), (4, -4), (4, 4), the view scaling by 0.2, and three blend
// weights per vertex (the fourth matrix takes 1 - their sum): weights 0 put the white quad in the
// upper right corner, 0.25 each in the centre, (0.5, 0, 0) at the top centre, and one weight per
// corner vertex stretch it over the target. visual.c's probes at (64 | 320 | 576, 48 | 240 | 432)
// of 640x480 are pixels (1 | 5 | 9, 1 | 5 | 9) here; white where the quad is, the black clear
// elsewhere, tolerance 1.
TEST_P(DriverFidelityStages, VertexBlendOverFourWorldMatrices) {
  const float view[16] = {0.2f, 0, 0, 0, 0, 0.2f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float worlds[4][16] = {{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -4, 4, 0, 1},
                               {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -4, -4, 0, 1},
                               {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, -4, 0, 1},
                               {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 4, 0, 1}};
  ASSERT_EQ(renderer_->set_transform(2, view), "");
  for (uint32_t k = 0; k < 4; ++k) ASSERT_EQ(renderer_->set_transform(256 + k, worlds[k]), "");
  using Weights =
      std::array<std::array<float, 3>, 4>;  // per corner: (-1, 1), (1, 1), (-1, -1), (1, -1)
  struct Row {
    const char* what;
    Weights weights;
    std::vector<std::pair<uint32_t, uint32_t>> quad, empty;
  } rows[] = {
      {"upper right", {}, {{9, 1}}, {{1, 1}, {1, 9}, {9, 9}, {5, 5}}},
      {"center",
       {{{0.25f, 0.25f, 0.25f},
         {0.25f, 0.25f, 0.25f},
         {0.25f, 0.25f, 0.25f},
         {0.25f, 0.25f, 0.25f}}},
       {{5, 5}},
       {{1, 1}, {9, 1}, {1, 9}, {9, 9}}},
      {"upper center",
       {{{0.5f, 0, 0}, {0.5f, 0, 0}, {0.5f, 0, 0}, {0.5f, 0, 0}}},
       {{5, 1}},
       {{5, 5}, {1, 1}, {9, 1}}},
      {"full screen",
       {{{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
       {{5, 1}, {5, 5}, {1, 1}, {9, 1}, {1, 9}, {9, 9}},
       {}},
  };
  auto e = effect(std::string("technique T { pass P { FVF = XYZB3; ") + kUnlit +
                  "VertexBlend = 3WEIGHTS; } }");
  ASSERT_TRUE(e);
  for (const Row& r : rows) {
    auto data = quad([&](int x, int y, std::vector<float>& d) {
      for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.0f}) d.push_back(f);
      for (float f : r.weights[size_t(y * 2 + x)]) d.push_back(f);
    });
    rt::Image got = draw(*e, {{"POSITION0", 3}, {"BLENDWEIGHT0", 3}}, data, 0xff000000, 10, 10);
    for (auto [x, y] : r.quad) EXPECT_EQ(match(got, x, y, 0x00ffffff, 1), "") << r.what;
    for (auto [x, y] : r.empty) EXPECT_EQ(match(got, x, y, 0x00000000, 1), "") << r.what;
  }
}

// ---- texture stage operations ----

// texop_test: a 1x1 texture 0x9900ff00, diffuse 0x55ff0000, ColorArg0/1/2 = DIFFUSE / TEXTURE /
// TFACTOR, TextureFactor 0xdd333333, stage 1 disabled; every D3DTOP but the BUMPENVMAP ones
// ("have their own tests") with visual.c's result, tolerance 3.
TEST_P(DriverFidelityStages, TexopEveryOperation) {
  const std::pair<const char*, uint32_t> rows[] = {
      {"SELECTARG1", 0x0000ff00},
      {"SELECTARG2", 0x00333333},
      {"MODULATE", 0x00003300},
      {"MODULATE2X", 0x00006600},
      {"MODULATE4X", 0x0000cc00},
      {"ADD", 0x0033ff33},
      {"ADDSIGNED", 0x0000b200},
      {"ADDSIGNED2X", 0x0000ff00},
      {"SUBTRACT", 0x0000cc00},
      {"ADDSMOOTH", 0x0033ff33},
      {"BLENDDIFFUSEALPHA", 0x00227722},
      {"BLENDTEXTUREALPHA", 0x0014ad14},
      {"BLENDFACTORALPHA", 0x0007e407},
      {"BLENDTEXTUREALPHAPM", 0x0014ff14},
      {"BLENDCURRENTALPHA", 0x00227722},
      {"MODULATEALPHA_ADDCOLOR", 0x001fff1f},
      {"MODULATECOLOR_ADDALPHA", 0x0099cc99},
      {"MODULATEINVALPHA_ADDCOLOR", 0x0014ff14},
      {"MODULATEINVCOLOR_ADDALPHA", 0x00cc99cc},
      {"DOTPRODUCT3", 0x00999999},
      {"MULTIPLYADD", 0x00ff3300},
      {"LERP", 0x00003333},
  };
  rt::Texture& tex = texel(0x9900ff00);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f, x ? 1.0f : -1.0f, y ? -1.0f : 1.0f})
      d.push_back(f);
    for (float f : rgba(0x55ff0000)) d.push_back(f);
  });
  for (auto [op, want] : rows) {
    auto e = effect(
        std::string("texture Tex; technique T { pass P { FVF = XYZ | DIFFUSE | TEX1; ") + kUnlit +
        "Texture[0] = <Tex>; ColorArg0[0] = DIFFUSE; ColorArg1[0] = TEXTURE; ColorArg2[0] = "
        "TFACTOR; "
        "ColorOp[1] = DISABLE; TextureFactor = 0xdd333333; ColorOp[0] = " +
        op + "; } }");
    ASSERT_TRUE(e) << op;
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
    rt::Image got = draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 2}, {"COLOR0", 4}}, data, 0);
    EXPECT_EQ(match(got, 2, 2, want, 3), "") << op;
  }
}

// texop_range_test: the stages' results are clamped to [0, 1] between stages. White diffuse,
// TextureFactor 0x80808080: DIFFUSE + DIFFUSE, then - TFACTOR gives 0x00808080 ("Range > 1.0");
// a black texture - TFACTOR, then + DIFFUSE gives 0x00ffffff ("Range < 0.0"). Tolerance 1.
TEST_P(DriverFidelityStages, TexopRangeIsClampedBetweenStages) {
  rt::Texture& black = texel(0x00000000);
  const std::pair<const char*, uint32_t> rows[] = {
      {"ColorArg1[0] = DIFFUSE; ColorArg2[0] = DIFFUSE; ColorOp[0] = ADD; "
       "ColorArg1[1] = CURRENT; ColorArg2[1] = TFACTOR; ColorOp[1] = SUBTRACT;",
       0x00808080},
      {"Texture[0] = <Tex>; ColorArg1[0] = TEXTURE; ColorArg2[0] = TFACTOR; ColorOp[0] = SUBTRACT; "
       "ColorArg1[1] = CURRENT; ColorArg2[1] = DIFFUSE; ColorOp[1] = ADD;",
       0x00ffffff},
  };
  for (auto [states, want] : rows) {
    auto e = effect(std::string("texture Tex; technique T { pass P { FVF = XYZ | DIFFUSE; ") +
                    kUnlit + "TextureFactor = 0x80808080; " + states + " } }");
    ASSERT_TRUE(e) << states;
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &black).ok);
    EXPECT_EQ(match(draw(*e, kDiffuse, diffuse_quad(0xffffffff), 0), 2, 2, want, 1), "") << states;
  }
}

// alphareplicate_test: SELECTARG1 of DIFFUSE | ALPHAREPLICATE on diffuse 0x80ff00ff gives
// 0x00808080 (tolerance 1).
TEST_P(DriverFidelityStages, AlphaReplicateArgument) {
  auto e = effect(std::string("technique T { pass P { FVF = XYZ | DIFFUSE; ") + kUnlit +
                  "ColorOp[0] = SELECTARG1; ColorArg1[0] = DIFFUSE | ALPHAREPLICATE; } }");
  ASSERT_TRUE(e);
  EXPECT_EQ(match(draw(*e, kDiffuse, diffuse_quad(0x80ff00ff), 0), 2, 2, 0x00808080, 1), "");
}

// dp3_alpha_test: DOTPRODUCT3 writes its result to alpha as well, whatever AlphaOp says: diffuse
// 0x408080c0 . TextureFactor 0xffffffff (the stage's AlphaOp selects the diffuse alpha 0x40),
// then stage 1 selects CURRENT | ALPHAREPLICATE: 0x00808080, tolerance 4.
TEST_P(DriverFidelityStages, DotProduct3WritesAlphaToo) {
  auto e = effect(std::string("technique T { pass P { FVF = XYZ | DIFFUSE; ") + kUnlit +
                  "TextureFactor = 0xffffffff; ColorOp[0] = DOTPRODUCT3; ColorArg1[0] = DIFFUSE; "
                  "ColorArg2[0] = TFACTOR; AlphaOp[0] = SELECTARG1; AlphaArg1[0] = DIFFUSE; "
                  "ColorOp[1] = SELECTARG1; ColorArg1[1] = CURRENT | ALPHAREPLICATE; AlphaOp[1] = "
                  "DISABLE; } }");
  ASSERT_TRUE(e);
  EXPECT_EQ(match(draw(*e, kDiffuse, diffuse_quad(0x408080c0), 0), 2, 2, 0x00808080, 4), "");
}

// tssargtemp_test: stage 1 writes TFACTOR (0x0000ff00) to TEMP (ResultArg), leaving CURRENT the
// red diffuse; stage 2 adds CURRENT and TEMP: 0x00ffff00, exact.
TEST_P(DriverFidelityStages, ResultArgTemp) {
  auto e = effect(
      std::string("technique T { pass P { FVF = XYZ | DIFFUSE; ") + kUnlit +
      "TextureFactor = 0x0000ff00; ColorOp[0] = SELECTARG1; ColorArg1[0] = DIFFUSE; "
      "ColorOp[1] = SELECTARG1; ColorArg1[1] = TFACTOR; ResultArg[1] = TEMP; "
      "ColorOp[2] = ADD; ColorArg1[2] = CURRENT; ColorArg2[2] = TEMP; ColorOp[3] = DISABLE; } }");
  ASSERT_TRUE(e);
  EXPECT_EQ(match(draw(*e, kDiffuse, diffuse_quad(0x00ff0000), 0), 2, 2, 0x00ffff00, 0), "");
}

// test_texture_blending: chains of stages with TEMP, per-stage CONSTANT, disabled alpha
// operations and BUMPENVMAP stages, on diffuse 0x80ffff02. The bump map is a 1x1 V8U8 texel
// (du 0, dv -1/127) with BumpEnvMat (1, 1, 0, 0), the other texture a 1x1 0x00ff0000 (alpha 0).
// Every stage starts from visual.c's default_stage_state (both operations DISABLE, stage 0
// included); visual.c reads the target with its alpha, tolerance 1. The rows: a disabled stage 0
// passes the diffuse; TEMP starts as 0; a disabled AlphaOp passes CURRENT's alpha; a BUMPENVMAP
// stage's alpha operation and ResultArg are ignored (CURRENT and TEMP keep their values).
TEST_P(DriverFidelityStages, TextureBlendingChains) {
  const char* bump =
      "ColorOp[%d] = BUMPENVMAP; BumpEnvMat00[%d] = 1.0; BumpEnvMat01[%d] = 1.0; "
      "BumpEnvMat10[%d] = 0.0; BumpEnvMat11[%d] = 0.0; ";
  auto bump_stage = [&](int s, const std::string& more) {
    char b[256];
    std::snprintf(b, sizeof b, bump, s, s, s, s, s);
    return "Texture[" + std::to_string(s) + "] = <Bump>; " + b + more;
  };
  struct Row {
    uint32_t expected;
    std::vector<std::string>
        stages;  // each stage's states; "Texture[i] = <Red>;" names the red texture
  } rows[] = {
      {0x80ffff02, {""}},
      {0x80ffff02, {"ColorOp[0] = SELECTARG1; ColorArg1[0] = CURRENT;"}},
      {0x80ffff02,
       {"ColorOp[0] = SELECTARG1; ColorArg1[0] = CURRENT; AlphaOp[0] = SELECTARG1; AlphaArg1[0] = "
        "CURRENT;"}},
      {0x80ffff02,
       {"ColorOp[0] = SELECTARG1; ColorArg1[0] = DIFFUSE; AlphaOp[0] = SELECTARG1; AlphaArg1[0] = "
        "DIFFUSE;"}},
      {0x00000000,
       {"ColorOp[0] = SELECTARG1; ColorArg1[0] = TEMP; AlphaOp[0] = SELECTARG1; AlphaArg1[0] = "
        "TEMP;"}},
      {0x80f0f000,
       {"ColorOp[0] = SELECTARG1; ColorArg1[0] = CURRENT;",
        "ColorOp[1] = SUBTRACT; ColorArg1[1] = CURRENT; ColorArg2[1] = CONSTANT; Constant[1] = "
        "0x0f0f0f0f;"}},
      {0x71f0f000,
       {"ColorOp[0] = SELECTARG1; ColorArg1[0] = CURRENT; AlphaOp[0] = SELECTARG1; AlphaArg1[0] = "
        "CURRENT;",
        "ColorOp[1] = SUBTRACT; ColorArg1[1] = CURRENT; ColorArg2[1] = CONSTANT; AlphaOp[1] = "
        "SUBTRACT; "
        "AlphaArg1[1] = CURRENT; AlphaArg2[1] = CONSTANT; Constant[1] = 0x0f0f0f0f;"}},
      {0x80ff0000,
       {bump_stage(0, "AlphaOp[0] = SELECTARG1; AlphaArg1[0] = TEXTURE;"),
        "Texture[1] = <Red>; ColorOp[1] = MODULATE;"}},
      {0x80ff0000,
       {bump_stage(0, "AlphaOp[0] = SELECTARG1; AlphaArg1[0] = DIFFUSE;"),
        "Texture[1] = <Red>; ColorOp[1] = MODULATE;"}},
      {0x80ff0000,
       {bump_stage(0, "AlphaOp[0] = SELECTARG1; AlphaArg1[0] = TEMP;"),
        "Texture[1] = <Red>; ColorOp[1] = MODULATE; AlphaOp[1] = SELECTARG1; AlphaArg1[1] = "
        "CURRENT;"}},
      {0x00ff0000,
       {bump_stage(0, "AlphaOp[0] = SELECTARG1; AlphaArg1[0] = TEMP;"),
        "Texture[1] = <Red>; ColorOp[1] = MODULATE; ColorArg1[1] = TEXTURE; ColorArg2[1] = "
        "CURRENT; "
        "AlphaOp[1] = SELECTARG1; AlphaArg1[1] = TEMP;"}},
      {0x80ff0000,
       {bump_stage(0,
                   "AlphaOp[0] = ADD; AlphaArg1[0] = DIFFUSE; AlphaArg2[0] = CONSTANT; Constant[0] "
                   "= 0x0fffffff;"),
        "Texture[1] = <Red>; ColorOp[1] = MODULATE; ColorArg1[1] = TEXTURE; ColorArg2[1] = "
        "CURRENT; "
        "AlphaOp[1] = SELECTARG1; AlphaArg1[1] = CURRENT;"}},
      {0x80ff0000,
       {bump_stage(0,
                   "AlphaOp[0] = MODULATE2X; AlphaArg1[0] = DIFFUSE; AlphaArg2[0] = CONSTANT; "
                   "Constant[0] = 0x01ffffff;"),
        "Texture[1] = <Red>; ColorOp[1] = MODULATE; ColorArg1[1] = TEXTURE; ColorArg2[1] = "
        "CURRENT; "
        "AlphaOp[1] = SELECTARG1; AlphaArg1[1] = CURRENT;"}},
      {0x80ffff00,
       {bump_stage(0,
                   "AlphaOp[0] = MODULATE2X; AlphaArg1[0] = CURRENT; AlphaArg2[0] = CONSTANT; "
                   "Constant[0] = 0x01ffffff;"),
        "Texture[1] = <Red>; ColorOp[1] = MODULATE; ColorArg1[1] = CURRENT; ColorArg2[1] = "
        "CURRENT; "
        "AlphaOp[1] = SELECTARG1; AlphaArg1[1] = CURRENT; AlphaArg2[1] = CONSTANT; AlphaArg0[1] = "
        "CONSTANT;"}},
      {0x01234567,
       {"ColorOp[0] = SELECTARG1; ColorArg1[0] = CONSTANT; AlphaOp[0] = SELECTARG1; AlphaArg1[0] = "
        "CONSTANT; "
        "ResultArg[0] = TEMP; Constant[0] = 0x01234567;",
        bump_stage(1, "AlphaOp[1] = SELECTARG1; AlphaArg1[1] = TEMP; ResultArg[1] = TEMP;"),
        "Texture[2] = <Red>; ColorOp[2] = SELECTARG1; ColorArg1[2] = TEXTURE; AlphaOp[2] = "
        "SELECTARG1; "
        "AlphaArg1[2] = TEXTURE;",
        "ColorOp[3] = SELECTARG1; ColorArg1[3] = TEMP; AlphaOp[3] = SELECTARG1; AlphaArg1[3] = "
        "TEMP;"}},
      {0x00234567,
       {"ColorOp[0] = SELECTARG1; ColorArg1[0] = CONSTANT; AlphaOp[0] = SELECTARG1; AlphaArg1[0] = "
        "CONSTANT; "
        "ResultArg[0] = TEMP; Constant[0] = 0x01234567;",
        bump_stage(1, "AlphaOp[1] = SELECTARG1; AlphaArg1[1] = TEMP;"),
        "Texture[2] = <Red>; ColorOp[2] = SELECTARG1; ColorArg1[2] = TEXTURE; AlphaOp[2] = "
        "SELECTARG1; "
        "AlphaArg1[2] = TEXTURE;",
        "ColorOp[3] = SELECTARG1; ColorArg1[3] = TEMP;"}},
      {0x01234567,
       {"ColorOp[0] = SELECTARG1; ColorArg1[0] = CONSTANT; AlphaOp[0] = SELECTARG1; AlphaArg1[0] = "
        "CONSTANT; "
        "ResultArg[0] = CURRENT; Constant[0] = 0x01234567;",
        bump_stage(1, "AlphaOp[1] = SELECTARG1; AlphaArg1[1] = TEMP; ResultArg[1] = TEMP;"),
        "Texture[2] = <Red>; ColorOp[2] = SELECTARG1; ColorArg1[2] = TEXTURE; AlphaOp[2] = "
        "SELECTARG1; "
        "AlphaArg1[2] = TEXTURE; ResultArg[2] = TEMP;",
        "ColorOp[3] = SELECTARG1; ColorArg1[3] = CURRENT; AlphaOp[3] = SELECTARG1; AlphaArg1[3] = "
        "CURRENT; "
        "ResultArg[3] = CURRENT;"}},
  };
  rt::Image bump_img(1, 1, 2);
  bump_img.data = {0.0f, -1.0f / 127.0f};
  rt::Texture& bump_tex = texture(rt::Format::V8U8, bump_img);
  rt::Texture& red = texel(0x00ff0000);
  for (const Row& r : rows) {
    std::string states;
    for (size_t s = 0; s < r.stages.size(); ++s) {
      std::string n = std::to_string(s);
      states += "ColorOp[" + n + "] = DISABLE; AlphaOp[" + n + "] = DISABLE; " + r.stages[s] + " ";
    }
    states += "ColorOp[" + std::to_string(r.stages.size()) + "] = DISABLE;";
    auto e = effect(
        std::string("texture Bump; texture Red; technique T { pass P { FVF = XYZ | DIFFUSE; ") +
        kUnlit + states + " } }");
    ASSERT_TRUE(e) << states;
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Bump"), &bump_tex).ok);
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Red"), &red).ok);
    EXPECT_EQ(match4(draw(*e, kDiffuse, diffuse_quad(0x80ffff02), 0xff00ff00), 2, 2, r.expected, 1),
              "")
        << states;
  }
}

// fixed_function_bumpmap_test, the BUMPENVMAPLUMINANCE rows: a 1x1 L6V5U5 texel (L 0.25, no
// offset) scales stage 1's 0x00ff80c0 by L * BumpEnvLScale + BumpEnvLOffset, clamped to [0, 1]:
// scale 2, offset 0.1 -> 0x00994c72 (tolerance 5); 10, 10 and 1000, -1 -> 0x00ff80c0 (1).
TEST_P(DriverFidelityStages, BumpEnvMapLuminanceScalesTheNextStage) {
  rt::Image lum(1, 1, 3);
  lum.data = {0.0f, 0.0f, 16.0f / 63.0f};
  rt::Texture& bump_tex = texture(rt::Format::L6V5U5, lum);
  rt::Texture& color = texel(0x00ff80c0, rt::Format::X8R8G8B8);
  const std::array<std::tuple<float, float, uint32_t, int>, 3> rows = {
      {{2.0f, 0.1f, 0x00994c72, 5},
       {10.0f, 10.0f, 0x00ff80c0, 1},
       {1000.0f, -1.0f, 0x00ff80c0, 1}}};
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f :
         {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f, float(x), float(y), float(x), float(y)})
      d.push_back(f);
  });
  for (auto [scale, offset, want, tolerance] : rows) {
    auto e =
        effect(std::string("texture Bump; texture Tex; technique T { pass P { FVF = XYZ | TEX2; ") +
               kUnlit +
               "Texture[0] = <Bump>; Texture[1] = <Tex>; ColorOp[0] = BUMPENVMAPLUMINANCE; "
               "BumpEnvMat00[0] = 0.0; BumpEnvMat01[0] = 0.5; BumpEnvMat10[0] = -0.5; "
               "BumpEnvMat11[0] = 0.0; "
               "BumpEnvLScale[0] = " +
               std::to_string(scale) + "; BumpEnvLOffset[0] = " + std::to_string(offset) +
               "; ColorOp[1] = SELECTARG1; ColorArg1[1] = TEXTURE; ColorArg2[1] = CURRENT; "
               "ColorOp[2] = DISABLE; } }");
    ASSERT_TRUE(e);
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Bump"), &bump_tex).ok);
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &color).ok);
    rt::Image got = draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 2}, {"TEXCOORD1", 2}}, data, 0);
    EXPECT_EQ(match(got, 2, 2, want, tolerance), "") << "scale " << scale << ", offset " << offset;
  }
}

// test_color_clamping: stage 0 adds DIFFUSE and SPECULAR, stage 1 modulates by TextureFactor
// 0xff404040 (FVF XYZ: white diffuse, black specular); shaders add COLOR0 + COLOR1 and quarter
// it, vertex shaders write 2.0 to both colours. vs_1_x / vs_2_0 colour outputs saturate, the
// texture stages clamp, ps_1_x / ps_2_0 keep the 2.0 sum, 3.0 keeps everything. Tolerance 1.
TEST_P(DriverFidelityStages, ColorClampingAcrossShaderModels) {
  static const char* kVs1 =
      "vs_1_1\n dcl_position v0\n def c0, 1, 1, 1, 1\n mov oPos, v0\n add oD0, c0, c0\n"
      " add oD1, c0, c0";
  static const char* kVs2 =
      "vs_2_0\n dcl_position v0\n def c0, 1, 1, 1, 1\n mov oPos, v0\n add oD0, c0, c0\n"
      " add oD1, c0, c0";
  static const char* kVs3 =
      "vs_3_0\n dcl_position v0\n dcl_position o0\n dcl_color0 o1\n dcl_color1 o2\n"
      " def c0, 1, 1, 1, 1\n mov o0, v0\n add o1, c0, c0\n add o2, c0, c0";
  static const char* kPs1 =
      "ps_1_1\n def c0, 0.25, 0.25, 0.25, 0.25\n add r0, v0, v1\n mul r0, r0, c0";
  static const char* kPs2 =
      "ps_2_0\n dcl v0\n dcl v1\n def c0, 0.25, 0.25, 0.25, 0.25\n mov r0, v0\n add r0, r0, v1\n"
      " mul r0, r0, c0\n mov oC0, r0";
  static const char* kPs3 =
      "ps_3_0\n dcl_color0 v0\n dcl_color1 v1\n def c0, 0.25, 0.25, 0.25, 0.25\n mov r0, v0\n"
      " add r0, r0, v1\n mul oC0, r0, c0";
  const std::tuple<const char*, const char*, uint32_t> rows[] = {
      {nullptr, nullptr, 0x00404040}, {nullptr, kPs1, 0x00404040}, {kVs1, nullptr, 0x00404040},
      {kVs1, kPs1, 0x007f7f7f},       {kVs2, kPs2, 0x007f7f7f},    {kVs3, kPs3, 0x00ffffff},
  };
  for (auto [vs, ps, want] : rows) {
    std::string pass = std::string("FVF = XYZ; ") + kUnlit +
                       "TextureFactor = 0xff404040; ColorOp[0] = ADD; ColorArg1[0] = DIFFUSE; "
                       "ColorArg2[0] = SPECULAR; "
                       "ColorOp[1] = MODULATE; ColorArg1[1] = TFACTOR; ColorArg2[1] = CURRENT;";
    if (vs) pass += std::string("\nVertexShader = asm {\n") + vs + "\n};";
    if (ps) pass += std::string("\nPixelShader = asm {\n") + ps + "\n};";
    auto e = effect("technique T { pass P { " + pass + " } }");
    std::string what =
        std::string(vs ? vs : "fixed-function vertices") + " / " + (ps ? ps : "texture stages");
    ASSERT_TRUE(e) << what;
    EXPECT_EQ(match(draw(*e, kPlain, plain_quad(), 0xff00ff00), 2, 2, want, 1), "") << what;
  }
}

// test_texcoordindex on an 8x8 target: three coordinate sets (FVF XYZ | TEX3) and two 2x2
// textures (black, green, blue, cyan and black, blue, red, magenta); stage 0 selects its texture
// through set 1, stage 1 adds its own through set 0. Then stage 1 takes TextureTransformFlags =
// COUNT2 with D3DTS_TEXTURE1 (the stage's matrix, not the set's) keeping only u, then set 2
// untransformed. visual.c's quadrant colours, tolerance 2 (the probes sit on texel centres).
TEST_P(DriverFidelityStages, TexCoordIndexSelectsTheSet) {
  rt::Image a(2, 2, 4), b(2, 2, 4);
  const uint32_t ta[4] = {0xff000000, 0xff00ff00, 0xff0000ff, 0xff00ffff};
  const uint32_t tb[4] = {0xff000000, 0xff0000ff, 0xffff0000, 0xffff00ff};
  for (uint32_t i = 0; i < 4; ++i)
    for (uint32_t c = 0; c < 4; ++c)
      a.data[i * 4 + c] = rgba(ta[i])[c], b.data[i * 4 + c] = rgba(tb[i])[c];
  rt::Texture& tex_a = texture(rt::Format::A8R8G8B8, a);
  rt::Texture& tex_b = texture(rt::Format::A8R8G8B8, b);
  // visual.c's corners (x, y: -1 or 1) and their three coordinate sets.
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    float px = x ? 1.0f : -1.0f, py = y ? -1.0f : 1.0f;
    float u = x ? 1.0f : 0.0f, down = y ? 1.0f : 0.0f;  // right, bottom
    for (float f : {px, py, 0.0f, u, down, u, 1.0f - down, 1.0f - u, down}) d.push_back(f);
  });
  const float keep_u[16] = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  struct Row {
    const char* states;
    std::array<uint32_t, 4> colors;  // top left, top right, bottom left, bottom right
  } rows[] = {
      {"TexCoordIndex[1] = 0;", {0x000000ff, 0x0000ffff, 0x00ff0000, 0x00ffffff}},
      {"TexCoordIndex[1] = 0; TextureTransformFlags[1] = COUNT2;",
       {0x000000ff, 0x0000ffff, 0x00000000, 0x0000ffff}},
      {"TexCoordIndex[1] = 2;", {0x000000ff, 0x0000ffff, 0x00ff00ff, 0x00ffff00}},
  };
  ASSERT_EQ(renderer_->set_transform(17, keep_u), "");
  for (const Row& r : rows) {
    auto e = effect(
        std::string("texture A; texture B; technique T { pass P { FVF = XYZ | TEX3; ") + kUnlit +
        "Texture[0] = <A>; Texture[1] = <B>; ColorOp[0] = SELECTARG1; ColorArg1[0] = TEXTURE; "
        "ColorOp[1] = ADD; ColorArg1[1] = TEXTURE; ColorArg2[1] = CURRENT; ColorOp[2] = DISABLE; "
        "TexCoordIndex[0] = 1; " +
        r.states + " } }");
    ASSERT_TRUE(e) << r.states;
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "A"), &tex_a).ok);
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "B"), &tex_b).ok);
    rt::Image got =
        draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 2}, {"TEXCOORD1", 2}, {"TEXCOORD2", 2}}, data,
             0xffffff00, 8, 8);
    EXPECT_EQ(match(got, 2, 2, r.colors[0], 2), "") << r.states;
    EXPECT_EQ(match(got, 6, 2, r.colors[1], 2), "") << r.states;
    EXPECT_EQ(match(got, 2, 6, r.colors[2], 2), "") << r.states;
    EXPECT_EQ(match(got, 6, 6, r.colors[3], 2), "") << r.states;
  }
}

// ---- alpha test, blending and sRGB ----

// alphatest_test: diffuse 0x8000ff00 (alpha 0x80) against AlphaRef 0x90 (alpha < ref), 0x80
// (equal) and 0x70 (greater), every AlphaFunc; red where the test fails. Fixed function and
// ps_1_1 (mov r0, v0) alike; tolerance 1.
TEST_P(DriverFidelityStages, AlphaTestEveryFunction) {
  constexpr uint32_t kPassed = 0x0000ff00, kFailed = 0x00ff0000;
  const std::tuple<const char*, uint32_t, uint32_t, uint32_t> rows[] = {
      {"NEVER", kFailed, kFailed, kFailed},        {"LESS", kPassed, kFailed, kFailed},
      {"EQUAL", kFailed, kPassed, kFailed},        {"LESSEQUAL", kPassed, kPassed, kFailed},
      {"GREATER", kFailed, kFailed, kPassed},      {"NOTEQUAL", kPassed, kFailed, kPassed},
      {"GREATEREQUAL", kFailed, kPassed, kPassed}, {"ALWAYS", kPassed, kPassed, kPassed},
  };
  for (bool shader : {false, true}) {
    for (auto [func, less, equal, greater] : rows) {
      for (auto [ref, want] : {std::pair{0x90, less}, {0x80, equal}, {0x70, greater}}) {
        auto e = effect(std::string("technique T { pass P { FVF = XYZ | DIFFUSE; ") + kUnlit +
                        "AlphaTestEnable = TRUE; AlphaFunc = " + func +
                        "; AlphaRef = " + std::to_string(ref) + ";" +
                        (shader ? "\nPixelShader = asm { ps_1_1\n mov r0, v0 };" : "") + " } }");
        ASSERT_TRUE(e) << func;
        EXPECT_EQ(match(draw(*e, kDiffuse, diffuse_quad(0x8000ff00), 0xffff0000), 2, 2, want, 1),
                  "")
            << (shader ? "ps_1_1, " : "fixed function, ") << func << ", ref 0x" << std::hex << ref;
      }
    }
  }
}

// pixelshader_blending_test: blending into float targets. Cleared to 0x00ffffff, a quad of
// 0x80103000 drawn ONE / ZERO, then 0x80201000 blended SRCALPHA / INVSRCALPHA, the target then
// read as a point-sampled texture by the texture stages (missing channels read 1): R32F
// 0x0018ffff, G32R32F 0x001820ff, A16B16G16R16F and A32B32G32R32F 0x00182000. Tolerance 1.
TEST_P(DriverFidelityStages, BlendingIntoFloatTargets) {
  const std::pair<rt::Format, uint32_t> rows[] = {{rt::Format::R32F, 0x0018ffff},
                                                  {rt::Format::G32R32F, 0x001820ff},
                                                  {rt::Format::A16B16G16R16F, 0x00182000},
                                                  {rt::Format::A32B32G32R32F, 0x00182000}};
  auto opaque = effect(std::string("technique T { pass P { FVF = XYZ | DIFFUSE; ") + kUnlit +
                       "AlphaBlendEnable = TRUE; SrcBlend = ONE; DestBlend = ZERO; } }");
  auto blend = effect(std::string("technique T { pass P { FVF = XYZ | DIFFUSE; ") + kUnlit +
                      "AlphaBlendEnable = TRUE; SrcBlend = SRCALPHA; DestBlend = INVSRCALPHA; } }");
  auto show =
      effect(std::string("texture Tex; technique T { pass P { FVF = XYZ | TEX1; ") + kUnlit +
             "Texture[0] = <Tex>; ColorOp[0] = SELECTARG1; ColorArg1[0] = TEXTURE; "
             "MinFilter[0] = POINT; MagFilter[0] = POINT; } }");
  ASSERT_TRUE(opaque && blend && show);
  auto textured = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f, float(x), float(y)}) d.push_back(f);
  });
  for (auto [format, want] : rows) {
    rt::Texture& offscreen = target(0x00ffffff, 4, 4, format);
    draw_on(*opaque, kDiffuse, diffuse_quad(0x80103000));
    draw_on(*blend, kDiffuse, diffuse_quad(0x80201000));
    ASSERT_TRUE(show->set_texture(show->parameter_by_name(rt::kNoHandle, "Tex"), &offscreen).ok);
    rt::Image got = draw(*show, {{"POSITION0", 3}, {"TEXCOORD0", 2}}, textured, 0);
    EXPECT_EQ(match(got, 2, 2, want, 1), "") << rt::decode_format(format).name;
  }
}

// maxmip_test: a texture of three levels, red, green and blue, magnified over the target (here 4x4
// texels over 8x8 pixels, visual.c's 128x128 over 320x240), MaxMipLevel 0..3: with MipFilter NONE
// only level 0 is read (red whatever MaxMipLevel says); with POINT MaxMipLevel picks the level,
// 3 (past the last) reading level 2 (blue). Exact.
TEST_P(DriverFidelityStages, MaxMipLevelPicksTheLevel) {
  textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                                    rt::Format::A8R8G8B8, 4, 4, 1, 3));
  rt::Texture& tex = *textures_.back();
  const uint32_t levels[3] = {0xffff0000, 0xff00ff00, 0xff0000ff};
  for (uint32_t l = 0; l < 3; ++l) {
    uint32_t size = 4u >> l;
    rt::Image img(size, size, 4);
    for (uint32_t i = 0; i < size * size; ++i)
      for (uint32_t c = 0; c < 4; ++c) img.data[i * 4 + c] = rgba(levels[l])[c];
    ASSERT_EQ(tex.upload(img, l), "");
  }
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.0f, float(x), float(1 - y)})
      d.push_back(f);
  });
  for (const char* filter : {"NONE", "POINT"}) {
    for (int level = 0; level < 4; ++level) {
      auto e = effect(std::string("texture Tex; technique T { pass P { FVF = XYZ | TEX1; ") +
                      kUnlit + "Texture[0] = <Tex>; MipFilter[0] = " + filter +
                      "; MaxMipLevel[0] = " + std::to_string(level) + "; } }");
      ASSERT_TRUE(e);
      ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
      uint32_t want = std::string(filter) == "NONE" ? levels[0] : levels[std::min(level, 2)];
      EXPECT_EQ(match(draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 2}}, data, 0xffffffff, 8, 8), 4, 4,
                      want & 0xffffff, 0),
                "")
          << "MipFilter " << filter << ", MaxMipLevel " << level;
    }
  }
}

// srgbtexture_test: a texture of 0x7f7f7f7f read with SRGBTexture = TRUE through the default
// stage 0 (MODULATE with the white default diffuse) is 0x00363636, tolerance 1.
TEST_P(DriverFidelityStages, SrgbTextureDecodes) {
  rt::Texture& tex = texel(0xff7f7f7f);
  auto e = effect(std::string("texture Tex; technique T { pass P { FVF = XYZ | TEX1; ") + kUnlit +
                  "Texture[0] = <Tex>; SRGBTexture[0] = TRUE; } }");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.0f, float(x), float(y)}) d.push_back(f);
  });
  EXPECT_EQ(match(draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 2}}, data, 0), 2, 2, 0x00363636, 1),
            "");
}

// zwriteenable_test: ZEnable = FALSE with ZWriteEnable = TRUE writes no depth. A red quad at
// z = 0.1 drawn so over a depth buffer cleared to 1, then a green one at z = 0.9 with the test
// on (LESSEQUAL) passes: 0x0000ff00, tolerance 1.
TEST_P(DriverFidelityStages, NoDepthWritesWithoutTheDepthTest) {
  auto off = effect(
      "technique T { pass P { FVF = XYZ | DIFFUSE; Lighting = FALSE; CullMode = NONE; "
      "ZEnable = FALSE; ZWriteEnable = TRUE; ZFunc = LESSEQUAL; } }");
  auto on = effect(
      "technique T { pass P { FVF = XYZ | DIFFUSE; Lighting = FALSE; CullMode = NONE; "
      "ZEnable = TRUE; ZWriteEnable = TRUE; ZFunc = LESSEQUAL; } }");
  ASSERT_TRUE(off && on);
  target(0xff0000ff);
  ASSERT_EQ(renderer_->set_depth_stencil(4, 4), "");
  renderer_->clear(rt::kClearTarget | rt::kClearZBuffer, 0xff0000ff, 1.0f, 0);
  draw_on(*off, kDiffuse, diffuse_quad(0x00ff0000, 0.1f));
  draw_on(*on, kDiffuse, diffuse_quad(0x0000ff00, 0.9f));
  EXPECT_EQ(match(renderer_->read_target(0), 2, 2, 0x0000ff00, 1), "");
}

// srgbwrite_format_test: TextureFactor 0x80808080 selected by stage 0 and written with
// SRGBWriteEnable = TRUE into an 8x8 texture target (cleared to 0x000000ff), then read back by
// the texture stages: 0x00bcbcbc where the format takes sRGB writes, tolerance 5. Here the 8-bit
// formats, A8R8G8B8 and X8R8G8B8, that the drivers report D3DUSAGE_QUERY_SRGBWRITE for (visual.c
// expects 0x00808080 from formats reported without it).
TEST_P(DriverFidelityStages, SrgbWriteEncodes) {
  auto write =
      effect(std::string("technique T { pass P { FVF = XYZ | TEX1; ") + kUnlit +
             "SRGBWriteEnable = TRUE; TextureFactor = 0x80808080; ColorOp[0] = SELECTARG1; "
             "ColorArg1[0] = TFACTOR; } }");
  auto show =
      effect(std::string("texture Tex; technique T { pass P { FVF = XYZ | TEX1; ") + kUnlit +
             "Texture[0] = <Tex>; ColorOp[0] = SELECTARG1; ColorArg1[0] = TEXTURE; } }");
  ASSERT_TRUE(write && show);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f, float(1 - y), float(x)})
      d.push_back(f);
  });
  for (rt::Format format : {rt::Format::A8R8G8B8, rt::Format::X8R8G8B8}) {
    rt::Texture& rt_tex = target(0x000000ff, 8, 8, format);
    draw_on(*write, {{"POSITION0", 3}, {"TEXCOORD0", 2}}, data);
    ASSERT_TRUE(show->set_texture(show->parameter_by_name(rt::kNoHandle, "Tex"), &rt_tex).ok);
    rt::Image got = draw(*show, {{"POSITION0", 3}, {"TEXCOORD0", 2}}, data, 0xffff0000, 8, 8);
    EXPECT_EQ(match(got, 4, 4, 0x00bcbcbc, 5), "") << rt::decode_format(format).name;
  }
}

// unbound_sampler_test: ps_2_0 texld from a 2D, cube or volume sampler with no texture bound
// reads opaque black, 0xff000000 with its alpha (visual.c reads the target unmasked), exact.
TEST_P(DriverFidelityStages, UnboundSamplerReadsOpaqueBlack) {
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f, float(1 - y), float(x)})
      d.push_back(f);
  });
  for (const char* dcl : {"dcl_2d s0", "dcl_cube s0", "dcl_volume s0"}) {
    auto e = effect(std::string("technique T { pass P { FVF = XYZ | TEX1; ") + kUnlit +
                    "PixelShader = asm { ps_2_0\n " + dcl +
                    "\n dcl t0\n texld r0, t0, s0\n mov oC0, r0 }; } }");
    ASSERT_TRUE(e) << dcl;
    rt::Image got = draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 2}}, data, 0x56ffffff);
    EXPECT_EQ(match4(got, 2, 2, 0xff000000, 0), "") << dcl;
  }
}

// multiple_rendertargets_test: with two A8R8G8B8 targets cleared to 0xff0000ff, a ps_3_0 shader
// writing only oC0 = (0, 1, 0, 0) leaves target 1 as it was (0xff0000ff, alpha included); one
// writing oC0 and oC1 = (0, 0, 1, 0) fills both. visual.c reads both targets unmasked, exact.
TEST_P(DriverFidelityStages, UnwrittenRenderTargetsKeepTheirContents) {
  static const char* kVs = "vs_3_0\n dcl_position v0\n dcl_position o0\n mov o0, v0";
  const std::tuple<const char*, uint32_t, uint32_t> rows[] = {
      {"ps_3_0\n def c0, 0.0, 1.0, 0.0, 0.0\n mov oC0, c0", 0x0000ff00, 0xff0000ff},
      {"ps_3_0\n def c0, 0.0, 1.0, 0.0, 0.0\n def c1, 0.0, 0.0, 1.0, 0.0\n mov oC0, c0\n mov oC1, "
       "c1",
       0x0000ff00, 0x000000ff},
  };
  for (auto [ps, want0, want1] : rows) {
    auto e =
        effect(std::string("technique T { pass P { FVF = XYZ; ") + kUnlit +
               "VertexShader = asm {\n" + kVs + "\n}; PixelShader = asm {\n" + ps + "\n}; } }");
    ASSERT_TRUE(e) << ps;
    textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                                      rt::Format::A8R8G8B8, 4, 4));
    rt::Texture& second = *textures_.back();
    target(0xff0000ff);
    ASSERT_EQ(renderer_->set_render_target(1, &second), "");
    renderer_->clear(rt::kClearTarget, 0xff0000ff, 1.0f, 0);
    draw_on(*e, kPlain, plain_quad());
    rt::Image first = renderer_->read_target(0), other = renderer_->read_target(1);
    ASSERT_EQ(renderer_->set_render_target(1, nullptr), "");
    EXPECT_EQ(match4(first, 2, 2, want0, 0), "") << ps;
    EXPECT_EQ(match4(other, 2, 2, want1, 0), "") << ps;
  }
}

// ---- pixel shaders ----

// test_constant_clamp_vs and constant_clamp_ps_test: c1 = (1.25, -0.5, -1.5, 1) and
// c2 = (-0.5, 1.25, 2, 1), through Set{Vertex,Pixel}ShaderConstantF (or def, as visual.c's second
// vs_1_1 / vs_2_0 shaders and its ps_1_4 one define c2), added by the shader. Vertex shaders keep
// them as they are: c1 + c2 = (0.75, 0.75, 0.5) = 0x00bfbf80; ps_1_1, ps_1_2 and ps_1_4 read them
// clamped to [-1, 1] (defined or not): 0x00808000; ps_2_0 does not clamp: 0x00bfbf80. Tolerance 1.
TEST_P(DriverFidelityStages, ShaderConstantsClampOnlyInPs1) {
  const float c[2][4] = {{1.25f, -0.5f, -1.5f, 1.0f}, {-0.5f, 1.25f, 2.0f, 1.0f}};
  static const char* kDefs = "\n def c1, 1.25, -0.5, -1.5, 1.0\n def c2, -0.5, 1.25, 2.0, 1.0";
  struct Row {
    std::string vs, ps;
    uint32_t expected;
  } rows[] = {
      {"vs_1_1\n dcl_position v0\n mov r1, c1\n add oD0, r1, c2\n mov oPos, v0", "", 0x00bfbf80},
      {std::string("vs_1_1") + kDefs +
           "\n dcl_position v0\n mov r1, c1\n add oD0, r1, c2\n mov oPos, v0",
       "", 0x00bfbf80},
      {"vs_2_0\n dcl_position v0\n mov r1, c1\n add oD0, r1, c2\n mov oPos, v0", "", 0x00bfbf80},
      {std::string("vs_2_0") + kDefs +
           "\n dcl_position v0\n mov r1, c1\n add oD0, r1, c2\n mov oPos, v0",
       "", 0x00bfbf80},
      {"", "ps_1_1\n mov r1, c1\n add r0, r1, c2", 0x00808000},
      {"", "ps_1_2\n mov r1, c1\n add r0, r1, c2", 0x00808000},
      {"", "ps_1_4\n def c2, -0.5, 1.25, 2, 1\n mov r1, c1\n add r0, r1, c2", 0x00808000},
      {"", "ps_2_0\n mov r1, c1\n add r0, r1, c2\n mov oC0, r0", 0x00bfbf80},
  };
  ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Vertex, 1, &c[0][0], 2), "");
  ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Pixel, 1, &c[0][0], 2), "");
  for (const Row& r : rows) {
    std::string pass = std::string("FVF = XYZ; ") + kUnlit;
    if (!r.vs.empty()) pass += "\nVertexShader = asm {\n" + r.vs + "\n};";
    if (!r.ps.empty()) pass += "\nPixelShader = asm {\n" + r.ps + "\n};";
    auto e = effect("technique T { pass P { " + pass + " } }");
    ASSERT_TRUE(e) << pass;
    EXPECT_EQ(match(draw(*e, kPlain, plain_quad(), 0xff00ffff), 2, 2, r.expected, 1), "") << pass;
  }
}

// test_fragment_coords on an 8x8 X8R8G8B8 target: ps_3_0 vPos is the pixel's integer position.
// c0 = (1, 0, 4, 4) through SetPixelShaderConstantF; green where vPos.x - 4 >= 0, blue where
// vPos.y - 4 >= 0: pixels (3, 3), (4, 3), (3, 4), (4, 4) are black, green, blue and cyan
// (visual.c's 319 | 320, 239 | 240 of 640x480, "pixel exact"); frc(vPos.xy) is 0 everywhere.
TEST_P(DriverFidelityStages, VPosIsTheIntegerPixelPosition) {
  static const char* kVs = "vs_3_0\n dcl_position v0\n dcl_position o0\n mov o0, v0";
  const std::pair<const char*, std::vector<std::tuple<uint32_t, uint32_t, uint32_t>>> rows[] = {
      {"ps_3_0\n dcl vPos.xy\n sub r0.xy, vPos.xy, c0.zw\n mov r1, c0\n mov r2.a, c0.y\n mov r2.r, "
       "c0.y\n"
       " cmp r2.g, r0.x, r1.x, r1.y\n cmp r2.b, r0.y, r1.x, r1.y\n mov oC0, r2",
       {{3, 3, 0x00000000}, {4, 3, 0x0000ff00}, {3, 4, 0x000000ff}, {4, 4, 0x0000ffff}}},
      {"ps_3_0\n def c0, 0.0, 0.0, 0.0, 0.0\n dcl vPos.xy\n mov r0, c0\n frc r0.xy, vPos.xy\n mov "
       "oC0, r0",
       {{3, 3, 0x00000000}, {6, 5, 0x00000000}}},
  };
  const float c0[4] = {1.0f, 0.0f, 4.0f, 4.0f};
  ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Pixel, 0, c0, 1), "");
  for (const auto& [ps, probes] : rows) {
    auto e =
        effect(std::string("technique T { pass P { FVF = XYZ; ") + kUnlit +
               "VertexShader = asm {\n" + kVs + "\n}; PixelShader = asm {\n" + ps + "\n}; } }");
    ASSERT_TRUE(e) << ps;
    rt::Image got = draw(*e, kPlain, plain_quad(), 0xff0000ff, 8, 8, rt::Format::X8R8G8B8);
    for (auto [x, y, want] : probes) EXPECT_EQ(match(got, x, y, want, 0), "") << ps;
  }
}

// vface_register_test: ps_3_0 cmp r0, vFace, green, red with culling off over two quads: the
// bottom one wound counter-clockwise on screen (back-facing, red), the top one clockwise (green),
// into the 8x8 target and into an 8x8 X8R8G8B8 texture then drawn over the target by the texture
// stages with v = 0 at the bottom (so the texture's top row, green, shows at the bottom). Exact.
TEST_P(DriverFidelityStages, VFaceSignFollowsTheWinding) {
  auto e =
      effect(std::string("technique T { pass P { FVF = XYZ; ") + kUnlit +
             "VertexShader = asm { vs_3_0\n dcl_position v0\n dcl_position o0\n mov o0, v0 };\n"
             "PixelShader = asm { ps_3_0\n def c0, 0.0, 1.0, 0.0, 0.0\n def c1, 1.0, 0.0, 0.0, "
             "0.0\n dcl vFace\n"
             " mov r1, c1\n cmp r0, vFace, c0, r1\n mov oC0, r0 }; } }");
  auto blit =
      effect(std::string("texture Tex; technique T { pass P { FVF = XYZ | TEX1; ") + kUnlit +
             "Texture[0] = <Tex>; ColorOp[0] = SELECTARG1; ColorArg1[0] = TEXTURE; } }");
  ASSERT_TRUE(e && blit);
  // visual.c's four triangles, as (x, y) in clip space.
  const float tris[12][2] = {{-1, -1}, {1, -1}, {-1, 0}, {1, -1}, {1, 0},  {-1, 0},
                             {-1, 0},  {-1, 1}, {1, 0},  {1, 0},  {-1, 1}, {1, 1}};
  std::vector<float> data;
  for (auto& v : tris)
    for (float f : {v[0], v[1], 0.1f}) data.push_back(f);
  rt::Texture& offscreen = target(0xff0000ff, 8, 8, rt::Format::X8R8G8B8);
  draw_on(*e, kPlain, data);
  rt::Image onscreen = draw(*e, kPlain, data, 0xff0000ff, 8, 8);
  EXPECT_EQ(match(onscreen, 2, 6, 0x00ff0000, 0), "") << "on screen, bottom";
  EXPECT_EQ(match(onscreen, 2, 2, 0x0000ff00, 0), "") << "on screen, top";
  ASSERT_TRUE(blit->set_texture(blit->parameter_by_name(rt::kNoHandle, "Tex"), &offscreen).ok);
  auto quad_uv = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f, float(x), float(y ? 0 : 1)})
      d.push_back(f);
  });
  rt::Image shown = draw(*blit, {{"POSITION0", 3}, {"TEXCOORD0", 2}}, quad_uv, 0xff0000ff, 8, 8);
  EXPECT_EQ(match(shown, 2, 6, 0x0000ff00, 0), "") << "offscreen, bottom";
  EXPECT_EQ(match(shown, 2, 2, 0x00ff0000, 0), "") << "offscreen, top";
}

// dp2add_ps_test: dp2add of (0.5, 0.5) with itself plus 0 is 0.5; with _sat, (-0.5, -0.5) . itself
// + 2 saturates to 1, then - 0.5: both 0x007f7f7f, tolerance 1.
TEST_P(DriverFidelityStages, Dp2add) {
  for (const char* ps :
       {"ps_2_0\n def c0, 0.5, 0.5, 1.0, 0\n mov r0, c0\n dp2add r0.rgb, r0, r0, r0.a\n"
        " mov r0.a, c0.b\n mov oC0, r0",
        "ps_2_0\n def c0, -0.5, -0.5, 1.0, 2.0\n mov r0, c0\n dp2add_sat r0.rgb, r0, r0, r0.a\n"
        " add r0.rgb, r0, c0.r\n mov r0.a, c0.b\n mov oC0, r0"}) {
    auto e = effect(std::string("technique T { pass P { FVF = XYZ; ") + kUnlit +
                    "PixelShader = asm {\n" + ps + "\n}; } }");
    ASSERT_TRUE(e) << ps;
    EXPECT_EQ(match(draw(*e, kPlain, plain_quad(), 0xff000000), 2, 2, 0x007f7f7f, 1), "") << ps;
  }
}

// texbem_test, first part: visual.c's 128x128 textures (generate_bumpmap_textures): a V8U8 map
// pointing away from the centre along the nearest axis (du or dv = +-64/127) and a colour ramp
// (red = 2x, green = 2y), point sampled and clamped; ps_1_1 tex t0 / texbem t1, t0 with stage 1's
// BumpEnvMat (0, 0.5, -0.5, 0) brings the four probes at a quarter from each edge to the centre:
// 0x007e8000 (tolerance 4), plain and with COUNT4 | PROJECTED coordinates (0..128, w = 128): the
// coordinates divide by w before the offset is added. Here the target is 8x8 and the probes are
// pixels (2, 4), (6, 4), (4, 2), (4, 6).
TEST_P(DriverFidelityStages, TexbemThroughTheBumpMap) {
  rt::Image bump_img(128, 128, 2), ramp(128, 128, 4);
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      float du = 0, dv = 0;
      if (std::abs(x - 64) > std::abs(y - 64))
        dv = x < 64 ? -64.0f / 127.0f : 64.0f / 127.0f;
      else
        du = y < 64 ? 64.0f / 127.0f : -64.0f / 127.0f;
      size_t i = size_t(y) * 128 + size_t(x);
      bump_img.data[i * 2] = du, bump_img.data[i * 2 + 1] = dv;
      ramp.data[i * 4] = float(x * 2) / 255.0f, ramp.data[i * 4 + 1] = float(y * 2) / 255.0f;
      ramp.data[i * 4 + 2] = 0.0f, ramp.data[i * 4 + 3] = 1.0f;
    }
  rt::Texture& bump_tex = texture(rt::Format::V8U8, bump_img);
  rt::Texture& ramp_tex = texture(rt::Format::A8R8G8B8, ramp);
  for (bool projected : {false, true}) {
    auto e = effect(
        std::string("texture Bump; texture Ramp; technique T { pass P { FVF = XYZ | TEX2; ") +
        kUnlit +
        "Texture[0] = <Bump>; Texture[1] = <Ramp>; AddressU[0] = CLAMP; AddressV[0] = CLAMP; "
        "AddressU[1] = CLAMP; AddressV[1] = CLAMP; BumpEnvMat00[1] = 0.0; BumpEnvMat01[1] = 0.5; "
        "BumpEnvMat10[1] = -0.5; BumpEnvMat11[1] = 0.0; " +
        (projected ? "TextureTransformFlags[1] = COUNT4 | PROJECTED; " : "") +
        "PixelShader = asm { ps_1_1\n tex t0\n texbem t1, t0\n mov r0, t1 }; } }");
    ASSERT_TRUE(e);
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Bump"), &bump_tex).ok);
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Ramp"), &ramp_tex).ok);
    auto data = quad([&](int x, int y, std::vector<float>& d) {
      float u = float(x), v = float(1 - y);
      for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f, u, v}) d.push_back(f);
      if (projected)
        for (float f : {u * 128.0f, v * 128.0f, 0.0f, 128.0f}) d.push_back(f);
      else
        for (float f : {u, v}) d.push_back(f);
    });
    rt::Image got =
        draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 2}, {"TEXCOORD1", projected ? 4u : 2u}}, data,
             0xff0000ff, 8, 8);
    for (auto [x, y] : {std::pair{2u, 4u}, {6u, 4u}, {4u, 2u}, {4u, 6u}})
      EXPECT_EQ(match(got, x, y, 0x007e8000, 4), "") << (projected ? "projected" : "plain");
  }
}

// texbem_test, "double texbem": ps_1_3 tex t0 / texbem t1, t0 / tex t2 / texbem t3, t2 /
// add r0, t1, t3, each texbem with its own stage's BumpEnvMat (stage 1: -1, 0, 2, 0; stage 3:
// 1.5, 0, 0, 0.5) and 1x1 V8U8 offsets (-15, 15) and (-31, -63) / 127 into an 8x8 texture that is
// blue but for a red texel at (6, 4) and a green one at (1, 2), from (0.5, 0.5): red + green =
// 0x00ffff00, tolerance 1.
TEST_P(DriverFidelityStages, TexbemTwiceWithEachStagesMatrix) {
  rt::Image b0(1, 1, 2), b2(1, 1, 2), pattern(8, 8, 4);
  b0.data = {-15.0f / 127.0f, 15.0f / 127.0f};
  b2.data = {-31.0f / 127.0f, -63.0f / 127.0f};
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      uint32_t c = x == 6 && y == 4 ? 0x00ff0000 : x == 1 && y == 2 ? 0x0000ff00 : 0x000000ff;
      for (uint32_t k = 0; k < 4; ++k) pattern.at(x, y, k) = rgba(c)[k];
    }
  rt::Texture& tex0 = texture(rt::Format::V8U8, b0);
  rt::Texture& tex2 = texture(rt::Format::V8U8, b2);
  rt::Texture& pat = texture(rt::Format::A8R8G8B8, pattern);
  std::string clamp;
  for (int s = 0; s < 4; ++s)
    clamp += "AddressU[" + std::to_string(s) + "] = CLAMP; AddressV[" + std::to_string(s) +
             "] = CLAMP; ";
  auto e = effect(
      std::string(
          "texture B0; texture B2; texture Pat; technique T { pass P { FVF = XYZ | TEX4; ") +
      kUnlit + clamp +
      "Texture[0] = <B0>; Texture[1] = <Pat>; Texture[2] = <B2>; Texture[3] = <Pat>; "
      "BumpEnvMat00[1] = -1.0; BumpEnvMat01[1] = 0.0; BumpEnvMat10[1] = 2.0; BumpEnvMat11[1] = "
      "0.0; "
      "BumpEnvMat00[3] = 1.5; BumpEnvMat01[3] = 0.0; BumpEnvMat10[3] = 0.0; BumpEnvMat11[3] = 0.5; "
      "PixelShader = asm { ps_1_3\n tex t0\n texbem t1, t0\n tex t2\n texbem t3, t2\n add r0, t1, "
      "t3 }; } }");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "B0"), &tex0).ok);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "B2"), &tex2).ok);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Pat"), &pat).ok);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f :
         {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.5f, 0.0f, 0.0f, 0.5f, 0.5f})
      d.push_back(f);
  });
  rt::Image got = draw(
      *e,
      {{"POSITION0", 3}, {"TEXCOORD0", 2}, {"TEXCOORD1", 2}, {"TEXCOORD2", 2}, {"TEXCOORD3", 2}},
      data, 0xff0000ff);
  EXPECT_EQ(match(got, 2, 2, 0x00ffff00, 1), "");
}

// pretransformed_varying_test: pre-transformed vertices (no vertex shader) carry every element
// of visual.c's "monster" declaration to a ps_3_0 shader reading it by semantic: BLENDWEIGHT
// 0.1, BLENDINDICES 0.2, NORMAL 0.3, FOG 0.4, TEXCOORD0 (0.5, 0.55, 0.55, 0.55), TANGENT 0.6,
// BINORMAL 0.7, DEPTH 0.8, COLOR0 0xe6e6e6e6, COLOR1 0x224488ff; a TEXCOORD1 the vertices lack
// reads 0 in x, y, z (its w is 0 on most drivers, 1 on r500 and WARP, which visual.c accepts as
// broken; fx9 reads D3D9's (0, 0, 0, 1), so the w row is left out). Tolerance 1.
TEST_P(DriverFidelityStages, PretransformedVerticesCarryEverySemantic) {
  const std::vector<rt::VertexElement> layout = {
      {"POSITION0", 4}, {"BLENDWEIGHT0", 4}, {"BLENDINDICES0", 4}, {"NORMAL0", 4},
      {"FOG0", 4},      {"TEXCOORD0", 4},    {"TANGENT0", 4},      {"BINORMAL0", 4},
      {"DEPTH0", 4},    {"COLOR0", 4},       {"COLOR1", 4}};
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, 0.1f, 1.0f}) d.push_back(f);
    for (float v : {0.1f, 0.2f, 0.3f, 0.4f})
      for (int k = 0; k < 4; ++k) d.push_back(v);
    for (float f : {0.5f, 0.55f, 0.55f, 0.55f, 0.6f, 0.6f, 0.6f, 0.7f, 0.7f, 0.7f, 0.7f, 0.6f, 0.8f,
                    0.8f, 0.8f, 0.8f})
      d.push_back(f);
    for (float f : rgba(0xe6e6e6e6)) d.push_back(f);
    for (float f : rgba(0x224488ff)) d.push_back(f);
  });
  const std::pair<const char*, uint32_t> rows[] = {
      {"dcl_blendweight v0\n mov oC0, v0", 0x00191919},
      {"dcl_blendindices v0\n mov oC0, v0", 0x00333333},
      {"dcl_normal v0\n mov oC0, v0", 0x004c4c4c},
      {"dcl_texcoord0 v0\n mov oC0, v0", 0x00808c8c},
      {"dcl_tangent v0\n mov oC0, v0", 0x00999999},
      {"dcl_binormal v0\n mov oC0, v0", 0x00b2b2b2},
      {"dcl_color0 v0\n mov oC0, v0", 0x00e6e6e6},
      {"dcl_fog v0\n mov oC0, v0", 0x00666666},
      {"dcl_depth v0\n mov oC0, v0", 0x00cccccc},
      {"dcl_color1 v0\n mov oC0, v0", 0x004488ff},
      {"dcl_texcoord1 v0\n mov oC0, v0", 0x00000000},
  };
  for (auto [ps, want] : rows) {
    auto e = effect(std::string("technique T { pass P { ZEnable = FALSE; CullMode = NONE;\n "
                                "PixelShader = asm { ps_3_0\n ") +
                    ps + " }; } }");
    ASSERT_TRUE(e) << ps;
    EXPECT_EQ(match(draw(*e, layout, data, 0xffffffff), 2, 2, want, 1), "") << ps;
  }
}

// cnd_test on an 8x8 target: FVF XYZ | TEX1 gives two texture coordinates, u left to right and v
// bottom to top (a missing third reads 0); pixels (2|6, 2|6) sit at u, v = 0.25 or 0.75, off
// visual.c's probe boundaries. c1 = 0, c2 = 1 through SetPixelShaderConstantF, set before the
// effect's BeginPass as visual.c sets them before SetPixelShader (an asm shader has no constant
// table: BeginPass leaves its registers alone).
// - ps_1_1..1_3 compare r0.a (= u through a dp3) with 0.5: white left, black right (visual.c:
//   exact for white, tolerance 1 for black);
// - ps_1_4 compares each component: 0x00ff00ff, 0x000000ff top (v > 0.5), 0x00ffffff, 0x0000ffff
//   bottom, exact.
// Co-issued (c1 = (0, 1, 0, 0), c2 = (1, 0, 1, 1)): "+cnd r0.xyz, r0.a" in ps_1_1..1_3 selects
// the second source (c1, green, tolerance 1) everywhere, visual.c's "always selects" (fx9 gets
// there as the pair reads its sources before either writes: the cnd sees the r0.a of before the
// mov, t0.a - 0 = 1); ps_1_4 behaves as without the flag; "+cnd r0.a" co-issued with a colour
// instruction compares as usual, here 2u - 1 (past [-1, 1] in between) against 0.5: white at
// u = 0.625, black at 0.875.
TEST_P(DriverFidelityStages, CndIncludingCoissue) {
  static const char* kLegacy =
      "\n def c0, 1, 0, 0, 0\n texcoord t0\n mov r0, t0\n dp3 r1, r0, c0\n mov r0.a, r1.a\n"
      " cnd r0, r0.a, c1, c2";
  static const char* kLegacyCoissue =
      "\n def c0, 1, 0, 0, 0\n def c3, 0.5, 0.5, 0.5, 0\n texcoord t0\n mov r0, t0\n"
      " sub r0, r0, c3\n add r1, c0, c0\n dp3 r1, r0, r1\n mov r0.a, r1.a\n"
      " +cnd r0.xyz, r0.a, c1, c2";
  static const char* kLegacyCoissue2 =
      "\n def c0, 1, 0, 0, 0\n def c3, 0.5, 0.5, 0.5, 0\n texcoord t0\n mov r0, t0\n"
      " sub r0, r0, c3\n add r1, c0, c0\n dp3 r1, r0, r1\n mov r0, r1\n"
      " mov r0.xyz, r1.a\n +cnd r0.a, r0.a, c1, c2\n mov r0.xyz, r0.a";
  static const char* k14 =
      "ps_1_4\n def c0, 0, 0, 0, 1\n texcrd r0.xyz, t0\n mov r0.a, c0.a\n cnd r0, r0, c1, c2";
  static const char* k14Coissue =
      "ps_1_4\n def c0, 0, 0, 0, 1\n texcrd r0.xyz, t0\n mov r0.a, c0.a\n"
      " +cnd r0.xyz, r0, c1, c2";
  static const char* k14Coissue2 =
      "ps_1_4\n def c0, 0, 0, 0, 1\n texcrd r0.xyz, t0\n mov r0.a, r0.x\n"
      " mov r1.xyz, c0.a\n +cnd r1.a, r0.a, c1, c2\n mov r0.xyz, r1.a\n mov r0.a, c0.a";
  const float c_plain[2][4] = {{0, 0, 0, 0}, {1, 1, 1, 1}};
  const float c_coissue[2][4] = {{0, 1, 0, 0}, {1, 0, 1, 1}};
  struct Probe {
    uint32_t x, y, color;
    int tolerance;
  };
  struct Row {
    std::string ps;
    const float (*constants)[4];
    std::vector<Probe> probes;
  };
  std::vector<Row> rows;
  for (const char* v : {"ps_1_1", "ps_1_2", "ps_1_3"}) {
    rows.push_back({std::string(v) + kLegacy,
                    c_plain,
                    {{2, 2, 0x00ffffff, 0},
                     {2, 6, 0x00ffffff, 0},
                     {6, 2, 0x00000000, 1},
                     {6, 6, 0x00000000, 1}}});
    rows.push_back({std::string(v) + kLegacyCoissue,
                    c_coissue,
                    {{2, 2, 0x0000ff00, 1},
                     {2, 6, 0x0000ff00, 1},
                     {6, 2, 0x0000ff00, 1},
                     {6, 6, 0x0000ff00, 1}}});
    rows.push_back({std::string(v) + kLegacyCoissue2,
                    c_coissue,
                    {{5, 2, 0x00ffffff, 1},
                     {5, 6, 0x00ffffff, 1},
                     {7, 2, 0x00000000, 1},
                     {7, 6, 0x00000000, 1}}});
  }
  rows.push_back({k14,
                  c_plain,
                  {{2, 2, 0x00ff00ff, 0},
                   {6, 2, 0x000000ff, 0},
                   {2, 6, 0x00ffffff, 0},
                   {6, 6, 0x0000ffff, 0}}});
  rows.push_back({k14Coissue,
                  c_coissue,
                  {{2, 2, 0x00ffffff, 0},
                   {6, 2, 0x0000ffff, 0},
                   {2, 6, 0x00ff00ff, 0},
                   {6, 6, 0x000000ff, 0}}});
  rows.push_back({k14Coissue2,
                  c_coissue,
                  {{2, 2, 0x00ffffff, 0},
                   {6, 2, 0x00000000, 0},
                   {2, 6, 0x00ffffff, 0},
                   {6, 6, 0x00000000, 0}}});
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f, float(x), float(1 - y)})
      d.push_back(f);
  });
  for (const Row& r : rows) {
    auto e = effect(std::string("technique T { pass P { FVF = XYZ | TEX1; ") + kUnlit +
                    "PixelShader = asm {\n" + r.ps + "\n}; } }");
    ASSERT_TRUE(e) << r.ps;
    ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Pixel, 1, &r.constants[0][0], 2),
              "");
    rt::Image got = draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 2}}, data, 0xff00ffff, 8, 8);
    for (const Probe& p : r.probes)
      EXPECT_EQ(match(got, p.x, p.y, p.color, p.tolerance), "") << r.ps;
  }
}

// texkill_test on a 16x16 target: four texture coordinates running from -0.1 to 0.9 across the
// quad, each in another direction (u rightwards, v leftwards, w downwards, q upwards, all
// counted in D3D9's pixel centres: -0.1 + x / 16 and so on), so each kills the pixels of one
// edge. ps_1_1 texkill kills on any negative component, q included: the clear colour (green)
// stays at the edges, the shader's red inside; ps_2_0 likewise with blue over yellow. visual.c
// compares exactly; its probes straddle each edge's kill line, here pixels 1 | 2 and 14 | 15.
TEST_P(DriverFidelityStages, TexkillOnEachComponent) {
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    float r = float(x), t = float(y);  // 0 left / top, 1 right / bottom of the target
    for (float f :
         {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f, -0.1f + r, 0.9f - r, -0.1f + t, 0.9f - t})
      d.push_back(f);
  });
  const std::tuple<const char*, uint32_t, uint32_t> rows[] = {
      {"ps_1_1\n def c0, 1.0, 0.0, 0.0, 1.0\n texkill t0\n mov r0, c0", 0xff00ff00, 0x00ff0000},
      {"ps_2_0\n dcl t0\n def c0, 0.0, 0.0, 1.0, 1.0\n texkill t0\n mov oC0, c0", 0xffffff00,
       0x000000ff},
  };
  for (auto [ps, clear, drawn] : rows) {
    auto e = effect(std::string("technique T { pass P { FVF = XYZ | TEX1; ") + kUnlit +
                    "PixelShader = asm {\n" + ps + "\n}; } }");
    ASSERT_TRUE(e) << ps;
    rt::Image got = draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 4}}, data, clear, 16, 16);
    uint32_t kept = clear & 0xffffff;
    for (uint32_t y : {1u, 2u, 14u, 15u})
      for (uint32_t x : {1u, 2u, 14u, 15u}) {
        bool inside = (x == 2 || x == 14) && (y == 2 || y == 14);
        EXPECT_EQ(match(got, x, y, inside ? drawn : kept, 0), "") << ps;
      }
  }
}

// texdepth_test on a 16x4 target: a depth buffer cleared to 0 gets a gradient (z = x / 16 at the
// pixel centres) from a white quad drawn with ZFunc ALWAYS; then the same quad with ZFunc GREATER,
// no depth writes and a ps_1_4 texdepth of c0 (depth = c0.r / c0.g, constants clamped to [-1, 1],
// the result to [0, 1], a zero g giving 1) draws blue where that depth passes. visual.c's rows
// (exact), c0 set through SetPixelShaderConstantF, the target cleared before each:
// (0.25, 2) -> 0.25 ("25 % - 2 pixel" blue, "+ 2" white); (0.25, 0.5) -> 0.5; (-1, 0.1) -> 0;
// (-0.25, -0.5) -> 0.5; (1, -0.1) -> 0; (1, 0.5) -> 1; (0.5, 0) -> 1.
TEST_P(DriverFidelityStages, TexdepthReplacesTheDepth) {
  auto fill = effect(
      "technique T { pass P { FVF = XYZ; Lighting = FALSE; CullMode = NONE; ZEnable = TRUE; "
      "ZWriteEnable = TRUE; ZFunc = ALWAYS; } }");
  auto test = effect(
      "technique T { pass P { FVF = XYZ; Lighting = FALSE; CullMode = NONE; ZEnable = TRUE; "
      "ZWriteEnable = FALSE; ZFunc = GREATER;\n PixelShader = asm { ps_1_4\n def c1, 0, 0, 1, 1\n "
      "mov r5, c0\n"
      " phase\n texdepth r5\n mov r0, c1 }; } }");
  ASSERT_TRUE(fill && test);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, float(x)}) d.push_back(f);
  });
  struct Row {
    float c0[4];
    uint32_t clear;
    std::vector<std::pair<uint32_t, uint32_t>> probes;  // pixel x, colour
  } rows[] = {
      {{0.25f, 2.0f, 0, 0}, 0xffffffff, {{3, 0x000000ff}, {5, 0x00ffffff}}},
      {{0.25f, 0.5f, 0, 0}, 0xffffff00, {{7, 0x000000ff}, {9, 0x00ffff00}}},
      {{-1.0f, 0.1f, 0, 0}, 0xffff0000, {{1, 0x00ff0000}}},
      {{-0.25f, -0.5f, 0, 0}, 0xff00ff00, {{7, 0x000000ff}, {9, 0x0000ff00}}},
      {{1.0f, -0.1f, 0, 0}, 0xffffff00, {{1, 0x00ffff00}}},
      {{1.0f, 0.5f, 0, 0}, 0xff00ff00, {{15, 0x000000ff}}},
      {{0.5f, 0.0f, 0, 0}, 0xffff0000, {{15, 0x000000ff}}},
  };
  target(0xffffff00, 16, 4);
  ASSERT_EQ(renderer_->set_depth_stencil(16, 4), "");
  renderer_->clear(rt::kClearTarget | rt::kClearZBuffer, 0xffffff00, 0.0f, 0);
  draw_on(*fill, kPlain, data);
  for (const Row& r : rows) {
    renderer_->clear(rt::kClearTarget, r.clear, 0.0f, 0);
    ASSERT_EQ(renderer_->set_shader_constant_f(rt::ShaderStage::Pixel, 0, r.c0, 1), "");
    draw_on(*test, kPlain, data);
    rt::Image got = renderer_->read_target(0);
    for (auto [x, want] : r.probes)
      EXPECT_EQ(match(got, x, 2, want, 0), "") << "c0 = " << r.c0[0] << ", " << r.c0[1];
  }
}

// float_texture_test: a 1x1 R32F texture of 0.0 through the default stage 0 reads (0, 1, 1):
// 0x0000ffff, exact (D3D9 fills the missing channels with 1).
TEST_P(DriverFidelityStages, R32fTextureMissingChannelsReadOne) {
  rt::Image img(1, 1, 1);
  rt::Texture& tex = texture(rt::Format::R32F, img);
  auto e = effect(std::string("texture Tex; technique T { pass P { FVF = XYZ | TEX1; ") + kUnlit +
                  "Texture[0] = <Tex>; } }");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f, float(x), float(y)}) d.push_back(f);
  });
  EXPECT_EQ(
      match(draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 2}}, data, 0xff0000ff), 2, 2, 0x0000ffff, 0),
      "");
}

INSTANTIATE_TEST_SUITE_P(Devices, DriverFidelityStages,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
