// Render states against hand-computed pixels: culling and winding, VFACE, blending, colour
// writes, depth, stencil and the alpha test, on both devices.
#include "render_fixture.h"

namespace {

class States : public fx9_test::RenderTest {
 protected:
  // Renders technique `tech` into a fresh 4x4 A32B32G32R32F target cleared to `clear`
  // (D3DCOLOR), with a depth-stencil buffer, drawing `draw` in every pass.
  rt::Image run(rt::Effect& e, const std::string& tech, uint32_t clear,
                const std::function<void(rt::Effect&)>& draw = nullptr) {
    target_ = std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                            rt::Format::A32B32G32R32F, 4, 4);
    EXPECT_EQ(renderer_->set_render_target(0, target_.get()), "");
    EXPECT_EQ(renderer_->set_depth_stencil(4, 4), "");
    renderer_->clear(rt::kClearTarget | rt::kClearZBuffer | rt::kClearStencil, clear, 1.0f, 0);
    EXPECT_TRUE(e.set_technique(e.technique_by_name(tech)).ok) << tech;
    uint32_t passes = 0;
    EXPECT_TRUE(e.begin(&passes).ok);
    for (uint32_t p = 0; p < passes; ++p) {
      rt::Status s = e.begin_pass(p);
      EXPECT_TRUE(s.ok) << s.message;
      if (draw)
        draw(e);
      else
        EXPECT_TRUE(e.draw_quad().ok);
      EXPECT_TRUE(e.end_pass().ok);
    }
    EXPECT_TRUE(e.end().ok);
    return renderer_->read_target(0);
  }
  std::unique_ptr<rt::Texture> target_;
};

const char* kEffect = R"(
float depth = 0.5;
float4 colour = float4(1, 0.5, 0.25, 0.5);
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0, uniform float z) { VSOut o; o.pos = float4(p.xy, z, 1); o.uv = uv; return o; }
float4 PS(float2 uv : TEXCOORD0) : COLOR { return colour; }
float4 PSface(float face : VFACE) : COLOR { return float4(face, 0, 0, 1); }
float4 PSalpha(float2 uv : TEXCOORD0) : COLOR { return float4(1, 1, 1, uv.x); }

technique CullDefault { pass { VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PS(); } }
technique CullCW { pass { CullMode = CW; VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PS(); } }
technique CullNone { pass { CullMode = NONE; VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PSface(); } }
technique Blend { pass { AlphaBlendEnable = TRUE; SrcBlend = SRCALPHA; DestBlend = INVSRCALPHA;
                         VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PS(); } }
technique BlendSubtract { pass { AlphaBlendEnable = TRUE; SrcBlend = ONE; DestBlend = ONE; BlendOp = REVSUBTRACT;
                         VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PS(); } }
technique BlendFactor { pass { AlphaBlendEnable = TRUE; SrcBlend = BLENDFACTOR; DestBlend = ZERO; BlendFactor = 0x80404040;
                         VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PS(); } }
technique ColorWrite { pass { ColorWriteEnable = RED | ALPHA;
                         VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PS(); } }
technique Depth {
  pass Near { VertexShader = compile vs_3_0 VS(0.25); PixelShader = compile ps_3_0 PS(); }
  pass FarLess { ZFunc = LESS; VertexShader = compile vs_3_0 VS(0.75); PixelShader = compile ps_3_0 PSface(); }
}
technique DepthGreater {
  pass Near { VertexShader = compile vs_3_0 VS(0.25); PixelShader = compile ps_3_0 PS(); }
  pass FarGreater { ZFunc = GREATER; VertexShader = compile vs_3_0 VS(0.75); PixelShader = compile ps_3_0 PSface(); }
}
technique NoDepthWrite {
  pass Near { ZWriteEnable = FALSE; VertexShader = compile vs_3_0 VS(0.25); PixelShader = compile ps_3_0 PS(); }
  pass Far { ZFunc = LESS; VertexShader = compile vs_3_0 VS(0.75); PixelShader = compile ps_3_0 PSface(); }
}
technique Stencil {
  pass Mark { StencilEnable = TRUE; StencilFunc = ALWAYS; StencilPass = REPLACE; StencilRef = 3; ColorWriteEnable = 0;
              VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PS(); }
  pass Equal { StencilEnable = TRUE; StencilFunc = EQUAL; StencilRef = 3; ZFunc = ALWAYS;
               ColorWriteEnable = RED | GREEN | BLUE | ALPHA;  // states persist from pass to pass, as in D3D9
               VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PS(); }
  pass NotEqual { StencilEnable = TRUE; StencilFunc = NOTEQUAL; StencilRef = 3; ZFunc = ALWAYS;
                  VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PSface(); }
}
technique AlphaTest { pass { AlphaTestEnable = TRUE; AlphaFunc = GREATEREQUAL; AlphaRef = 128;
                             VertexShader = compile vs_3_0 VS(depth); PixelShader = compile ps_3_0 PSalpha(); } }
)";

void expect_pixel(const rt::Image& img, uint32_t x, uint32_t y, std::array<float, 4> want,
                  float tol = 1e-6f) {
  for (uint32_t c = 0; c < 4; ++c)
    EXPECT_NEAR(img.at(x, y, c), want[c], tol) << "pixel " << x << "," << y << " channel " << c;
}

TEST_P(States, DefaultCullModeKeepsClockwiseTriangles) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  // draw_quad's strip starts top-left, top-right, bottom-left: clockwise on screen.
  rt::Image img = run(*e, "CullDefault", 0xff000000);
  expect_pixel(img, 2, 2, {1, 0.5f, 0.25f, 0.5f});
  img = run(*e, "CullCW", 0xff000000);
  expect_pixel(img, 2, 2, {0, 0, 0, 1});  // culled
}

TEST_P(States, CounterClockwiseTrianglesAreCulledByDefault) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  // Top-left, bottom-left, top-right: counter-clockwise on screen (y down).
  const rt::Effect::Vertex ccw[3] = {{-1, 1, 0, 1, 0, 0}, {-1, -3, 0, 1, 0, 1}, {3, 1, 0, 1, 1, 0}};
  rt::Image img = run(*e, "CullDefault", 0xff000000,
                      [&](rt::Effect& fx) { EXPECT_TRUE(fx.draw_vertices(ccw, 3, false).ok); });
  expect_pixel(img, 1, 1, {0, 0, 0, 1});
  img = run(*e, "CullCW", 0xff000000,
            [&](rt::Effect& fx) { EXPECT_TRUE(fx.draw_vertices(ccw, 3, false).ok); });
  expect_pixel(img, 1, 1, {1, 0.5f, 0.25f, 0.5f});
}

TEST_P(States, VfaceIsPlusOneForClockwiseAndMinusOneForCounterClockwise) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  rt::Image img = run(*e, "CullNone", 0xff000000);
  EXPECT_FLOAT_EQ(img.at(1, 1, 0), 1.0f);
  const rt::Effect::Vertex ccw[3] = {{-1, 1, 0, 1, 0, 0}, {-1, -3, 0, 1, 0, 1}, {3, 1, 0, 1, 1, 0}};
  img = run(*e, "CullNone", 0xff000000,
            [&](rt::Effect& fx) { EXPECT_TRUE(fx.draw_vertices(ccw, 3, false).ok); });
  EXPECT_FLOAT_EQ(img.at(1, 1, 0), -1.0f);
}

TEST_P(States, Blending) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  // dest 0xff204080 = (0.12549, 0.25098, 0.50196, 1); src (1, 0.5, 0.25, 0.5),
  // SRCALPHA/INVSRCALPHA.
  const float dr = 0x20 / 255.0f, dg = 0x40 / 255.0f, db = 0x80 / 255.0f;
  rt::Image img = run(*e, "Blend", 0xff204080);
  expect_pixel(img, 0, 0,
               {0.5f * 1 + 0.5f * dr, 0.5f * 0.5f + 0.5f * dg, 0.5f * 0.25f + 0.5f * db,
                0.5f * 0.5f + 0.5f * 1},
               1e-5f);
  // REVSUBTRACT: dest - src.
  img = run(*e, "BlendSubtract", 0xffffffff);
  expect_pixel(img, 3, 3, {0, 0.5f, 0.75f, 0.5f}, 1e-5f);
  // BLENDFACTOR 0x80404040: (0.25098, 0.25098, 0.25098, 0.50196) times the source.
  const float f = 0x40 / 255.0f, fa = 0x80 / 255.0f;
  img = run(*e, "BlendFactor", 0xff000000);
  expect_pixel(img, 1, 2, {f, 0.5f * f, 0.25f * f, 0.5f * fa}, 1e-5f);
}

// D3D10 state objects in a technique10 pass, lowered to D3D9 states: D3D10 blends alpha with its
// own factors (ONE, ZERO by default), culls by facing with FrontCounterClockwise, and takes the
// stencil reference from SetDepthStencilState.
const char* kStateObjects = R"(
float depth = 0.5;
float4 colour = float4(1, 0.5, 0.25, 0.5);
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = float4(p.xy, depth, 1); o.uv = uv; return o; }
float4 PS(float2 uv : TEXCOORD0) : SV_Target { return colour; }
float4 PSred(float2 uv : TEXCOORD0) : SV_Target { return float4(1, 0, 0, 1); }
BlendState Alpha { BlendEnable[0] = TRUE; SrcBlend = SRC_ALPHA; DestBlend = INV_SRC_ALPHA; };
BlendState Factor { BlendEnable[0] = TRUE; SrcBlend = BLEND_FACTOR; DestBlend = ZERO; SrcBlendAlpha = ONE; DestBlendAlpha = ONE; };
RasterizerState CullFront { CullMode = FRONT; };
RasterizerState CullFrontCCW { CullMode = Front; FrontCounterClockwise = TRUE; };
DepthStencilState Mark { DepthEnable = FALSE; StencilEnable = TRUE; FrontFaceStencilFunc = ALWAYS; FrontFaceStencilPass = REPLACE; };
DepthStencilState Equal { DepthEnable = FALSE; StencilEnable = TRUE; FrontFaceStencilFunc = EQUAL; };
#define SHADERS(ps) SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(NULL); SetPixelShader(CompileShader(ps_4_0, ps()));
technique10 Blend10 { pass { SHADERS(PS) SetBlendState(Alpha, float4(0, 0, 0, 0), 0xFFFFFFFF); } }
technique10 Factor10 { pass { SHADERS(PS) SetBlendState(Factor, float4(0.5, 0.25, 1, 0), 0xFFFFFFFF); } }
technique10 Front { pass { SHADERS(PS) SetRasterizerState(CullFront); } }
technique10 FrontCCW { pass { SHADERS(PS) SetRasterizerState(CullFrontCCW); } }
technique10 Stencil3 { pass { SHADERS(PS) SetDepthStencilState(Mark, 3); } pass { SHADERS(PSred) SetDepthStencilState(Equal, 3); } }
technique10 Stencil2 { pass { SHADERS(PS) SetDepthStencilState(Mark, 3); } pass { SHADERS(PSred) SetDepthStencilState(Equal, 2); } }
)";

TEST_P(States, D3D10StateObjectsBlendCullAndStencil) {
  auto e = effect(kStateObjects);
  ASSERT_TRUE(e);
  const float dr = 0x20 / 255.0f, dg = 0x40 / 255.0f, db = 0x80 / 255.0f;
  rt::Image img = run(*e, "Blend10", 0xff204080);
  expect_pixel(img, 1, 1,
               {0.5f * 1 + 0.5f * dr, 0.5f * 0.5f + 0.5f * dg, 0.5f * 0.25f + 0.5f * db, 0.5f},
               1e-5f);
  // BLEND_FACTOR from SetBlendState's second argument, quantised to a D3DCOLOR as D3D9 holds it.
  img = run(*e, "Factor10", 0xff000000);
  expect_pixel(img, 2, 1, {128 / 255.0f, 0.5f * 64 / 255.0f, 0.25f, 1.5f}, 1e-5f);
  // draw_quad's triangles are clockwise: front faces unless FrontCounterClockwise.
  expect_pixel(run(*e, "Front", 0xff000000), 2, 2, {0, 0, 0, 1});
  expect_pixel(run(*e, "FrontCCW", 0xff000000), 2, 2, {1, 0.5f, 0.25f, 0.5f});
  expect_pixel(run(*e, "Stencil3", 0xff000000), 3, 0, {1, 0, 0, 1});
  expect_pixel(run(*e, "Stencil2", 0xff000000), 3, 0, {1, 0.5f, 0.25f, 0.5f});
}

TEST_P(States, ColorWriteEnableMasksChannels) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  rt::Image img = run(*e, "ColorWrite", 0x00204080);
  expect_pixel(img, 2, 1, {1, 0x40 / 255.0f, 0x80 / 255.0f, 0.5f}, 1e-6f);
}

TEST_P(States, DepthTestAndWrites) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  // Pass 1 writes z = 0.25; pass 2 at z = 0.75 paints red (VFACE = 1) only where it passes.
  rt::Image img = run(*e, "Depth", 0xff000000);
  expect_pixel(img, 1, 1, {1, 0.5f, 0.25f, 0.5f});  // LESS fails: pass 1 stays
  img = run(*e, "DepthGreater", 0xff000000);
  expect_pixel(img, 1, 1, {1, 0, 0, 1});  // GREATER passes
  img = run(*e, "NoDepthWrite", 0xff000000);
  expect_pixel(img, 1, 1, {1, 0, 0, 1});  // z stayed 1.0 (cleared), so 0.75 < 1 passes
}

TEST_P(States, StencilFuncAndOps) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  rt::Image img = run(*e, "Stencil", 0xff000000);
  // Mark writes 3 without colour; Equal draws; NotEqual draws nothing.
  expect_pixel(img, 0, 3, {1, 0.5f, 0.25f, 0.5f});
}

TEST_P(States, AlphaTestDiscardsBelowTheReference) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  // alpha = u = (x + 0.5) / 4: 0.125, 0.375, 0.625, 0.875; AlphaRef 128 -> 0.50196.
  rt::Image img = run(*e, "AlphaTest", 0xff000000);
  EXPECT_FLOAT_EQ(img.at(0, 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(img.at(1, 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(img.at(2, 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(img.at(3, 0, 0), 1.0f);
}

TEST_P(States, EndRestoresTheStatesBeginSaved) {
  auto e = effect(kEffect);
  ASSERT_TRUE(e);
  rt::RenderStates before = renderer_->states();
  (void)run(*e, "Blend", 0xff000000);
  EXPECT_TRUE(renderer_->states() == before);
  ASSERT_TRUE(e->set_technique(e->technique_by_name("Blend")).ok);
  uint32_t passes;
  ASSERT_TRUE(e->begin(&passes, rt::kDoNotSaveState).ok);
  ASSERT_TRUE(e->begin_pass(0).ok);
  ASSERT_TRUE(e->end_pass().ok);
  ASSERT_TRUE(e->end().ok);
  EXPECT_EQ(renderer_->states().get(27), 1u) << "D3DXFX_DONOTSAVESTATE leaves AlphaBlendEnable set";
}

INSTANTIATE_TEST_SUITE_P(Devices, States,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
