// D3D9's fixed-function pipeline, rendered, against CPU references of D3D9's documented
// formulas (written out below, independently of the generated HLSL): each texture operation and
// argument modifier ("Texture Blending"), each light type with attenuation, spot falloff and
// specular ("Mathematics of Lighting"), fog modes ("Fog Formulas") and texture-coordinate
// generation. On both devices.
//
// Geometry: one triangle (-1,-1) (-1,3) (3,-1) in clip space covering the 4x4 target, or a
// pre-transformed quad for the texture stages. Vertex results are affine over the triangle, so
// the reference at a pixel is the barycentric mix of the per-vertex references at D3D9's pixel
// centre (NDC x = -1 + 2 px / W). Tolerance 2e-3: float interpolation over a triangle four
// targets wide, plus fx9's 1/128-pixel vertical correction times the largest gradient used.
#include <array>
#include <cmath>
#include <functional>

#include "render_fixture.h"

namespace {

using fx9_test::RenderTest;
using V3 = std::array<float, 3>;
using V4 = std::array<float, 4>;

float dot3(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 norm3(V3 a) {
  float l = std::sqrt(dot3(a, a));
  return {a[0] / l, a[1] / l, a[2] / l};
}
float sat(float x) { return std::min(1.0f, std::max(0.0f, x)); }

class FixedFunction : public RenderTest {
 protected:
  rt::Image draw(rt::Effect& e, const std::vector<rt::VertexElement>& layout, const std::vector<float>& data,
                 uint32_t w = 4, uint32_t h = 4) {
    return render_primitive(e, layout, data, w, h);
  }

  // The covering triangle at z = 0.5 with a normal per vertex, drawn; `ref` gives each vertex's
  // reference from its position and normal, into `want`.
  rt::Image draw_with_normals(rt::Effect& e, const V3 (&normals)[3], const std::function<V4(V3, V3)>& ref,
                              std::array<V4, 3>& want) {
    std::vector<float> data;
    for (int k = 0; k < 3; ++k) {
      V3 p = {kCorners[k][0], kCorners[k][1], 0.5f};
      for (float f : {p[0], p[1], p[2], 1.0f}) data.push_back(f);
      for (float f : normals[k]) data.push_back(f);
      want[k] = ref(p, normals[k]);
    }
    return draw(e, {{"POSITION0", 4}, {"NORMAL0", 3}}, data);
  }

  // The covering triangle's clip-space corners, clockwise on screen (D3D9's front faces).
  static constexpr float kCorners[3][2] = {{-1, -1}, {-1, 3}, {3, -1}};

  // Checks every pixel against the barycentric mix of per-vertex references.
  void expect_interpolated(const rt::Image& got, const std::array<V4, 3>& at_vertex, const std::string& what,
                           float tol = 2e-3f) {
    for (uint32_t py = 0; py < got.height; ++py)
      for (uint32_t px = 0; px < got.width; ++px) {
        float x = -1.0f + 2.0f * float(px) / float(got.width), y = 1.0f - 2.0f * float(py) / float(got.height);
        float l1 = (y + 1) / 4, l2 = (x + 1) / 4, l0 = 1 - l1 - l2;
        for (uint32_t c = 0; c < 4; ++c) {
          float want = l0 * at_vertex[0][c] + l1 * at_vertex[1][c] + l2 * at_vertex[2][c];
          EXPECT_NEAR(got.at(px, py, c), want, tol) << what << " pixel " << px << "," << py << " channel " << c;
        }
      }
  }
};

// ---- texture stages ----

// D3DTOP formulas on (arg1, arg2, arg0) and the alphas they blend by.
V4 texture_op(const std::string& op, V4 a1, V4 a2, V4 a0, float diffuse_a, float tex_a, float factor_a,
              float current_a) {
  V4 r{};
  for (int c = 0; c < 4; ++c) {
    float x1 = a1[c], x2 = a2[c], x0 = a0[c], v = 0;
    if (op == "SELECTARG1") v = x1;
    else if (op == "SELECTARG2") v = x2;
    else if (op == "MODULATE") v = x1 * x2;
    else if (op == "MODULATE2X") v = 2 * x1 * x2;
    else if (op == "MODULATE4X") v = 4 * x1 * x2;
    else if (op == "ADD") v = x1 + x2;
    else if (op == "ADDSIGNED") v = x1 + x2 - 0.5f;
    else if (op == "ADDSIGNED2X") v = 2 * (x1 + x2 - 0.5f);
    else if (op == "SUBTRACT") v = x1 - x2;
    else if (op == "ADDSMOOTH") v = x1 + x2 - x1 * x2;
    else if (op == "BLENDDIFFUSEALPHA") v = x1 * diffuse_a + x2 * (1 - diffuse_a);
    else if (op == "BLENDTEXTUREALPHA") v = x1 * tex_a + x2 * (1 - tex_a);
    else if (op == "BLENDFACTORALPHA") v = x1 * factor_a + x2 * (1 - factor_a);
    else if (op == "BLENDTEXTUREALPHAPM") v = x1 + x2 * (1 - tex_a);
    else if (op == "BLENDCURRENTALPHA") v = x1 * current_a + x2 * (1 - current_a);
    else if (op == "MODULATEALPHA_ADDCOLOR") v = c < 3 ? a1[c] + a1[3] * x2 : a1[3];
    else if (op == "MODULATECOLOR_ADDALPHA") v = c < 3 ? x1 * x2 + a1[3] : a1[3];
    else if (op == "MODULATEINVALPHA_ADDCOLOR") v = c < 3 ? (1 - a1[3]) * x2 + x1 : a1[3];
    else if (op == "MODULATEINVCOLOR_ADDALPHA") v = c < 3 ? (1 - x1) * x2 + a1[3] : a1[3];
    else if (op == "DOTPRODUCT3")
      v = 4 * ((a1[0] - 0.5f) * (a2[0] - 0.5f) + (a1[1] - 0.5f) * (a2[1] - 0.5f) + (a1[2] - 0.5f) * (a2[2] - 0.5f));
    else if (op == "MULTIPLYADD") v = x0 + x1 * x2;
    else if (op == "LERP") v = x0 * x1 + (1 - x0) * x2;
    r[c] = sat(v);
  }
  return r;
}

class FixedFunctionStages : public FixedFunction {
 protected:
  void SetUp() override {
    FixedFunction::SetUp();
    texels_ = rt::Image(4, 4, 4);
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x) {
        texels_.at(x, y, 0) = float(x) / 3.0f;
        texels_.at(x, y, 1) = float(y) / 3.0f;
        texels_.at(x, y, 2) = float((x + 2 * y) % 4) / 3.0f;
        texels_.at(x, y, 3) = 0.25f + 0.5f * float(x * y) / 9.0f;
      }
    textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                                      rt::Format::A32B32G32R32F, 4, 4));
    ASSERT_EQ(textures_.back()->upload(texels_), "");
    tex_ = textures_.back().get();
  }

  // A pre-transformed quad over the 4x4 target (two triangles, XYZRHW), a constant diffuse
  // colour and texture coordinates on the texel centres' grid.
  rt::Image quad(rt::Effect& e) {
    std::vector<rt::VertexElement> layout = {{"POSITION0", 4}, {"COLOR0", 4}, {"TEXCOORD0", 2}};
    auto v = [&](float x, float y, std::vector<float>& out) {
      for (float f : {x - 0.5f, y - 0.5f, 0.5f, 1.0f}) out.push_back(f);
      for (float f : kDiffuse) out.push_back(f);
      out.push_back(x / 4.0f);
      out.push_back(y / 4.0f);
    };
    std::vector<float> d;
    v(0, 0, d), v(4, 0, d), v(0, 4, d), v(4, 0, d), v(4, 4, d), v(0, 4, d);
    return draw(e, layout, d);
  }

  static constexpr V4 kDiffuse = {0.8f, 0.4f, 0.2f, 0.6f};
  static constexpr V4 kFactor = {0.25f, 0.5f, 0.75f, 0.3f};  // TextureFactor 0x4D4080BF
  rt::Image texels_;
  rt::Texture* tex_ = nullptr;
};

constexpr V4 FixedFunctionStages::kDiffuse;
constexpr V4 FixedFunctionStages::kFactor;

TEST_P(FixedFunctionStages, EveryColorOperationMatchesD3D9sFormula) {
  const char* ops[] = {"SELECTARG1", "SELECTARG2", "MODULATE", "MODULATE2X", "MODULATE4X", "ADD",
                       "ADDSIGNED", "ADDSIGNED2X", "SUBTRACT", "ADDSMOOTH", "BLENDDIFFUSEALPHA",
                       "BLENDTEXTUREALPHA", "BLENDFACTORALPHA", "BLENDTEXTUREALPHAPM", "BLENDCURRENTALPHA",
                       "MODULATEALPHA_ADDCOLOR", "MODULATECOLOR_ADDALPHA", "MODULATEINVALPHA_ADDCOLOR",
                       "MODULATEINVCOLOR_ADDALPHA", "DOTPRODUCT3", "MULTIPLYADD", "LERP"};
  // TextureFactor as D3DCOLOR: A 0x4D (0.3), R 0x40, G 0x80, B 0xBF.
  const float factor[4] = {64 / 255.0f, 128 / 255.0f, 191 / 255.0f, 77 / 255.0f};
  for (const char* op : ops) {
    auto e = effect(std::string("texture Tex; technique T { pass P { Texture[0] = <Tex>; MinFilter[0] = POINT; MagFilter[0] = POINT; "
                                "TextureFactor = 0x4D4080BF; ColorOp[0] = ") +
                    op + "; ColorArg1[0] = TEXTURE; ColorArg2[0] = DIFFUSE; ColorArg0[0] = TFACTOR; "
                         "AlphaOp[0] = " + op + "; AlphaArg1[0] = TEXTURE; AlphaArg2[0] = DIFFUSE; AlphaArg0[0] = TFACTOR; } }");
    ASSERT_TRUE(e) << op;
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), tex_).ok);
    rt::Image got = quad(*e);
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x) {
        V4 t = {texels_.at(x, y, 0), texels_.at(x, y, 1), texels_.at(x, y, 2), texels_.at(x, y, 3)};
        V4 f = {factor[0], factor[1], factor[2], factor[3]};
        V4 want = texture_op(op, t, kDiffuse, f, kDiffuse[3], t[3], f[3], kDiffuse[3]);
        // DOTPRODUCT3 replicates into alpha whatever the alpha operation.
        for (uint32_t c = 0; c < 4; ++c)
          EXPECT_NEAR(got.at(x, y, c), want[c], 1e-5) << op << " texel " << x << "," << y << " channel " << c;
      }
  }
}

TEST_P(FixedFunctionStages, ArgumentModifiersTempAndTwoStages) {
  // Stage 0: temp = (1 - texture) * diffuse.aaaa; stage 1: current = temp + tfactor (stage 1
  // has no texture: an operation reading TEXTURE there passes the current colour, as the
  // drivers do).
  auto e = effect(R"(texture Tex; technique T { pass P {
    Texture[0] = <Tex>; MinFilter[0] = POINT; MagFilter[0] = POINT; TextureFactor = 0x4D4080BF;
    ColorOp[0] = MODULATE; ColorArg1[0] = TEXTURE | COMPLEMENT; ColorArg2[0] = DIFFUSE | ALPHAREPLICATE;
    AlphaOp[0] = SELECTARG1; AlphaArg1[0] = DIFFUSE; ResultArg[0] = TEMP;
    ColorOp[1] = ADD; ColorArg1[1] = TEMP; ColorArg2[1] = TFACTOR;
    AlphaOp[1] = MODULATE; AlphaArg1[1] = TEXTURE; AlphaArg2[1] = TEMP;
  } })");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), tex_).ok);
  rt::Image got = quad(*e);
  const float factor[3] = {64 / 255.0f, 128 / 255.0f, 191 / 255.0f};
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      for (uint32_t c = 0; c < 3; ++c) {
        float temp = sat((1 - texels_.at(x, y, c)) * kDiffuse[3]);
        EXPECT_NEAR(got.at(x, y, c), sat(temp + factor[c]), 1e-5) << x << "," << y << " " << c;
      }
      // Stage 1 has no texture: its alpha operation reads TEXTURE, so it passes the current
      // alpha through, the diffuse alpha (stage 0 wrote TEMP).
      EXPECT_NEAR(got.at(x, y, 3), kDiffuse[3], 1e-5);
    }
}

TEST_P(FixedFunctionStages, DefaultStagesModulateTheTextureByDiffuse) {
  // D3D9's defaults: stage 0 MODULATE(TEXTURE, CURRENT) and SELECTARG1(TEXTURE) alpha.
  auto e = effect("texture Tex; technique T { pass P { Texture[0] = <Tex>; MinFilter[0] = POINT; MagFilter[0] = POINT; } }");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), tex_).ok);
  rt::Image got = quad(*e);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      for (uint32_t c = 0; c < 3; ++c) EXPECT_NEAR(got.at(x, y, c), texels_.at(x, y, c) * kDiffuse[c], 1e-5);
      EXPECT_NEAR(got.at(x, y, 3), texels_.at(x, y, 3), 1e-5);
    }
}

TEST_P(FixedFunctionStages, AnOperationFromAParameterFollowsItsValue) {
  // ColorOp[0] = <Op>: D3DTOP_MODULATE (4) first, then D3DTOP_SELECTARG1 (2) after SetInt.
  auto e = effect("int Op = 4; texture Tex; technique T { pass P { Texture[0] = <Tex>; MinFilter[0] = POINT; "
                  "MagFilter[0] = POINT; ColorOp[0] = <Op>; ColorArg1[0] = TEXTURE; ColorArg2[0] = DIFFUSE; } }");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), tex_).ok);
  rt::Image modulated = quad(*e);
  ASSERT_TRUE(e->set_int(e->parameter_by_name(rt::kNoHandle, "Op"), 2).ok);
  rt::Image selected = quad(*e);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x)
      for (uint32_t c = 0; c < 3; ++c) {
        EXPECT_NEAR(modulated.at(x, y, c), texels_.at(x, y, c) * kDiffuse[c], 1e-5);
        EXPECT_NEAR(selected.at(x, y, c), texels_.at(x, y, c), 1e-5);
      }
}

// ---- transform and lighting ----

struct Light {
  int type = 3;  // D3DLIGHT_POINT 1, SPOT 2, DIRECTIONAL 3
  V3 pos{}, dir{0, 0, 1};
  V3 diffuse{1, 1, 1}, specular{0, 0, 0}, ambient{0, 0, 0};
  float range = 1e30f, a0 = 1, a1 = 0, a2 = 0, theta = 0, phi = 0, falloff = 1;
};

// D3D9's vertex colour with identity transforms (camera space = object space): "Mathematics of
// Lighting". Diffuse = Ce + Ca (Ga + sum Atten Spot La) + Cd sum Atten Spot (N.L) Ld, saturated,
// alpha Cd.a; specular = Cs sum Atten Spot (N.H)^P Ls (H from the local viewer).
std::pair<V4, V4> d3d9_light(V3 p, V3 n, const Light& L, V4 cd, V4 ca, V4 ce, V4 cs, float power, V3 global) {
  V3 l;
  float att = 1, spot = 1;
  if (L.type == 3) {
    l = norm3({-L.dir[0], -L.dir[1], -L.dir[2]});
  } else {
    V3 d = {L.pos[0] - p[0], L.pos[1] - p[1], L.pos[2] - p[2]};
    float dist = std::sqrt(dot3(d, d));
    l = {d[0] / dist, d[1] / dist, d[2] / dist};
    att = dist > L.range ? 0 : 1 / (L.a0 + L.a1 * dist + L.a2 * dist * dist);
    if (L.type == 2) {
      float rho = dot3(norm3({-L.dir[0], -L.dir[1], -L.dir[2]}), l);
      float ct = std::cos(L.theta / 2), cp = std::cos(L.phi / 2);
      spot = rho > ct ? 1 : rho <= cp ? 0 : std::pow((rho - cp) / (ct - cp), L.falloff);
    }
  }
  float ndl = std::max(0.0f, dot3(n, l));
  V3 eye = norm3({-p[0], -p[1], -p[2]});
  V3 h = norm3({eye[0] + l[0], eye[1] + l[1], eye[2] + l[2]});
  float spec = ndl > 0 ? std::pow(std::max(0.0f, dot3(n, h)), power) : 0;
  V4 diffuse{}, specular{};
  for (int c = 0; c < 3; ++c) {
    diffuse[c] = sat(ce[c] + ca[c] * (global[c] + att * spot * L.ambient[c]) + cd[c] * att * spot * ndl * L.diffuse[c]);
    specular[c] = sat(cs[c] * att * spot * spec * L.specular[c]);
  }
  diffuse[3] = cd[3];
  return {diffuse, specular};
}

std::string light_states(const Light& L) {
  auto v3 = [](V3 v) {
    return "{" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) + ", 0}";
  };
  const char* type = L.type == 1 ? "POINT" : L.type == 2 ? "SPOT" : "DIRECTIONAL";
  return std::string("LightEnable[0] = true; LightType[0] = ") + type + "; LightPosition[0] = " + v3(L.pos) +
         "; LightDirection[0] = " + v3(L.dir) + "; LightDiffuse[0] = " + v3(L.diffuse) + "; LightSpecular[0] = " +
         v3(L.specular) + "; LightAmbient[0] = " + v3(L.ambient) + "; LightRange[0] = " + std::to_string(L.range) +
         "; LightAttenuation0[0] = " + std::to_string(L.a0) + "; LightAttenuation1[0] = " + std::to_string(L.a1) +
         "; LightAttenuation2[0] = " + std::to_string(L.a2) + "; LightTheta[0] = " + std::to_string(L.theta) +
         "; LightPhi[0] = " + std::to_string(L.phi) + "; LightFalloff[0] = " + std::to_string(L.falloff) + ";";
}

class FixedFunctionLighting : public FixedFunction {
 protected:
  // The covering triangle at z = 0.5 with one normal per vertex; the vertex colours are
  // written to TEXCOORD0/1 by an assembly pixel shader reading COLOR0 (diffuse) or COLOR1.
  void check(const Light& L, const std::string& extra_states, bool specular_out, const std::string& what) {
    const V4 cd = {0.9f, 0.6f, 0.3f, 0.7f}, ca = {0.5f, 0.5f, 0.5f, 1}, ce = {0.05f, 0.1f, 0.0f, 0}, cs = {1, 0.8f, 0.6f, 1};
    const V3 global = {0.2f, 0.1f, 0.0f};  // Ambient = 0x00331A00
    const V3 normals[3] = {norm3({0, 0, -1}), norm3({0.3f, 0, -1}), norm3({0, -0.4f, -1})};
    std::string ps = specular_out ? "ps_2_0\n dcl v1\n mov oC0, v1" : "ps_2_0\n dcl v0\n mov oC0, v0";
    auto e = effect("technique T { pass P { Lighting = true; SpecularEnable = true; LocalViewer = true; "
                    "MaterialDiffuse = {0.9, 0.6, 0.3, 0.7}; MaterialAmbient = {0.5, 0.5, 0.5, 1}; "
                    "MaterialEmissive = {0.05, 0.1, 0, 0}; MaterialSpecular = {1, 0.8, 0.6, 1}; MaterialPower = 8; "
                    "Ambient = 0x00331A00; " +
                    light_states(L) + extra_states + " PixelShader = asm {\n" + ps + "\n}; } }");
    ASSERT_TRUE(e) << what;
    std::array<V4, 3> want;
    rt::Image got = draw_with_normals(*e, normals, [&](V3 p, V3 n) {
      auto [d, s] = d3d9_light(p, n, L, cd, ca, ce, cs, 8, global);
      return specular_out ? V4{s[0], s[1], s[2], 0} : d;
    }, want);
    expect_interpolated(got, want, what);
  }
};

constexpr float FixedFunction::kCorners[3][2];

TEST_P(FixedFunctionLighting, DirectionalLight) {
  Light L;
  L.dir = {0.2f, -0.3f, 1};
  L.ambient = {0.1f, 0.2f, 0.3f};
  L.specular = {0.5f, 0.5f, 0.5f};
  check(L, "", false, "directional diffuse");
  check(L, "", true, "directional specular");
}

TEST_P(FixedFunctionLighting, PointLightWithAttenuationAndRange) {
  Light L;
  L.type = 1;
  L.pos = {0.5f, 0.5f, -2};
  L.a0 = 0.5f, L.a1 = 0.2f, L.a2 = 0.05f;
  L.specular = {1, 1, 1};
  check(L, "", false, "point diffuse");
  check(L, "", true, "point specular");
  // Out of range everywhere: only emissive and global ambient remain.
  L.range = 1.0f;
  check(L, "", false, "point out of range");
}

TEST_P(FixedFunctionLighting, SpotLightFalloffBetweenThetaAndPhi) {
  Light L;
  L.type = 2;
  L.pos = {0, 0, -1.5f};
  L.dir = {0, 0, 1};
  L.theta = 0.6f, L.phi = 1.6f, L.falloff = 2.0f;
  check(L, "", false, "spot diffuse");
}

TEST_P(FixedFunctionLighting, UnlitPassesTheVertexColours) {
  auto e = effect("technique T { pass P { FVF = XYZ | DIFFUSE; Lighting = false; PixelShader = asm { ps_2_0\n dcl v0\n mov oC0, v0 }; } }");
  ASSERT_TRUE(e);
  std::vector<float> data;
  std::array<V4, 3> want;
  const V4 colors[3] = {{1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0, 0, 1, 0}};
  for (int k = 0; k < 3; ++k) {
    for (float f : {kCorners[k][0], kCorners[k][1], 0.5f, 1.0f}) data.push_back(f);
    for (float f : colors[k]) data.push_back(f);
    want[k] = colors[k];
  }
  expect_interpolated(draw(*e, {{"POSITION0", 4}, {"COLOR0", 4}}, data), want, "unlit");
}

TEST_P(FixedFunctionLighting, TransformsApplyWorldViewProjection) {
  // World scales by 0.5, View moves by (0.25, 0), Projection is identity: the triangle shrinks
  // toward the origin, so the unlit white covers pixels whose centre lies inside it. Once from
  // the pass's transform states, once from the device's SetTransform.
  auto from_states = effect(R"(float4x4 W = {0.5,0,0,0, 0,0.5,0,0, 0,0,1,0, 0,0,0,1};
float4x4 V = {1,0,0,0, 0,1,0,0, 0,0,1,0, 0.25,0,0,1};
technique T { pass P { WorldTransform[0] = <W>; ViewTransform = <V>; Lighting = false; } })");
  auto from_device = effect("technique T { pass P { FVF = XYZ | DIFFUSE; Lighting = false; } }");
  ASSERT_TRUE(from_states && from_device);
  std::vector<float> data;
  for (int k = 0; k < 3; ++k)
    for (float f : {kCorners[k][0], kCorners[k][1], 0.5f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f}) data.push_back(f);
  rt::Image got = draw(*from_states, {{"POSITION0", 4}, {"COLOR0", 4}}, data, 8, 8);
  const float world[16] = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.25f, 0, 0, 1};
  ASSERT_EQ(renderer_->set_transform(256, world), "");
  ASSERT_EQ(renderer_->set_transform(2, view), "");
  EXPECT_NE(renderer_->set_transform(7, view), "");
  rt::Image device = draw(*from_device, {{"POSITION0", 4}, {"COLOR0", 4}}, data, 8, 8);
  EXPECT_EQ(fx9_test::compare_images(device, got, 0.0f, 0.0f, "ff_device_transform_" + fx9_test::device_name({GetParam(), 0})), "");
  // Clip-space triangle (-0.25,-0.5) (-0.25,1.5) (1.75,-0.5): pixel (px, py) is inside when
  // x >= -0.25, y >= -0.5 and x + y <= 1.25 at D3D9's pixel centre (strictly inside here).
  for (uint32_t py = 0; py < 8; ++py)
    for (uint32_t px = 0; px < 8; ++px) {
      float x = -1 + 2 * float(px) / 8, y = 1 - 2 * float(py) / 8;
      bool inside = x > -0.25f && y > -0.5f && x + y < 1.25f;
      bool edge = std::fabs(x + 0.25f) < 1e-3f || std::fabs(y + 0.5f) < 1e-3f || std::fabs(x + y - 1.25f) < 1e-3f;
      if (!edge) {
        EXPECT_EQ(got.at(px, py, 0), inside ? 1.0f : 0.0f) << px << "," << py;
      }
    }
}

// ---- fog and texture-coordinate generation ----

TEST_P(FixedFunctionLighting, LinearVertexFogAndExpTableFog) {
  // Vertex z 2, 6, 10 (camera space = object space); projection scales z into 0..1. Table fog
  // reads the depth after this orthogonal projection (0.05 z), as the drivers do (Wine's
  // fog_test), so the densities are 20 times the eye-space ones.
  const float z[3] = {2, 6, 10};
  auto run = [&](const std::string& fog, const std::function<float(float)>& factor_of, bool per_pixel,
                 const std::string& what) {
    auto e = effect(R"(float4x4 P = {1,0,0,0, 0,1,0,0, 0,0,0.05,0, 0,0,0,1};
texture Tex; technique T { pass P { ProjectionTransform = <P>; Lighting = false; FogEnable = true; FogColor = 0x00FF8000; )" +
                    fog + " } }");
    ASSERT_TRUE(e) << what;
    std::vector<float> data;
    std::array<V4, 3> want;
    for (int k = 0; k < 3; ++k) {
      for (float f : {kCorners[k][0], kCorners[k][1], z[k], 1.0f, 0.2f, 0.4f, 0.6f, 1.0f}) data.push_back(f);
      float f = sat(factor_of(z[k]));
      want[k] = {0.2f * f + 1 * (1 - f), 0.4f * f + (128 / 255.0f) * (1 - f), 0.6f * f, 1};
    }
    rt::Image got = draw(*e, {{"POSITION0", 4}, {"COLOR0", 4}}, data);
    if (!per_pixel) return expect_interpolated(got, want, what);
    // Table fog: the factor of the interpolated depth, per pixel.
    for (uint32_t py = 0; py < 4; ++py)
      for (uint32_t px = 0; px < 4; ++px) {
        float x = -1 + 2 * float(px) / 4, y = 1 - 2 * float(py) / 4;
        float l1 = (y + 1) / 4, l2 = (x + 1) / 4, l0 = 1 - l1 - l2;
        float d = l0 * z[0] + l1 * z[1] + l2 * z[2];
        float f = sat(factor_of(d));
        EXPECT_NEAR(got.at(px, py, 0), 0.2f * f + (1 - f), 3e-3f) << what << " " << px << "," << py;
        EXPECT_NEAR(got.at(px, py, 1), 0.4f * f + (128 / 255.0f) * (1 - f), 3e-3f) << what;
      }
  };
  run("FogVertexMode = LINEAR; FogStart = 1; FogEnd = 12;", [](float d) { return (12 - d) / (12 - 1); }, false,
      "linear vertex fog");
  run("FogTableMode = EXP; FogDensity = 3.0;", [](float d) { return std::exp(-(0.05f * d) * 3.0f); }, true,
      "exp table fog");
  run("FogTableMode = EXP2; FogDensity = 2.0;", [](float d) { return std::exp(-(0.05f * d * 2.0f) * (0.05f * d * 2.0f)); },
      true, "exp2 table fog");
}

TEST_P(FixedFunctionLighting, TextureCoordinateGeneration) {
  const V3 normals[3] = {norm3({0, 0, -1}), norm3({0.5f, 0, -1}), norm3({0, 0.5f, -1})};
  auto run = [&](const char* tci, const std::function<V4(V3, V3)>& ref) {
    auto e = effect(std::string("technique T { pass P { Lighting = false; TexCoordIndex[0] = ") + tci +
                    "; PixelShader = asm { ps_2_0\n dcl t0\n mov oC0, t0 }; } }");
    ASSERT_TRUE(e) << tci;
    std::array<V4, 3> want;
    rt::Image got = draw_with_normals(*e, normals, ref, want);
    expect_interpolated(got, want, tci);
  };
  run("CAMERASPACENORMAL", [](V3, V3 n) { return V4{n[0], n[1], n[2], 1}; });
  run("CAMERASPACEPOSITION", [](V3 p, V3) { return V4{p[0], p[1], p[2], 1}; });
  // R = I - 2 (N.I) N with I the unit vector from the eye to the vertex.
  run("CAMERASPACEREFLECTIONVECTOR", [](V3 p, V3 n) {
    V3 i = norm3(p);
    float d = dot3(n, i);
    return V4{i[0] - 2 * d * n[0], i[1] - 2 * d * n[1], i[2] - 2 * d * n[2], 1};
  });
}

TEST_P(FixedFunctionLighting, TextureTransformMovesCoordinates) {
  // COUNT2: (u, v, 1, 0) times the matrix; its third row translates by (0.25, -0.5). COUNT2 keeps
  // two results, z and w read 0 (as the drivers sample a volume texture, see driver_fidelity_test).
  auto e = effect(R"(float4x4 M = {2,0,0,0, 0,1,0,0, 0.25,-0.5,1,0, 0,0,0,1};
technique T { pass P { Lighting = false; TextureTransform[0] = <M>; TextureTransformFlags[0] = COUNT2;
  PixelShader = asm { ps_2_0
 dcl t0
 mov oC0, t0 }; } })");
  ASSERT_TRUE(e);
  std::vector<float> data;
  std::array<V4, 3> want;
  const float uv[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  for (int k = 0; k < 3; ++k) {
    for (float f : {kCorners[k][0], kCorners[k][1], 0.5f, 1.0f, uv[k][0], uv[k][1]}) data.push_back(f);
    want[k] = {2 * uv[k][0] + 0.25f, uv[k][1] - 0.5f, 0, 0};
  }
  expect_interpolated(draw(*e, {{"POSITION0", 4}, {"TEXCOORD0", 2}}, data), want, "texture transform");
}

INSTANTIATE_TEST_SUITE_P(Devices, FixedFunctionStages,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL), fx9_test::device_name);
INSTANTIATE_TEST_SUITE_P(Devices, FixedFunctionLighting,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL), fx9_test::device_name);

}  // namespace
