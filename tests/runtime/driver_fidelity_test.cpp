// What Windows' D3D9 drivers draw, where it differs from D3D9's documentation or from what fx9
// drew before (issue 20). The expected colours are the measurements Wine's d3d9 visual tests
// record (dlls/d3d9/tests/visual.c: each color_match(getPixelColor(...), expected, tolerance) there
// passed on Windows drivers); each test names the visual.c test and expectation it follows.
// Rows without a visual.c measurement say so and what their expectation follows from.
//
// The draws go into an A8R8G8B8 target, as visual.c's back buffer, and are compared with
// visual.c's own rule: every colour channel within `tolerance` 8-bit steps (alpha ignored, as
// getPixelColor masks it). The states and vertices are visual.c's, scaled to a 4x4 or 8x8 target.
#include <array>
#include <cmath>
#include <cstdio>

#include "driver_fidelity.h"

namespace {

using fx9_test::RenderTest;

using fx9_test::DriverFidelity;
using fx9_test::rgba;

// ---- fog ----

std::string fog_pass(const std::string& fvf, const std::string& table, const std::string& vertex, float start, float end) {
  return "technique T { pass P { FVF = " + fvf + "; Lighting = FALSE; ZEnable = FALSE; CullMode = NONE; "
         "FogEnable = TRUE; FogColor = 0xff00ff00; FogTableMode = " + table + "; FogVertexMode = " + vertex +
         "; FogStart = " + std::to_string(start) + "; FogEnd = " + std::to_string(end) + "; } }";
}

// fog_test, first frame: fog colour green, red (untransformed) and yellow (transformed) quads
// with specular 0xff000000.
TEST_P(DriverFidelity, FogOfPretransformedAndUntransformedVertices) {
  struct Case {
    const char* what;
    bool pretransformed;
    const char *table, *vertex;
    float z;
    uint32_t diffuse, expected;
    int tolerance;
  } cases[] = {
      // "Untransformed vertex with no table or vertex fog": fog from the specular alpha (0xff).
      {"untransformed, no fog mode", false, "NONE", "NONE", 0.1f, 0xffff0000, 0x00ff0000, 0},
      // "Untransformed vertex with linear vertex fog": z = 1 is past FogEnd.
      {"untransformed, linear vertex fog", false, "NONE", "LINEAR", 1.0f, 0xffff0000, 0x0000ff00, 1},
      // "Transformed vertex with linear vertex fog": the specular alpha, not z, gives the fog.
      {"XYZRHW, linear vertex fog", true, "NONE", "LINEAR", 1.0f, 0xffffff00, 0x00ffff00, 0},
      // "Transformed vertex with linear table fog": the vertex z is the fog depth.
      {"XYZRHW, linear table fog", true, "LINEAR", "NONE", 1.0f, 0xffffff00, 0x0000ff00, 1},
  };
  for (const Case& c : cases) {
    auto e = effect(fog_pass(c.pretransformed ? "XYZRHW | DIFFUSE | SPECULAR" : "XYZ | DIFFUSE | SPECULAR", c.table,
                             c.vertex, 0.0f, 1.0f));
    ASSERT_TRUE(e) << c.what;
    auto data = c.pretransformed ? transformed(c.z, c.diffuse, 0xff000000) : untransformed(c.z, c.diffuse, 0xff000000);
    rt::Image got = draw(*e, c.pretransformed ? kXyzrhw : kXyz, data, 0xffff00ff);
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x) EXPECT_EQ(match(got, x, y, c.expected, c.tolerance), "") << c.what;
  }
}

// fog_test, "the special case fogstart == fogend" (512): untransformed quads at z = 0.1 and 1.0 are
// fully fogged ("Untransformed vertex with vertex fog and z = 0.1", 0x0000ff00, tolerance 1); the
// transformed one keeps its colour, its fog coming from the specular alpha (0x00ffff00, exact).
TEST_P(DriverFidelity, FogStartEqualToFogEndFogsEverything) {
  for (float z : {0.1f, 1.0f}) {
    auto e = effect(fog_pass("XYZ | DIFFUSE | SPECULAR", "NONE", "LINEAR", 512.0f, 512.0f));
    ASSERT_TRUE(e);
    EXPECT_EQ(match(draw(*e, kXyz, untransformed(z, 0xffff0000, 0xff000000), 0xff0000ff), 1, 1, 0x0000ff00, 1), "")
        << "z = " << z;
  }
  auto t = effect(fog_pass("XYZRHW | DIFFUSE | SPECULAR", "NONE", "LINEAR", 512.0f, 512.0f));
  ASSERT_TRUE(t);
  EXPECT_EQ(match(draw(*t, kXyzrhw, transformed(1.0f, 0xffffff00, 0xff000000), 0xff0000ff), 1, 1, 0x00ffff00, 0), "");
}

// fog_test, "reversed" vertex fog (FogStart 0.8, FogEnd 0.2) of blue quads (FVF XYZ | DIFFUSE):
// z = 0.1 -> 0x0000ff00 (tolerance 1), 0.7 -> 0x00002bd4 (2), 0.4 -> 0x0000aa55 (2), 0.9 ->
// 0x000000ff (exact).
TEST_P(DriverFidelity, ReversedLinearVertexFog) {
  const std::pair<float, std::pair<uint32_t, int>> rows[] = {
      {0.1f, {0x0000ff00, 1}}, {0.7f, {0x00002bd4, 2}}, {0.4f, {0x0000aa55, 2}}, {0.9f, {0x000000ff, 0}}};
  auto e = effect(fog_pass("XYZ | DIFFUSE", "NONE", "LINEAR", 0.8f, 0.2f));
  ASSERT_TRUE(e);
  for (auto [z, want] : rows) {
    auto data = quad([&](int x, int y, std::vector<float>& d) {
      for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, z}) d.push_back(f);
      for (float f : rgba(0x000000ff)) d.push_back(f);
    });
    EXPECT_EQ(match(draw(*e, {{"POSITION0", 3}, {"COLOR0", 4}}, data, 0xffff0000), 1, 1, want.first, want.second), "")
        << "z = " << z;
  }
}

// fog_test, table fog with transforms (linear, 0..1): a world matrix moving z by -0.5 leaves
// z = 0.5 unfogged ("Unfogged quad", 0x00ff0000, tolerance 4) and fogs z = 1.5 out (0x0000ff00,
// 1); with world z + 1 and an orthogonal projection z - 1 the fog depth is the projected z:
// z = 0.1 gives "Partially fogged quad" 0x00e51900 (tolerance 4), z = 1.0 0x0000ff00 (1).
TEST_P(DriverFidelity, TableFogUsesTheProjectedDepth) {
  const float world_mat1[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -0.5f, 1};
  const float world_mat2[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1};
  const float proj_mat[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -1, 1};
  const float ident[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  struct Case {
    const float *world, *proj;
    float z;
    uint32_t expected;
    int tolerance;
  } cases[] = {{world_mat1, ident, 0.5f, 0x00ff0000, 4},
               {world_mat1, ident, 1.5f, 0x0000ff00, 1},
               {world_mat2, proj_mat, 0.1f, 0x00e51900, 4},
               {world_mat2, proj_mat, 1.0f, 0x0000ff00, 1}};
  auto e = effect(fog_pass("XYZ | DIFFUSE | SPECULAR", "LINEAR", "NONE", 0.0f, 1.0f));
  ASSERT_TRUE(e);
  for (const Case& c : cases) {
    ASSERT_EQ(renderer_->set_transform(256, c.world), "");
    ASSERT_EQ(renderer_->set_transform(3, c.proj), "");
    EXPECT_EQ(match(draw(*e, kXyz, untransformed(c.z, 0xffff0000, 0xff000000), 0xffff00ff), 1, 1, c.expected,
                    c.tolerance),
              "")
        << "z = " << c.z;
  }
}

// fog_with_shader_test (d3d9 visual.c; NVIDIA GeForce 7600GS, recorded on Windows XP): D3D9
// fogs the output of vs/ps 1.x-2.x shaders as it fogs the texture stages'. Red quads (FVF
// XYZ | DIFFUSE) at z = 0.001 + j / 10.02, j = 0..10, fog colour green, FogStart 0.1, FogEnd 0.9;
// visual.c's tolerance is 13 (5 %, "the red and green component are the result of blending").
// Vertex stages: 0 fixed-function, 1 vs_1_1 without oFog, 2 vs_1_1 and 3 vs_2_0 writing the
// reversed fog oFog = (0.9 - z) * 1.25. Pixel stages: 0 the texture stages, 1 ps_1_1, 2 ps_2_0.
// Table fog fogs by the pixel's z, ignoring oFog; vertex fog with a vertex shader takes oFog as
// the factor whatever FogVertexMode says; a vertex shader writing no oFog fogs fully.
TEST_P(DriverFidelity, FogAfterShaders) {
  static const char* kVertex[] = {
      nullptr,
      "vs_1_1\n dcl_position v0\n dcl_color0 v1\n mov oPos, v0\n mov oD0, v1",
      "vs_1_1\n dcl_position v0\n dcl_color0 v1\n def c0, -1.25, 0.0, -0.9, 0.0\n mov oPos, v0\n mov oD0, v1\n"
      " add r0, v0.z, c0.z\n mul oFog, r0.x, c0.x",
      "vs_2_0\n dcl_position v0\n dcl_color0 v1\n def c0, -1.25, 0.0, -0.9, 0.0\n mov oPos, v0\n mov oD0, v1\n"
      " add r0, v0.z, c0.z\n mul oFog, r0.x, c0.x"};
  static const char* kPixel[] = {nullptr, "ps_1_1\n mov r0, v0", "ps_2_0\n dcl v0\n mov oC0, v0"};
  using Row = std::array<uint32_t, 11>;
  static const Row kLinearZ = {0x00ff0000, 0x00ff0000, 0x00df2000, 0x00bf4000, 0x009f6000, 0x007f8000,
                               0x005fa000, 0x0040bf00, 0x0020df00, 0x0000ff00, 0x0000ff00};
  static const Row kFull = {0x0000ff00, 0x0000ff00, 0x0000ff00, 0x0000ff00, 0x0000ff00, 0x0000ff00,
                            0x0000ff00, 0x0000ff00, 0x0000ff00, 0x0000ff00, 0x0000ff00};
  static const Row kExpZ = {0x00ff0000, 0x00e71800, 0x00d12e00, 0x00bd4200, 0x00ab5400, 0x009b6400,
                            0x008d7200, 0x007f8000, 0x00738c00, 0x00689700, 0x005ea100};
  static const Row kExp2Z = {0x00fd0200, 0x00f50200, 0x00f50a00, 0x00e91600, 0x00d92600, 0x00c73800,
                             0x00b24d00, 0x009c6300, 0x00867900, 0x00728d00, 0x005ea100};
  static const Row kOFog = {0x00ff0000, 0x00fe0100, 0x00de2100, 0x00bf4000, 0x009f6000, 0x007f8000,
                            0x005fa000, 0x003fc000, 0x001fe000, 0x0000ff00, 0x0000ff00};
  struct Case {
    int vs, ps;
    const char *vfog, *tfog;
    const Row* colors;
  } cases[] = {
      {0, 1, "NONE", "LINEAR", &kLinearZ}, {0, 1, "EXP", "LINEAR", &kLinearZ},  {0, 1, "EXP2", "LINEAR", &kLinearZ},
      {0, 1, "LINEAR", "NONE", &kLinearZ}, {0, 1, "LINEAR", "LINEAR", &kLinearZ},
      {1, 0, "NONE", "NONE", &kFull},      {1, 0, "NONE", "LINEAR", &kLinearZ}, {1, 0, "EXP", "LINEAR", &kLinearZ},
      {1, 0, "EXP2", "LINEAR", &kLinearZ}, {1, 0, "LINEAR", "LINEAR", &kLinearZ},
      {1, 1, "NONE", "NONE", &kFull},      {1, 1, "LINEAR", "NONE", &kFull},    {1, 1, "EXP", "NONE", &kFull},
      {1, 1, "EXP2", "NONE", &kFull},      {1, 1, "NONE", "LINEAR", &kLinearZ}, {1, 1, "EXP", "LINEAR", &kLinearZ},
      {1, 1, "EXP2", "LINEAR", &kLinearZ}, {1, 1, "LINEAR", "LINEAR", &kLinearZ},
      {1, 1, "NONE", "EXP", &kExpZ},       {1, 1, "NONE", "EXP2", &kExp2Z},
      {2, 0, "NONE", "NONE", &kOFog},      {2, 0, "EXP", "NONE", &kOFog},       {2, 0, "EXP2", "NONE", &kOFog},
      {2, 0, "LINEAR", "NONE", &kOFog},    {3, 0, "NONE", "NONE", &kOFog},      {3, 0, "LINEAR", "NONE", &kOFog},
      {2, 1, "NONE", "NONE", &kOFog},      {2, 1, "EXP", "NONE", &kOFog},       {2, 1, "LINEAR", "NONE", &kOFog},
      {3, 1, "NONE", "NONE", &kOFog},      {3, 1, "EXP2", "NONE", &kOFog},      {2, 2, "NONE", "NONE", &kOFog},
      {2, 2, "LINEAR", "NONE", &kOFog},    {3, 2, "NONE", "NONE", &kOFog},      {3, 2, "EXP", "NONE", &kOFog},
      {2, 1, "NONE", "EXP", &kExpZ},       {2, 1, "NONE", "EXP2", &kExp2Z},     {2, 1, "NONE", "LINEAR", &kLinearZ},
  };
  for (const Case& c : cases) {
    std::string pass = "Lighting = FALSE; ZEnable = FALSE; CullMode = NONE; FogEnable = TRUE; FogColor = 0xff00ff00; "
                       "FogStart = 0.1; FogEnd = 0.9; FogVertexMode = " + std::string(c.vfog) +
                       "; FogTableMode = " + c.tfog + ";";
    pass += kVertex[c.vs] ? std::string("\nVertexShader = asm {\n") + kVertex[c.vs] + "\n};" : " FVF = XYZ | DIFFUSE;";
    if (kPixel[c.ps]) pass += std::string("\nPixelShader = asm {\n") + kPixel[c.ps] + "\n};";
    auto e = effect("technique T { pass P { " + pass + " } }");
    std::string what = "vs" + std::to_string(c.vs) + " ps" + std::to_string(c.ps) + " vertex fog " + c.vfog +
                       ", table fog " + c.tfog;
    ASSERT_TRUE(e) << what;
    for (int j = 0; j < 11; ++j) {
      float z = 0.001f + float(j) / 10.02f;
      auto data = quad([&](int x, int y, std::vector<float>& d) {
        for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, z}) d.push_back(f);
        for (float f : rgba(0xffff0000)) d.push_back(f);
      });
      EXPECT_EQ(match(draw(*e, {{"POSITION0", 3}, {"COLOR0", 4}}, data, 0xffff00ff), 1, 1, (*c.colors)[size_t(j)], 13),
                "")
          << what << ", j = " << j;
    }
  }
}

// ps_3_0 fogs itself: the fog states leave a 3.0 pass's colour alone (D3D9 applies no fixed fog
// to vs/ps 3.0; visual.c's fog_srgbwrite_test and wined3d follow the same rule).
TEST_P(DriverFidelity, Shader3PassesAreNotFogged) {
  auto e = effect("float4 VS(float4 p : POSITION, inout float4 c : COLOR0) : POSITION { return p; }\n"
                  "float4 PS(float4 c : COLOR0) : COLOR { return c; }\n"
                  "technique T { pass P { FogEnable = TRUE; FogColor = 0xff00ff00; FogTableMode = LINEAR; "
                  "FogStart = 0.1; FogEnd = 0.9; CullMode = NONE; ZEnable = FALSE;\n"
                  "VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }");
  ASSERT_TRUE(e);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.8f}) d.push_back(f);
    for (float f : rgba(0xffff0000)) d.push_back(f);
  });
  EXPECT_EQ(match(draw(*e, {{"POSITION0", 3}, {"COLOR0", 4}}, data, 0xffff00ff), 1, 1, 0x00ff0000, 0), "");
}

// ---- lighting ----

// lighting_test, first frame: with no light enabled, identity transforms and D3D9's default
// (zero) material and ambient, lit quads are black with or without normals; unlit ones keep their
// vertex colour (0x00ff0000, 0x00000000, 0x000000ff, and black for the lit quad with normals;
// visual.c compares exactly).
TEST_P(DriverFidelity, LightingWithoutLightsIsBlack) {
  for (bool normals : {false, true}) {
    for (bool lit : {false, true}) {
      auto e = effect(std::string("technique T { pass P { ZEnable = FALSE; CullMode = NONE; Lighting = ") +
                      (lit ? "TRUE" : "FALSE") + "; FVF = XYZ | DIFFUSE" + (normals ? " | NORMAL" : "") + "; } }");
      ASSERT_TRUE(e);
      uint32_t color = normals ? 0xff0000ff : 0xffff0000;
      auto data = quad([&](int x, int y, std::vector<float>& d) {
        for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f}) d.push_back(f);
        if (normals)
          for (float f : {1.0f, 1.0f, 1.0f}) d.push_back(f);
        for (float f : rgba(color)) d.push_back(f);
      });
      std::vector<rt::VertexElement> layout = {{"POSITION0", 3}};
      if (normals) layout.push_back({"NORMAL0", 3});
      layout.push_back({"COLOR0", 4});
      EXPECT_EQ(match(draw(*e, layout, data, 0xffffffff), 1, 1, lit ? 0 : color & 0xffffff, 0), "")
          << (lit ? "lit" : "unlit") << (normals ? " with normals" : " without normals");
    }
  }
}

// ---- pixel shaders 1.x ----

// texkill_test: ps_1_1..1_3 texkill kills where any component of the coordinates, w included,
// is negative (the ps_2_0 rule). Killed pixels keep the clear colour. The test's coordinates
// differ per pixel; here one vertex-constant (0.5, 0.5, 0.5, w) shows the w component alone.
TEST_P(DriverFidelity, Ps1TexkillKillsOnANegativeW) {
  for (const char* ps : {"ps_1_1\n def c0, 1, 0, 0, 1\n texkill t0\n mov r0, c0",
                         "ps_1_3\n def c0, 1, 0, 0, 1\n texkill t0\n mov r0, c0",
                         "ps_2_0\n def c0, 1, 0, 0, 1\n dcl t0\n texkill t0\n mov oC0, c0"}) {
    auto e = effect(std::string("technique T { pass P { PixelShader = asm {\n") + ps + "\n}; } }");
    ASSERT_TRUE(e) << ps;
    for (float w : {1.0f, -1.0f}) {
      auto data = quad([&](int x, int y, std::vector<float>& d) {
        for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, 0.5f, 1.0f, 0.5f, 0.5f, 0.5f, w}) d.push_back(f);
      });
      rt::Image got = draw(*e, {{"POSITION0", 4}, {"TEXCOORD0", 4}}, data, 0xff00ff00);
      EXPECT_EQ(match(got, 1, 1, w < 0 ? 0x0000ff00 : 0x00ff0000, 0), "") << ps << " w = " << w;
    }
  }
}

// ps_1_x arithmetic keeps values past [-1, 1]: fx9 reports D3DCAPS9.PixelShader1xMaxValue =
// FLT_MAX, as current drivers (and wined3d) do, where D3D9's reference rasterizer clamps to
// [-1, 1]. Constants still read clamped to [-1, 1]. (visual.c records no overflow row; issue 20
// notes the hardware its tests ran on kept at least 2.) (1, .5, .25) doubled twice is 4, 2, 1;
// a quarter of it is (1, .5, .25) = 0x00ff8040; the clamped 1 would give 0x00404040.
TEST_P(DriverFidelity, Ps1IntermediatesAreNotClampedConstantsAre) {
  const std::pair<const char*, uint32_t> rows[] = {
      {"ps_1_1\n def c0, 1, 0.5, 0.25, 1\n def c1, 0.25, 0.25, 0.25, 0.25\n add_x2 r0, c0, c0\n mul r0, r0, c1",
       0x00ff8040},
      {"ps_1_4\n def c0, 1, 0.5, 0.25, 1\n def c1, 0.125, 0.125, 0.125, 0.125\n add_x4 r0, c0, c0\n mul r0, r0, c1",
       0x00ff8040},
      // c2 = 2 reads as 1: a quarter is 0x40.
      {"ps_1_1\n def c1, 0.25, 0.25, 0.25, 0.25\n def c2, 2, 2, 2, 2\n mul r0, c2, c1", 0x00404040},
  };
  for (auto [ps, want] : rows) {
    auto e = effect(std::string("technique T { pass P { PixelShader = asm {\n") + ps + "\n}; } }");
    ASSERT_TRUE(e) << ps;
    auto data = quad([&](int x, int y, std::vector<float>& d) {
      for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, 0.5f, 1.0f}) d.push_back(f);
    });
    EXPECT_EQ(match(draw(*e, {{"POSITION0", 4}}, data, 0), 1, 1, want, 1), "") << ps;
  }
}

// texbem with TextureTransformFlags = COUNT4 | PROJECTED: t.xy / t.w + BumpEnvMat * (du, dv), as
// the drivers divide (issue 20; visual.c's texbem_test: its projected rows, w = 128, draw what its
// plain rows draw, see driver_fidelity_stages_test.cpp). Coordinates (2u, 2v, 0, 2) and an offset
// of 0.5 along u land two texels right of the plain lookup (wrapped); dividing the offset as well
// would land one texel right.
TEST_P(DriverFidelity, TexbemDividesProjectedCoordinatesByW) {
  rt::Image bump_img(4, 4, 4);
  for (uint32_t i = 0; i < 16; ++i) bump_img.data[i * 4] = 0.5f;
  rt::Texture& bump = texture(rt::Format::A32B32G32R32F, bump_img);
  rt::Texture& tex = grid();
  auto e = effect(R"(texture Bump; texture Tex; technique T { pass P {
    Texture[0] = <Bump>; Texture[1] = <Tex>; MinFilter[1] = POINT; MagFilter[1] = POINT;
    AddressU[1] = WRAP; AddressV[1] = WRAP; BumpEnvMat00[1] = 1.0; BumpEnvMat11[1] = 1.0;
    TextureTransformFlags[1] = COUNT4 | PROJECTED;
    PixelShader = asm { ps_1_1
      tex t0
      texbem t1, t0
      mov r0, t1 }; } })");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Bump"), &bump).ok);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, 0.5f, 1.0f, float(x), float(y), 2.0f * x, 2.0f * y, 0.0f, 2.0f})
      d.push_back(f);
  });
  rt::Image got = draw(*e, {{"POSITION0", 4}, {"TEXCOORD0", 2}, {"TEXCOORD1", 4}}, data, 0);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) EXPECT_EQ(match(got, x, y, grid_color((x + 2) % 4, y), 1), "");
}

// ---- fixed function ----

// A stage without a texture: an operation reading D3DTA_TEXTURE passes the current colour through
// (the diffuse at stage 0) instead of reading opaque white, as the drivers' alpha-test and
// blending results show (issue 20). Diffuse 0x80402010 with alpha 0x40: SELECTARG1(TEXTURE) gives
// the diffuse colour, and an alpha test GREATER 0x80 on SELECTARG1(TEXTURE) alpha kills it (white
// would pass); a stage without texture reads that do not name TEXTURE are unaffected.
TEST_P(DriverFidelity, StageWithoutTexturePassesTheCurrentColour) {
  const std::pair<const char*, uint32_t> rows[] = {
      {"ColorOp[0] = SELECTARG1; ColorArg1[0] = TEXTURE;", 0x00402010},
      {"ColorOp[0] = MODULATE; ColorArg1[0] = TEXTURE; ColorArg2[0] = DIFFUSE;", 0x00402010},
      {"ColorOp[0] = SELECTARG1; ColorArg1[0] = DIFFUSE; ColorOp[1] = ADD; ColorArg1[1] = TEXTURE; "
       "ColorArg2[1] = CURRENT;", 0x00402010},
      {"ColorOp[0] = SELECTARG1; ColorArg1[0] = DIFFUSE; AlphaOp[0] = SELECTARG1; AlphaArg1[0] = TEXTURE; "
       "AlphaTestEnable = TRUE; AlphaFunc = GREATER; AlphaRef = 0x80;", 0x000000ff},
      {"ColorOp[0] = SELECTARG1; ColorArg1[0] = TFACTOR; TextureFactor = 0xff336699;", 0x00336699},
  };
  for (auto [states, want] : rows) {
    auto e = effect(std::string("technique T { pass P { ") + states + " } }");
    ASSERT_TRUE(e) << states;
    auto data = quad([&](int x, int y, std::vector<float>& d) {
      for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, 0.5f, 1.0f}) d.push_back(f);
      for (float f : rgba(0x40402010)) d.push_back(f);
    });
    EXPECT_EQ(match(draw(*e, {{"POSITION0", 4}, {"COLOR0", 4}}, data, 0xff0000ff), 1, 1, want, 1), "") << states;
  }
}

// fixed_function_bumpmap_test sets BUMPENVMAT00..11 on the BUMPENVMAP stage (stage 0), which is
// what the drivers read; fx9 read stage 1's. The bump map is a V8U8 texture (signed), du = -0.25:
// the lookup of stage 1 moves one texel left (the expectation follows from the rule; the bump
// values are not visual.c's).
TEST_P(DriverFidelity, BumpEnvMapReadsItsOwnStagesMatrix) {
  rt::Image bump_img(4, 4, 2);
  for (uint32_t i = 0; i < 16; ++i) bump_img.data[i * 2] = -0.25f;
  rt::Texture& bump = texture(rt::Format::V8U8, bump_img);
  rt::Texture& tex = grid();
  auto e = effect(R"(texture Bump; texture Tex; technique T { pass P {
    Texture[0] = <Bump>; Texture[1] = <Tex>; MinFilter[1] = POINT; MagFilter[1] = POINT;
    AddressU[1] = CLAMP; AddressV[1] = CLAMP;
    ColorOp[0] = BUMPENVMAP; BumpEnvMat00[0] = 1.0; BumpEnvMat11[0] = 1.0;
    ColorOp[1] = SELECTARG1; ColorArg1[1] = TEXTURE; } })");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Bump"), &bump).ok);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, 0.5f, 1.0f, float(x), float(y), float(x), float(y)})
      d.push_back(f);
  });
  rt::Image got = draw(*e, {{"POSITION0", 4}, {"TEXCOORD0", 2}, {"TEXCOORD1", 2}}, data, 0);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 1; x < 4; ++x) EXPECT_EQ(match(got, x, y, grid_color(x - 1, y), 1), "");
}

// BUMPENVMAP before a stage with COUNT4 | PROJECTED coordinates: the offset moves the divided
// coordinates, as ps_1_x texbem does on the drivers (texbem_test's projected rows; visual.c has
// no fixed-function row). (2u, 2v, 0, 2) with du = 0.5 reads two texels right (wrapped); dividing
// the offset too would read one.
TEST_P(DriverFidelity, BumpEnvMapOffsetIsNotProjected) {
  rt::Image bump_img(4, 4, 2);
  for (uint32_t i = 0; i < 16; ++i) bump_img.data[i * 2] = 0.5f;
  rt::Texture& bump = texture(rt::Format::V8U8, bump_img);
  rt::Texture& tex = grid();
  auto e = effect(R"(texture Bump; texture Tex; technique T { pass P {
    Texture[0] = <Bump>; Texture[1] = <Tex>; MinFilter[1] = POINT; MagFilter[1] = POINT;
    AddressU[1] = WRAP; AddressV[1] = CLAMP; TextureTransformFlags[1] = COUNT4 | PROJECTED;
    ColorOp[0] = BUMPENVMAP; BumpEnvMat00[0] = 1.0; BumpEnvMat11[0] = 1.0;
    ColorOp[1] = SELECTARG1; ColorArg1[1] = TEXTURE; } })");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Bump"), &bump).ok);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, 0.5f, 1.0f, float(x), float(y),
                    2.0f * float(x), 2.0f * float(y), 0.0f, 2.0f})
      d.push_back(f);
  });
  rt::Image got = draw(*e, {{"POSITION0", 4}, {"TEXCOORD0", 2}, {"TEXCOORD1", 4}}, data, 0);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) EXPECT_EQ(match(got, x, y, grid_color((x + 2) % 4, y), 1), "");
}

// test_specular_lighting: a quad at z = 1 facing the viewer (normals (0, 0, -1)), white specular
// material of power 30, identity transforms, on a 5x5 vertex grid; visual.c probes the vertices at
// x, y in {-0.5, 0, 0.5} (pixels 2, 4, 6 of an 8x8 target here). Tolerance 1.
TEST_P(DriverFidelity, SpecularLightingNonLocalViewerLooksAlongZ) {
  struct Case {
    const char* what;
    const char* light;
    bool local;
    uint32_t corner, edge, centre;  // at (-0.5, 0.5), (0, 0.5), (0, 0)
  } cases[] = {
      // expected_directional, expected_directional_local, expected_point, expected_point_local
      {"directional", "LightType[0] = DIRECTIONAL; LightDirection[0] = {0, 0, 1, 0};", false, 0xffffff, 0xffffff,
       0xffffff},
      {"directional local", "LightType[0] = DIRECTIONAL; LightDirection[0] = {0, 0, 1, 0};", true, 0x3c3c3c, 0x717171,
       0xffffff},
      {"point", "LightType[0] = POINT; LightPosition[0] = {0, 0, 0, 0}; LightRange[0] = 100; LightAttenuation2[0] = 1;",
       false, 0x282828, 0x5a5a5a, 0xffffff},
      {"point local", "LightType[0] = POINT; LightPosition[0] = {0, 0, 0, 0}; LightRange[0] = 100; LightAttenuation2[0] = 1;",
       true, 0x000000, 0x070707, 0xffffff},
  };
  std::vector<float> grid;
  auto vertex = [&](int i, int j) {
    for (float f : {-1.0f + 0.5f * float(i), -1.0f + 0.5f * float(j), 1.0f, 0.0f, 0.0f, -1.0f}) grid.push_back(f);
  };
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      vertex(i + 1, j), vertex(i, j), vertex(i, j + 1);
      vertex(i + 1, j), vertex(i, j + 1), vertex(i + 1, j + 1);
    }
  for (const Case& c : cases) {
    auto e = effect(std::string("technique T { pass P { FVF = XYZ | NORMAL; ZEnable = FALSE; CullMode = NONE; "
                                "Lighting = TRUE; SpecularEnable = TRUE; LightEnable[0] = TRUE; LightSpecular[0] = {1, 1, 1, 0}; ") +
                    c.light + " LocalViewer = " + (c.local ? "TRUE" : "FALSE") +
                    "; MaterialSpecular = {1, 1, 1, 1}; MaterialPower = 30; } }");
    ASSERT_TRUE(e) << c.what;
    rt::Image got = draw(*e, {{"POSITION0", 3}, {"NORMAL0", 3}}, grid, 0xff00ff00, 8, 8);
    for (auto [x, y, want] : {std::tuple{2u, 2u, c.corner}, {6u, 2u, c.corner}, {2u, 6u, c.corner}, {6u, 6u, c.corner},
                              {4u, 2u, c.edge}, {2u, 4u, c.edge}, {6u, 4u, c.edge}, {4u, 6u, c.edge},
                              {4u, 4u, c.centre}})
      EXPECT_EQ(match(got, x, y, want, 1), "") << c.what;
  }
}

// lighting_test, tests[]: the default light (LightEnable without SetLight: white, directional
// along +z) on blue quads facing it, through world matrices: identity, singular, a rotation with
// translation -> "Lit quad ..." 0x000000ff; a non-affine world matrix -> 0x00000000 (normals go
// through the inverse transpose of the whole 4x4 world-view matrix). Exact, as visual.c checks.
TEST_P(DriverFidelity, NormalsUseTheInverseTransposeOfWorldView) {
  const float mat[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float mat_singular[16] = {1, 0, 1, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 0, 0.5f, 1};
  const float mat_transf[16] = {0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 10, 10, 10, 1};
  const float mat_nonaffine[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -1, 10, 10, 10, 0};
  // nquad, rotatedquad, translatedquad: corners (x, y, z) and one normal.
  struct Quad {
    float p[4][3], n[3];
  };
  const Quad nquad = {{{-1, -1, 0}, {-1, 1, 0}, {1, 1, 0}, {1, -1, 0}}, {0, 0, -1}};
  const Quad rotated = {{{-10, -11, 11}, {-10, -9, 11}, {-10, -9, 9}, {-10, -11, 9}}, {-1, 0, 0}};
  const Quad translated = {{{-11, -11, -10}, {-11, -9, -10}, {-9, -9, -10}, {-9, -11, -10}}, {0, 0, -1}};
  struct Case {
    const char* what;
    const float* world;
    const Quad* quad;
    uint32_t expected;
  } cases[] = {{"Lit quad with light", mat, &nquad, 0x000000ff},
               {"Lit quad with singular world matrix", mat_singular, &nquad, 0x000000ff},
               {"Lit quad with transformation matrix", mat_transf, &rotated, 0x000000ff},
               {"Lit quad with non-affine matrix", mat_nonaffine, &translated, 0x00000000}};
  auto e = effect("technique T { pass P { FVF = XYZ | NORMAL | DIFFUSE; ZEnable = FALSE; CullMode = NONE; "
                  "Lighting = TRUE; LightEnable[0] = TRUE; } }");
  ASSERT_TRUE(e);
  for (const Case& c : cases) {
    ASSERT_EQ(renderer_->set_transform(256, c.world), "");
    std::vector<float> data;
    for (int k : {0, 1, 2, 2, 3, 0}) {
      for (float f : c.quad->p[k]) data.push_back(f);
      for (float f : c.quad->n) data.push_back(f);
      for (float f : rgba(0xff0000ff)) data.push_back(f);
    }
    rt::Image got = draw(*e, {{"POSITION0", 3}, {"NORMAL0", 3}, {"COLOR0", 4}}, data, 0xffffffff);
    EXPECT_EQ(match(got, 2, 2, c.expected, 0), "") << c.what;
  }
}

// An X8R8G8B8 target has no alpha: DESTALPHA blending reads 1 there whatever was cleared or drawn
// (issue 20; the expectation follows from the format, visual.c's blending rows use A8R8G8B8). A
// green quad blended SRCCOLOR * DESTALPHA + DESTCOLOR * INVDESTALPHA over a red clear of alpha 0:
// green on X8R8G8B8, the red kept on A8R8G8B8. The quad writes alpha 0 itself too.
TEST_P(DriverFidelity, XChannelTargetsBlendWithDestinationAlphaOne) {
  auto e = effect("technique T { pass P { AlphaBlendEnable = TRUE; SrcBlend = DESTALPHA; DestBlend = INVDESTALPHA; } }");
  ASSERT_TRUE(e);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, 0.5f, 1.0f}) d.push_back(f);
    for (float f : rgba(0x0000ff00)) d.push_back(f);
  });
  rt::Image x8 = draw(*e, {{"POSITION0", 4}, {"COLOR0", 4}}, data, 0x00ff0000, 4, 4, rt::Format::X8R8G8B8);
  EXPECT_EQ(match(x8, 1, 1, 0x0000ff00, 0), "");
  // Blending again over what the quad wrote (alpha 0): the X target's alpha is still 1.
  uint32_t passes = 0;
  ASSERT_TRUE(e->begin(&passes).ok);
  ASSERT_TRUE(e->begin_pass(0).ok);
  auto red = data;
  for (size_t v = 0; v < 6; ++v) red[v * 8 + 4] = 1.0f, red[v * 8 + 5] = 0.0f;
  ASSERT_TRUE(e->draw_primitive({{"POSITION0", 4}, {"COLOR0", 4}}, red.data(), 6, false).ok);
  ASSERT_TRUE(e->end_pass().ok);
  ASSERT_TRUE(e->end().ok);
  EXPECT_EQ(match(renderer_->read_target(0), 1, 1, 0x00ff0000, 0), "");
  rt::Image a8 = draw(*e, {{"POSITION0", 4}, {"COLOR0", 4}}, data, 0x00ff0000, 4, 4, rt::Format::A8R8G8B8);
  EXPECT_EQ(match(a8, 1, 1, 0x00ff0000, 0), "");
}

// SetTransform(D3DTS_TEXTURE0) moves stage 0's coordinates where the pass sets no
// TextureTransform[0] (issue 20: the renderer took the matrix and nothing read it). COUNT2 sends
// (u, v, 1, 0) through it: scale 0.5, third row (0.25, 0.25) takes (1, 0) to (0.75, 0.25).
TEST_P(DriverFidelity, DeviceTextureTransformIsUsed) {
  auto e = effect("technique T { pass P { FVF = XYZ | TEX1; ZEnable = FALSE; CullMode = NONE; "
                  "TextureTransformFlags[0] = COUNT2; PixelShader = asm { ps_2_0\n dcl t0\n mov oC0, t0 }; } }");
  ASSERT_TRUE(e);
  const float m[16] = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0.25f, 0.25f, 0, 0, 0, 0, 0, 1};
  ASSERT_EQ(renderer_->set_transform(16, m), "");
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.5f, 1.0f, 0.0f}) d.push_back(f);
  });
  EXPECT_EQ(match(draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", 2}}, data, 0), 1, 1, 0x00bf4000, 1), "");
}

// texture_transform_flags_test: what the texture matrix receives and what the stage samples.
// visual.c draws untransformed quads (FVF XYZ | TEX1 or declarations with 1 or 3 coordinates)
// through SetTransform(D3DTS_TEXTURE0) on a gradient texture (red = v, green = u there); its
// expectations, read back as the coordinates they sample, are the rows below. Here the 4x4 grid
// (texel x = u, y = v, point sampled, clamped) shows the coordinates; exact, as visual.c compares.
// - disabled flags ignore the (zero) matrix: (1, 1) samples the far corner (0x00ffff00);
// - COUNT2 through a zero matrix gives (0, 0) (0x00000000);
// - two coordinates reach the matrix as (u, v, 1, 0): _31 = 1 and _42 = 1 give (1, 0) (0x0000ff00);
// - likewise _32 = 1 turns (0.8, 0.2) into (0, 1) (0x00ff0000);
// - COUNT1 leaves the coordinates as given, whatever the matrix (0x0033cc00: (0.8, 0.2));
// - three coordinates arrive as (u, v, w, 1): _42 = 1 alone gives (0, 1) (0x0000ff00, volume);
// - one arrives as (u, 1, 0, 0): a matrix rotating the components gives (1, 0) (0x00ff0000).
TEST_P(DriverFidelity, TextureTransformExtendsAndCountsCoordinates) {
  rt::Texture& tex = grid();
  struct Case {
    const char* what;
    const char* flags;
    std::array<float, 16> matrix;
    std::vector<float> coords;
    uint32_t texel_x, texel_y;
  } cases[] = {
      {"disabled", "DISABLE", {}, {1, 1}, 3, 3},
      {"COUNT2, zero matrix", "COUNT2", {}, {1, 1}, 0, 0},
      {"COUNT4 of two coordinates", "COUNT4", {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, {0.5f, 0.5f}, 3, 0},
      {"COUNT2, third row", "COUNT2", {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}, {0.8f, 0.2f}, 0, 3},
      {"COUNT1", "COUNT1", {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}, {0.8f, 0.2f}, 3, 0},
      {"COUNT4 of three coordinates", "COUNT4", {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0}, {1, 1, 1}, 0, 3},
      {"COUNT4 of one coordinate", "COUNT4", {0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, {1}, 3, 0},
  };
  for (const Case& c : cases) {
    auto e = effect(std::string("texture Tex; technique T { pass P { FVF = XYZ | TEX1; ZEnable = FALSE; "
                                "CullMode = NONE; Lighting = FALSE; Texture[0] = <Tex>; MinFilter[0] = POINT; "
                                "MagFilter[0] = POINT; AddressU[0] = CLAMP; AddressV[0] = CLAMP; "
                                "ColorOp[0] = SELECTARG1; ColorArg1[0] = TEXTURE; TextureTransformFlags[0] = ") +
                    c.flags + "; } }");
    ASSERT_TRUE(e) << c.what;
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
    ASSERT_EQ(renderer_->set_transform(16, c.matrix.data()), "");
    auto data = quad([&](int x, int y, std::vector<float>& d) {
      for (float f : {x ? 1.0f : -1.0f, y ? -1.0f : 1.0f, 0.1f}) d.push_back(f);
      for (float f : c.coords) d.push_back(f);
    });
    rt::Image got = draw(*e, {{"POSITION0", 3}, {"TEXCOORD0", uint32_t(c.coords.size())}}, data, 0xff0000ff);
    EXPECT_EQ(match(got, 1, 1, grid_color(c.texel_x, c.texel_y), 0), "") << c.what;
  }
}

// shademode_test: ShadeMode = FLAT colours each triangle with its first vertex's colours (D3D9's
// provoking vertex); GOURAUD interpolates. One triangle over the target, red first, then green
// and blue: flat gives red everywhere; pre-transformed and transformed vertices alike. The shader
// rows follow D3DRS_SHADEMODE's documentation (COLOR inputs of pixel shaders are flat too); they
// are not a visual.c measurement.
TEST_P(DriverFidelity, FlatShadingTakesTheFirstVertexColour) {
  const std::pair<const char*, std::string> variants[] = {
      {"XYZRHW", ""},
      {"XYZ", "FVF = XYZ | DIFFUSE; Lighting = FALSE;"},
      {"vs_1_1 + ps_1_1", "VertexShader = asm { vs_1_1\n dcl_position v0\n dcl_color v1\n mov oPos, v0\n mov oD0, v1 };\n"
                          "PixelShader = asm { ps_1_1\n mov r0, v0 };"},
      {"vs_3_0 + ps_3_0", "VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS();"},
  };
  for (const auto& [what, states] : variants) {
    bool pretransformed = std::string(what) == "XYZRHW";
    auto e = effect("float4 VS(float4 p : POSITION, inout float4 c : COLOR0) : POSITION { return p; }\n"
                    "float4 PS(float4 c : COLOR0) : COLOR { return c; }\n"
                    "technique T { pass P { ShadeMode = FLAT; CullMode = NONE; ZEnable = FALSE; " + states + " } }");
    ASSERT_TRUE(e) << what;
    std::vector<float> data;
    const float corners[3][2] = {{-1, -1}, {-1, 3}, {3, -1}};  // clip space; (x + 1) * 2 - 0.5 pixels
    const uint32_t colors[3] = {0xffff0000, 0xff00ff00, 0xff0000ff};
    for (int k = 0; k < 3; ++k) {
      if (pretransformed)
        for (float f : {(corners[k][0] + 1) * 2 - 0.5f, (1 - corners[k][1]) * 2 - 0.5f, 0.5f, 1.0f}) data.push_back(f);
      else
        for (float f : {corners[k][0], corners[k][1], 0.5f, 1.0f}) data.push_back(f);
      for (float f : rgba(colors[k])) data.push_back(f);
    }
    rt::Image got = draw(*e, {{"POSITION0", 4}, {"COLOR0", 4}}, data, 0);
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x) EXPECT_EQ(match(got, x, y, 0x00ff0000, 0), "") << what;
  }
}

// One shader variable in two passes follows each pass's own texture-stage states, as D3D9 applies
// the device's current states to the shader object: ps_1_1 `tex t0` divides by z in the pass
// with TextureTransformFlags[0] = COUNT3 | PROJECTED and not in the other (fx9 used the first
// pass's states for both). (2.5u, 2.5v, 2.5, 1) with (u, v) = (0.625, 0.125) samples texel (2, 0)
// projected and the clamped (3, 1) unprojected; the rule, not a visual.c row. The third pass has
// the second's states again: the two share one generated function.
TEST_P(DriverFidelity, SharedShaderVariableFollowsEachPassesStages) {
  rt::Texture& tex = grid();
  const std::string stage = "Texture[0] = <Tex>; MinFilter[0] = POINT; MagFilter[0] = POINT; AddressU[0] = CLAMP; "
                            "AddressV[0] = CLAMP; CullMode = NONE; ZEnable = FALSE; PixelShader = <ps>;";
  auto e = effect(
      "texture Tex; PixelShader ps = asm { ps_1_1\n tex t0\n mov r0, t0 };\n"
      "technique T { pass Projected { " +
      stage +
      " TextureTransformFlags[0] = COUNT3 | PROJECTED; }\n"
      "pass Plain { " +
      stage +
      " }\n"
      "pass PlainAgain { " +
      stage + " } }");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, 0.5f, 1.0f, 2.5f * 0.625f, 2.5f * 0.125f, 2.5f, 1.0f})
      d.push_back(f);
  });
  const std::vector<rt::VertexElement> layout = {{"POSITION0", 4}, {"TEXCOORD0", 4}};
  for (uint32_t pass : {0u, 1u, 2u}) {
    textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D, rt::Format::A8R8G8B8, 4, 4));
    ASSERT_EQ(renderer_->set_render_target(0, textures_.back().get()), "");
    renderer_->clear(rt::kClearTarget, 0, 1.0f, 0);
    uint32_t passes = 0;
    ASSERT_TRUE(e->begin(&passes).ok);
    ASSERT_TRUE(e->begin_pass(pass).ok);
    rt::Status s = e->draw_primitive(layout, data.data(), 6, false);
    EXPECT_TRUE(s.ok) << s.message;
    ASSERT_TRUE(e->end_pass().ok);
    ASSERT_TRUE(e->end().ok);
    EXPECT_EQ(
        match(renderer_->read_target(0), 1, 1, pass == 0 ? grid_color(2, 0) : grid_color(3, 1), 1),
        "")
        << "pass " << pass;
  }
}

// ---- pipeline plumbing ----

// A pass without a vertex shader (pre-transformed vertices) passes every varying the pixel shader
// reads through, DEPTH0 included (it was a link error: "fragment shader input v_DEPTH0 has no
// matching output"). No visual.c row; the value is the vertex's.
TEST_P(DriverFidelity, PretransformedStagePassesDepth0Through) {
  auto e = effect("float4 PS(float4 d : DEPTH0) : COLOR { return d; }\n"
                  "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }");
  ASSERT_TRUE(e);
  auto data = quad([&](int x, int y, std::vector<float>& d) {
    for (float f : {x * 4.0f - 0.5f, y * 4.0f - 0.5f, 0.5f, 1.0f, 0.25f, 0.5f, 0.75f, 1.0f}) d.push_back(f);
  });
  EXPECT_EQ(match(draw(*e, {{"POSITION0", 4}, {"DEPTH0", 4}}, data, 0), 1, 1, 0x004080bf, 1), "");
}

INSTANTIATE_TEST_SUITE_P(Devices, DriverFidelity, ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
