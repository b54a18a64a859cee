// D3D9 assembly shaders run: every instruction and modifier against values worked out by hand
// from the D3D9 reference's definition of the instruction (the comment beside each row shows
// the arithmetic), per profile, on both devices; and one small effect written in assembly and in
// HLSL renders the same pixels. Inputs are `def` constants (exact in float), results are read
// from a float render target, so the tolerance is float round-off (1e-5) except where the row
// says otherwise (transcendental functions: 1e-4, llvmpipe's exp2/log2/sin/cos are not
// correctly rounded).
#include <array>
#include <cmath>
#include <functional>

#include "render_fixture.h"

namespace {

using fx9_test::RenderTest;

// The inputs every pixel-shader row may read.
const char* kDefs = R"(
      def c0, 0.5, -1.5, 2.0, 0.25
      def c1, 2.0, 0.5, -1.0, 4.0
      def c2, 0.1, 0.2, 0.3, 0.4
      def c3, 1.0, 0.0, 0.0, 0.5
      def c4, 0.0, 2.0, 0.0, -1.0
)";

const char* kQuadVS = R"(
struct VSOut { float4 pos : POSITION; float4 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = float4(uv, 0, 1); return o; }
)";

struct Row {
  const char* name;
  const char* profile;  // ps_2_0, ps_3_0, ps_1_1, ps_1_4 ...
  const char* code;     // after the defs; ps_2_0+ writes oC0, ps_1_x leaves r0
  float want[4];
  float tolerance;
};

// clang-format off
const Row kPixelRows[] = {
    {"add", "ps_2_0", "add r0, c0, c1\n mov oC0, r0", {2.5f, -1.0f, 1.0f, 4.25f}, 1e-5f},
    {"sub", "ps_2_0", "sub r0, c0, c1\n mov oC0, r0", {-1.5f, -2.0f, 3.0f, -3.75f}, 1e-5f},
    {"mul", "ps_2_0", "mul r0, c0, c1\n mov oC0, r0", {1.0f, -0.75f, -2.0f, 1.0f}, 1e-5f},
    // c0 * c1 + c2
    {"mad", "ps_2_0", "mad r0, c0, c1, c2\n mov oC0, r0", {1.1f, -0.55f, -1.7f, 1.4f}, 1e-5f},
    // 0.5*2 - 1.5*0.5 + 2*-1 = -1.75, replicated
    {"dp3", "ps_2_0", "dp3 r0, c0, c1\n mov oC0, r0", {-1.75f, -1.75f, -1.75f, -1.75f}, 1e-5f},
    {"dp4", "ps_2_0", "dp4 r0, c0, c1\n mov oC0, r0", {-0.75f, -0.75f, -0.75f, -0.75f}, 1e-5f},
    {"rcp", "ps_2_0", "rcp r0, c1.x\n mov oC0, r0", {0.5f, 0.5f, 0.5f, 0.5f}, 1e-5f},
    // rsq takes |x|: 1/sqrt(4)
    {"rsq_abs", "ps_2_0", "rsq r0, -c1.w\n mov oC0, r0", {0.5f, 0.5f, 0.5f, 0.5f}, 1e-5f},
    {"min", "ps_2_0", "min r0, c0, c1\n mov oC0, r0", {0.5f, -1.5f, -1.0f, 0.25f}, 1e-5f},
    {"max", "ps_2_0", "max r0, c0, c1\n mov oC0, r0", {2.0f, 0.5f, 2.0f, 4.0f}, 1e-5f},
    // 2^0.25 = 1.189207
    {"exp", "ps_2_0", "exp r0, c0.w\n mov oC0, r0", {1.189207f, 1.189207f, 1.189207f, 1.189207f}, 1e-4f},
    // log2(|-1|)... log2(4) = 2
    {"log", "ps_2_0", "log r0, c1.w\n mov oC0, r0", {2.0f, 2.0f, 2.0f, 2.0f}, 1e-4f},
    // frac(-1.5) = 0.5
    {"frc", "ps_2_0", "frc r0, c0\n mov oC0, r0", {0.5f, 0.5f, 0.0f, 0.25f}, 1e-5f},
    {"abs", "ps_2_0", "abs r0, c0\n mov oC0, r0", {0.5f, 1.5f, 2.0f, 0.25f}, 1e-5f},
    // (0.5,-1.5,2) x (2,0.5,-1) = (1.5-1, 4+0.5, 0.25+3); w kept from c2
    {"crs", "ps_2_0", "mov r0, c2\n crs r0.xyz, c0, c1\n mov oC0, r0", {0.5f, 4.5f, 3.25f, 0.4f}, 1e-5f},
    // c2 * (c0 - c1) + c1
    {"lrp", "ps_2_0", "lrp r0, c2, c0, c1\n mov oC0, r0", {1.85f, 0.1f, -0.1f, 2.5f}, 1e-5f},
    // c0 / sqrt(0.25 + 2.25 + 4), w scaled too
    {"nrm", "ps_2_0", "nrm r0, c0\n mov oC0, r0", {0.1961161f, -0.5883484f, 0.7844645f, 0.0980581f}, 1e-5f},
    // |0.5|^2
    {"pow", "ps_2_0", "pow r0, c1.y, c1.x\n mov oC0, r0", {0.25f, 0.25f, 0.25f, 0.25f}, 1e-4f},
    // cos(0.1), sin(0.1); ps_2_0 spells the D3DSINCOSCONST registers
    {"sincos_2_0", "ps_2_0", "mov r0, c3\n sincos r0.xy, c2.x, c4, c4\n mov oC0, r0", {0.9950042f, 0.0998334f, 0.0f, 0.5f}, 1e-4f},
    {"sincos_3_0", "ps_3_0", "mov r0, c3\n sincos r0.xy, c2.x\n mov oC0, r0", {0.9950042f, 0.0998334f, 0.0f, 0.5f}, 1e-4f},
    // c0 >= 0 ? c1 : c2
    {"cmp", "ps_2_0", "cmp r0, c0, c1, c2\n mov oC0, r0", {2.0f, 0.2f, -1.0f, 4.0f}, 1e-5f},
    // 0.5*2 - 1.5*0.5 + 0.1
    {"dp2add", "ps_2_0", "dp2add r0, c0, c1, c2.x\n mov oC0, r0", {0.35f, 0.35f, 0.35f, 0.35f}, 1e-5f},
    // rows c1..c4: dp4(c0, c1) = -0.75, dp4(c0, c2) = 0.05 - 0.3 + 0.6 + 0.1, dp4(c0, c3) = 0.625,
    // dp4(c0, c4) = -3.25
    {"m4x4", "ps_2_0", "m4x4 r0, c0, c1\n mov oC0, r0", {-0.75f, 0.45f, 0.625f, -3.25f}, 1e-5f},
    // dp3 with c1, c2, c3: -1.75, 0.35, 0.5; w kept
    {"m3x3", "ps_2_0", "mov r0, c2\n m3x3 r0.xyz, c0, c1\n mov oC0, r0", {-1.75f, 0.35f, 0.5f, 0.4f}, 1e-5f},
    {"m3x2", "ps_2_0", "mov r0, c2\n m3x2 r0.xy, c0, c1\n mov oC0, r0", {-1.75f, 0.35f, 0.3f, 0.4f}, 1e-5f},
    // Without a mask m3x3 still writes only xyz.
    {"m3x3_no_mask", "ps_2_0", "mov r0, c2\n m3x3 r0, c0, c1\n mov oC0, r0", {-1.75f, 0.35f, 0.5f, 0.4f}, 1e-5f},
    // dp4 with c1, c2, c3
    {"m4x3", "ps_2_0", "mov r0, c4\n m4x3 r0.xyz, c0, c1\n mov oC0, r0", {-0.75f, 0.45f, 0.625f, -1.0f}, 1e-5f},
    // dp3 with c1..c4: -1.75, 0.35, 0.5, -3
    {"m3x4", "ps_2_0", "m3x4 r0, c0, c1\n mov oC0, r0", {-1.75f, 0.35f, 0.5f, -3.0f}, 1e-5f},
    // Source modifiers and swizzles.
    {"negate_swizzle", "ps_2_0", "mov r0, -c0.wzyx\n mov oC0, r0", {-0.25f, -2.0f, 1.5f, -0.5f}, 1e-5f},
    {"replicate", "ps_2_0", "mov r0, c0.y\n mov oC0, r0", {-1.5f, -1.5f, -1.5f, -1.5f}, 1e-5f},
    // .xy reads .xyyy, rgba spelling
    {"short_swizzle", "ps_2_0", "mov r0, c0.gr\n mov oC0, r0", {-1.5f, 0.5f, 0.5f, 0.5f}, 1e-5f},
    {"abs_modifier", "ps_3_0", "mov r0, -c0_abs\n mov oC0, r0", {-0.5f, -1.5f, -2.0f, -0.25f}, 1e-5f},
    {"write_mask", "ps_2_0", "mov r0, c2\n mov r0.yw, c1\n mov oC0, r0", {0.1f, 0.5f, 0.3f, 4.0f}, 1e-5f},
    {"sat", "ps_2_0", "mov_sat r0, c0\n mov oC0, r0", {0.5f, 0.0f, 1.0f, 0.25f}, 1e-5f},
    {"pp_centroid_ignored", "ps_2_0", "mul_pp r0, c0, c1\n mov oC0, r0", {1.0f, -0.75f, -2.0f, 1.0f}, 1e-5f},
    // Flow control (ps_2_x / ps_3_0).
    {"rep", "ps_3_0", "defi i0, 3, 0, 0, 0\n mov r0, c2.x\n rep i0\n add r0, r0, c2.x\n endrep\n mov oC0, r0", {0.4f, 0.4f, 0.4f, 0.4f}, 1e-5f},
    // aL = 1, 3 (count 2, start 1, step 2): c1 + c3
    {"loop_aL", "ps_3_0", "defi i0, 2, 1, 2, 0\n mov r0, c2.w\n mul r0, r0, c4.x\n loop aL, i0\n add r0, r0, c[aL]\n endloop\n mov oC0, r0", {3.0f, 0.5f, -1.0f, 4.5f}, 1e-5f},
    {"if_gt", "ps_3_0", "if_gt c0.z, c0.x\n mov r0, c1\n else\n mov r0, c2\n endif\n mov oC0, r0", {2.0f, 0.5f, -1.0f, 4.0f}, 1e-5f},
    {"if_bool", "ps_3_0", "defb b0, false\n if b0\n mov r0, c1\n else\n mov r0, c2\n endif\n mov oC0, r0", {0.1f, 0.2f, 0.3f, 0.4f}, 1e-5f},
    // 0.5 > 0.1, -1.5 > 0.2, 2 > 0.3, 0.25 > 0.4
    {"setp_predicate", "ps_3_0", "setp_gt p0, c0, c2\n mov r0, c2\n (p0) mov r0, c1\n mov oC0, r0", {2.0f, 0.2f, -1.0f, 0.4f}, 1e-5f},
    {"predicate_not", "ps_3_0", "setp_gt p0, c0, c2\n mov r0, c2\n (!p0) mov r0, c1\n mov oC0, r0", {0.1f, 0.5f, 0.3f, 4.0f}, 1e-5f},
    {"break_c", "ps_3_0", "defi i0, 10, 0, 0, 0\n mov r0, c4.x\n rep i0\n add r0, r0, c2.x\n break_ge r0.x, c2.z\n endrep\n mov oC0, r0", {0.3f, 0.3f, 0.3f, 0.3f}, 1e-5f},
    {"call_label", "ps_3_0", "mov r0, c2\n call l1\n mov oC0, r0\n ret\n label l1\n add r0, r0, c3\n ret", {1.1f, 0.2f, 0.3f, 0.9f}, 1e-5f},
    // ps_1_x: constants read clamped to [-1, 1]; r0 is the output.
    {"ps11_range", "ps_1_1", "mov r0, c0", {0.5f, -1.0f, 1.0f, 0.25f}, 1e-5f},
    // (0.1+0.1)*2 ...: results are not clamped (PixelShader1xMaxValue = FLT_MAX, as the
    // drivers report; the [-1, 1] of D3D9's reference is gone)
    {"ps11_add_x2", "ps_1_1", "add_x2 r0, c2, c2", {0.4f, 0.8f, 1.2f, 1.6f}, 1e-5f},
    {"ps11_d2", "ps_1_1", "add_d2 r0, c2, c2", {0.1f, 0.2f, 0.3f, 0.4f}, 1e-5f},
    {"ps11_complement", "ps_1_1", "mov r0, 1-c2", {0.9f, 0.8f, 0.7f, 0.6f}, 1e-5f},
    // 2 * (x - 0.5)
    {"ps11_bx2", "ps_1_1", "mov r0, c2_bx2", {-0.8f, -0.6f, -0.4f, -0.2f}, 1e-5f},
    {"ps11_bias", "ps_1_1", "mov r0, c2_bias", {-0.4f, -0.3f, -0.2f, -0.1f}, 1e-5f},
    {"ps11_x2_source", "ps_1_4", "mov r0, c2_x2", {0.2f, 0.4f, 0.6f, 0.8f}, 1e-5f},
    // r0.a = 0.4 <= 0.5: second choice
    {"ps11_cnd", "ps_1_1", "mov r0, c2\n cnd r0, r0.a, c3, c2", {0.1f, 0.2f, 0.3f, 0.4f}, 1e-5f},
    // c2 * (c3 - c2) + c2
    {"ps11_lrp", "ps_1_1", "lrp r0, c2, c3, c2", {0.19f, 0.16f, 0.21f, 0.44f}, 1e-5f},
    // 0.1*0.1 + 0.2*0.2 + 0.3*0.3 = 0.14, saturated
    {"ps11_dp3_sat", "ps_1_1", "dp3_sat r0, c2, c2", {0.14f, 0.14f, 0.14f, 0.14f}, 1e-5f},
    // Co-issue: rgb and alpha in one slot; the alpha half reads r0 before the rgb half writes it.
    {"ps11_coissue", "ps_1_1", "mov r0, c2\n mul r0.rgb, c3, c3\n + mov r0.a, r0.r", {1.0f, 0.0f, 0.0f, 0.1f}, 1e-5f},
    // c4 reads clamped (0, 1, 0, -1); biased (-0.5, 0.5, -0.5, -1.5) >= 0 picks c3 only in y
    {"ps12_cmp", "ps_1_2", "cmp r0, c4_bias, c3, c2", {0.1f, 0.0f, 0.3f, 0.4f}, 1e-5f},
    {"ps12_dp4", "ps_1_2", "dp4 r0, c2, c3", {0.3f, 0.3f, 0.3f, 0.3f}, 1e-5f},
    // ps_1_4 results are not clamped to [-8, 8] either (PixelShader1xMaxValue = FLT_MAX)
    // (1, 0, 0, 0.5) doubled four times: x reaches 16, w 8
    {"ps14_range", "ps_1_4", "add r0, c3, c3\n add r0, r0, r0\n add r0, r0, r0\n add r0, r0, r0", {16.0f, 0.0f, 0.0f, 8.0f}, 1e-5f},
    // texcrd reads texture coordinate set 0 of the quad's single pixel: (0.5, 0.5, 0, 1)
    {"ps14_texcrd", "ps_1_4", "texcrd r0.rgb, t0\n mov r0.a, c3.a", {0.5f, 0.5f, 0.0f, 0.5f}, 1e-5f},
    {"ps11_texcoord", "ps_1_1", "texcoord t0\n mov r0, t0", {0.5f, 0.5f, 0.0f, 1.0f}, 1e-5f},
};
// clang-format on

class Asm : public RenderTest {
 protected:
  // One pixel drawn with the HLSL quad vertex shader and `ps` as the pixel shader.
  rt::Image run_pixel(const std::string& ps) {
    auto e = effect(std::string(kQuadVS) + "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = asm {\n" +
                    ps + "\n}; } }");
    if (!e) return rt::Image(1, 1, 4);
    return render(*e, 1, 1);
  }
};

TEST_P(Asm, PixelInstructionsComputeD3D9sResults) {
  for (const Row& row : kPixelRows) {
    std::string ps = std::string(row.profile) + kDefs + row.code;
    rt::Image got = run_pixel(ps);
    for (uint32_t c = 0; c < 4; ++c)
      EXPECT_NEAR(got.at(0, 0, c), row.want[c], row.tolerance) << row.name << " channel " << c;
  }
}

// Vertex rows: computed in the vertex shader into oT0 (not saturated), passed through ps_2_0.
struct VertexRow {
  const char* name;
  const char* profile;
  const char* code;
  float want[4];
  float tolerance;
};

// clang-format off
const VertexRow kVertexRows[] = {
    {"slt", "vs_1_1", "slt oT0, c0, c2", {0.0f, 1.0f, 0.0f, 1.0f}, 1e-5f},
    {"sge", "vs_1_1", "sge oT0, c0, c2", {1.0f, 0.0f, 1.0f, 0.0f}, 1e-5f},
    // lit (0.5, 0.25, _, 2): (1, 0.5, 0.25^2, 1)
    {"lit", "vs_1_1", "lit oT0, c5", {1.0f, 0.5f, 0.0625f, 1.0f}, 1e-4f},
    // lit with x <= 0: no diffuse, no specular
    {"lit_back", "vs_1_1", "lit oT0, -c5", {1.0f, 0.0f, 0.0f, 1.0f}, 1e-5f},
    // dst (_, 2, 3, _), (_, 6, _, 8): (1, 12, 3, 8)
    {"dst", "vs_1_1", "dst oT0, c6, c7", {1.0f, 12.0f, 3.0f, 8.0f}, 1e-5f},
    // expp(2.5) in vs_1_1: (2^2, 0.5, 2^2.5, 1)
    {"expp_11", "vs_1_1", "expp oT0, c8.x", {4.0f, 0.5f, 5.656854f, 1.0f}, 1e-3f},
    // logp(10): exponent 3, mantissa 1.25, log2 10, 1
    {"logp_11", "vs_1_1", "logp oT0, c8.y", {3.0f, 1.25f, 3.321928f, 1.0f}, 1e-3f},
    {"exp_full", "vs_1_1", "exp oT0, c8.x", {5.656854f, 5.656854f, 5.656854f, 5.656854f}, 1e-4f},
    // log(0) is -FLT_MAX
    {"log_zero", "vs_1_1", "log r0, c4.x\n slt oT0, r0, c4.w", {1.0f, 1.0f, 1.0f, 1.0f}, 1e-5f},
    {"frc", "vs_1_1", "frc oT0, c0", {0.5f, 0.5f, 0.0f, 0.25f}, 1e-5f},
    // mov to a0 in vs_1_1 rounds down: 1.7 -> 1, reads c[1 + 1]
    {"mov_a0_floor", "vs_1_1", "mov a0.x, c8.z\n mov oT0, c[a0.x + 1]", {0.1f, 0.2f, 0.3f, 0.4f}, 1e-5f},
    // mova rounds to nearest: 1.7 -> 2, reads c[2 + 1]
    {"mova_round", "vs_2_0", "mova a0.x, c8.z\n mov oT0, c[a0.x + 1]", {1.0f, 0.0f, 0.0f, 0.5f}, 1e-5f},
    {"m4x4", "vs_1_1", "m4x4 oT0, c0, c1", {-0.75f, 0.45f, 0.625f, -3.25f}, 1e-5f},
    {"sgn", "vs_2_0", "sgn r0, c0, r1, r2\n mov oT0, r0", {1.0f, -1.0f, 1.0f, 1.0f}, 1e-5f},
    {"rep_vs", "vs_2_0", "defi i0, 4, 0, 0, 0\n mov r0, c4.x\n rep i0\n add r0, r0, c2\n endrep\n mov oT0, r0", {0.4f, 0.8f, 1.2f, 1.6f}, 1e-5f},
    {"vs30_outputs", "vs_3_0", "mov o1, c2", {0.1f, 0.2f, 0.3f, 0.4f}, 1e-5f},
};
// clang-format on

TEST_P(Asm, VertexInstructionsComputeD3D9sResults) {
  const char* kVertexDefs = R"(
      def c5, 0.5, 0.25, 0.0, 2.0
      def c6, 0.0, 2.0, 3.0, 0.0
      def c7, 0.0, 6.0, 0.0, 8.0
      def c8, 2.5, 10.0, 1.7, 0.0
)";
  for (const VertexRow& row : kVertexRows) {
    bool vs3 = std::string(row.profile) == "vs_3_0";
    std::string vs = std::string(row.profile) +
                     (vs3 ? "\n dcl_position v0\n dcl_position o0\n dcl_texcoord0 o1\n mov o0, v0\n"
                          : "\n dcl_position v0\n mov oPos, v0\n") +
                     kDefs + kVertexDefs + row.code;
    std::string ps = vs3 ? "ps_3_0\n dcl_texcoord0 v0\n mov oC0, v0" : "ps_2_0\n dcl t0\n mov oC0, t0";
    auto e = effect("technique T { pass P { VertexShader = asm {\n" + vs + "\n}; PixelShader = asm {\n" + ps +
                    "\n}; } }");
    ASSERT_TRUE(e) << row.name;
    rt::Image got = render(*e, 1, 1);
    for (uint32_t c = 0; c < 4; ++c)
      EXPECT_NEAR(got.at(0, 0, c), row.want[c], row.tolerance) << row.name << " channel " << c;
  }
}

// ps_3_0 indexes its input registers by the loop counter: a vs_3_0 writes four texture
// coordinates of distinct magnitudes, the pixel shader sums v0 + v[aL] + v0[aL + 1] over
// aL = 1, 2 (v0 + v1 + v2 + v2 + v3), so a wrong register shows in the digits; an undeclared
// v4 read through the index is zero (aL = 3 in the second loop).
TEST_P(Asm, PixelInputsIndexedByTheLoopCounter) {
  const char* vs = R"(vs_3_0
    def c0, 0.001, 0.002, 0.003, 0.004
    def c1, 0.01, 0.02, 0.03, 0.04
    def c2, 0.1, 0.2, 0.3, 0.4
    def c3, 1.0, 2.0, 3.0, 4.0
    dcl_position v0
    dcl_position o0
    dcl_texcoord0 o1
    dcl_texcoord1 o2
    dcl_texcoord2 o3
    dcl_texcoord3 o4
    mov o0, v0
    mov o1, c0
    mov o2, c1
    mov o3, c2
    mov o4, c3)";
  const char* ps = R"(ps_3_0
    defi i0, 2, 1, 1, 0
    defi i1, 1, 3, 1, 0
    dcl_texcoord0 v0
    dcl_texcoord1 v1
    dcl_texcoord2 v2
    dcl_texcoord3 v3
    mov r0, v0
    loop aL, i0
      add r0, r0, v[aL]
      add r0, r0, v0[aL + 1]
    endloop
    loop aL, i1
      add r0, r0, v[aL + 1]
    endloop
    mov oC0, r0)";
  auto e = effect(std::string("technique T { pass P { VertexShader = asm {\n") + vs +
                  "\n}; PixelShader = asm {\n" + ps + "\n}; } }");
  ASSERT_TRUE(e);
  rt::Image got = render(*e, 1, 1);
  const float want[4] = {1.211f, 2.422f, 3.633f, 4.844f};  // 0.001 + 0.01 + 2 * 0.1 + 1, ...
  for (uint32_t c = 0; c < 4; ++c) EXPECT_NEAR(got.at(0, 0, c), want[c], 1e-5f) << "channel " << c;
}

// A 4x4 texture of distinct texels, for the texture instructions.
class AsmTexture : public Asm {
 protected:
  // `salt` makes a second, different texture.
  rt::Texture& texture(rt::Image& img, uint32_t salt = 0) {
    img = rt::Image(4, 4, 4);
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x) {
        img.at(x, y, 0) = float((x + salt) % 4) / 4.0f;
        img.at(x, y, 1) = float((y + 2 * salt) % 4) / 4.0f;
        img.at(x, y, 2) = float((x * 3 + y + salt) % 5) / 5.0f;
        img.at(x, y, 3) = 1.0f - float(x + y + salt) / 16.0f;
      }
    textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                                      rt::Format::A32B32G32R32F, 4, 4));
    EXPECT_EQ(textures_.back()->upload(img), "");
    return *textures_.back();
  }
};

// tex (ps_1_1), texld (ps_1_4 and ps_2_0) and texldp sample stage n through the pass's
// Texture[n] state and its MinFilter[n] = POINT: each of the 4x4 pixels reads its own texel.
TEST_P(AsmTexture, TextureInstructionsSampleThePassesStage) {
  rt::Image img;
  rt::Texture& tex = texture(img);
  const char* shaders[] = {
      "ps_1_1\n tex t0\n mov r0, t0",
      "ps_1_4\n texld r0, t0",
      "ps_2_0\n dcl t0.xy\n dcl_2d s0\n texld r0, t0, s0\n mov oC0, r0",
      // (u, v, 0, 1) projected by w = 1
      "ps_2_0\n dcl t0\n dcl_2d s0\n texldp r0, t0, s0\n mov oC0, r0",
      "ps_3_0\n dcl_texcoord0 v0.xy\n dcl_2d s0\n texld r0, v0, s0\n mov oC0, r0",
  };
  for (const char* ps : shaders) {
    auto e = effect(std::string(kQuadVS) + "texture Tex; technique T { pass P { Texture[0] = <Tex>; MinFilter[0] = POINT; "
                                           "MagFilter[0] = POINT; VertexShader = compile vs_3_0 VS(); PixelShader = asm {\n" +
                    ps + "\n}; } }");
    ASSERT_TRUE(e) << ps;
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
    rt::Image got = render(*e, 4, 4);
    EXPECT_EQ(fx9_test::compare_images(got, img, 1e-6f, 0.0f, std::string("asm_tex_") + ps[3] + ps[5] + "_" +
                                                                  fx9_test::device_name({GetParam(), 0})),
              "")
        << ps;
  }
}

// texkill discards where a texture coordinate component is negative: the pass draws only
// where u - 0.5 >= 0, the right half.
TEST_P(AsmTexture, TexkillDiscardsNegativeCoordinates) {
  auto e = effect(std::string(kQuadVS) + R"(technique T { pass P { VertexShader = compile vs_3_0 VS();
  PixelShader = asm { ps_2_0
    def c0, -0.5, 0, 0, 0
    def c1, 1, 1, 1, 1
    dcl t0
    add r0, t0, c0
    texkill r0
    mov oC0, c1
  }; } })");
  ASSERT_TRUE(e);
  rt::Image got = render(*e, 4, 1);
  for (uint32_t x = 0; x < 4; ++x) EXPECT_EQ(got.at(x, 0, 0), x >= 2 ? 1.0f : 0.0f) << x;
}

// texbem offsets stage 1's coordinates by the BumpEnvMat of stage 1 times stage 0's (du, dv):
// a constant-colour bump texture (0.25, 0) with BumpEnvMat00 = 1 moves every lookup one texel
// right.
TEST_P(AsmTexture, TexbemOffsetsTheNextStage) {
  rt::Image img;
  rt::Texture& tex = texture(img);
  rt::Image bump_img(4, 4, 4);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) bump_img.at(x, y, 0) = 0.25f;
  textures_.push_back(std::make_unique<rt::Texture>(*device_, rt::TextureType::Tex2D,
                                                    rt::Format::A32B32G32R32F, 4, 4));
  ASSERT_EQ(textures_.back()->upload(bump_img), "");
  rt::Texture& bump = *textures_.back();
  auto e = effect(std::string(kQuadVS) + R"(texture Bump; texture Tex;
technique T { pass P {
  Texture[0] = <Bump>; Texture[1] = <Tex>;
  MinFilter[1] = POINT; MagFilter[1] = POINT; AddressU[1] = CLAMP; AddressV[1] = CLAMP;
  BumpEnvMat00[1] = 1.0; BumpEnvMat11[1] = 1.0;
  VertexShader = compile vs_3_0 VS();
  PixelShader = asm { ps_1_1
    tex t0
    texbem t1, t0
    mov r0, t1
  };
} })");
  ASSERT_TRUE(e);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Bump"), &bump).ok);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
  // The quad's texture coordinate set 1 is D3D9's default (0, 0, 0, 1): every pixel reads
  // texel (0 + 0.25 * 4 = 1 texel, 0), clamped, i.e. texel (1, 0).
  rt::Image got = render(*e, 2, 2);
  for (uint32_t c = 0; c < 4; ++c) EXPECT_NEAR(got.at(1, 1, c), img.at(1, 0, c), 1e-6) << c;
}

// The ps_1_1..1_3 texture-address instructions and ps_1_4's bem, on a pre-transformed quad
// whose TEXCOORD1..3 are constant vectors: t0 is texel (x, y) of A (point sampled), and each
// instruction's D3D9 definition gives the reference below (dot products of texture coordinates
// with t0, or a lookup of B at coordinates made of t0's channels).
TEST_P(AsmTexture, TextureAddressInstructions) {
  rt::Image a, b;
  rt::Texture& ta = texture(a);
  rt::Texture& tb = texture(b, 1);
  const float tc1[4] = {0.3f, 0.2f, 0.1f, 1}, tc2[4] = {0.15f, 0.35f, 0.2f, 1}, tc3[4] = {0.25f, 0.1f, 0.4f, 1};
  std::vector<rt::VertexElement> layout = {
      {"POSITION0", 4}, {"TEXCOORD0", 2}, {"TEXCOORD1", 4}, {"TEXCOORD2", 4}, {"TEXCOORD3", 4}};
  std::vector<float> data;
  auto v = [&](float x, float y) {
    for (float f : {x - 0.5f, y - 0.5f, 0.5f, 1.0f, x / 4.0f, y / 4.0f}) data.push_back(f);
    for (const float* t : {tc1, tc2, tc3})
      for (int k = 0; k < 4; ++k) data.push_back(t[k]);
  };
  v(0, 0), v(4, 0), v(0, 4), v(4, 0), v(4, 4), v(0, 4);
  using V4 = std::array<float, 4>;
  // B's texels a point sample at (u, w) may return: both neighbours where a coordinate lies
  // within float round-off of a texel edge.
  auto lookups = [&](float u, float w) {
    std::vector<V4> out;
    for (float du : {-1e-4f, 1e-4f})
      for (float dw : {-1e-4f, 1e-4f}) {
        uint32_t x = uint32_t(std::min(3, std::max(0, int(std::floor((u + du) * 4)))));
        uint32_t y = uint32_t(std::min(3, std::max(0, int(std::floor((w + dw) * 4)))));
        out.push_back({b.at(x, y, 0), b.at(x, y, 1), b.at(x, y, 2), b.at(x, y, 3)});
      }
    return out;
  };
  auto dot3 = [](const float* t, const float* c) { return t[0] * c[0] + t[1] * c[1] + t[2] * c[2]; };
  struct Case {
    const char* name;
    const char* ps;
    std::function<std::vector<V4>(const float* t0)> want;  // any of these
  };
  const Case cases[] = {
      {"texdp3", "ps_1_2\n tex t0\n texdp3 t1, t0\n mov r0, t1",
       [&](const float* t0) { float d = dot3(tc1, t0); return std::vector<V4>{{d, d, d, d}}; }},
      {"texm3x2tex", "ps_1_1\n tex t0\n texm3x2pad t1, t0\n texm3x2tex t2, t0\n mov r0, t2",
       [&](const float* t0) { return lookups(dot3(tc1, t0), dot3(tc2, t0)); }},
      {"texm3x3", "ps_1_2\n tex t0\n texm3x3pad t1, t0\n texm3x3pad t2, t0\n texm3x3 t3, t0\n mov r0, t3",
       [&](const float* t0) { return std::vector<V4>{{dot3(tc1, t0), dot3(tc2, t0), dot3(tc3, t0), 1.0f}}; }},
      {"texreg2ar", "ps_1_1\n tex t0\n texreg2ar t1, t0\n mov r0, t1",
       [&](const float* t0) { return lookups(t0[3], t0[0]); }},
      {"texreg2gb", "ps_1_1\n tex t0\n texreg2gb t1, t0\n mov r0, t1",
       [&](const float* t0) { return lookups(t0[1], t0[2]); }},
      // ps_1_4's texld r0 reads stage 0; bem r1.xy = r0.xy + BumpEnvMat[1] * r0.xy with
      // M = ((0.5, 0), (0, 0.25)) (the matrix of the destination's stage); z, w from c0.
      {"bem", "ps_1_4\n def c0, 0, 0, 0.5, 1\n texld r0, t0\n mov r1, c0\n bem r1.xy, r0, r0\n mov r0, r1",
       [&](const float* t0) { return std::vector<V4>{{t0[0] * 1.5f, t0[1] * 1.25f, 0.5f, 1.0f}}; }},
  };
  for (const Case& k : cases) {
    auto e = effect(std::string("texture A; texture B; technique T { pass P { Texture[0] = <A>; Texture[1] = <B>; "
                                "Texture[2] = <B>; Texture[3] = <B>; BumpEnvMat00[1] = 0.5; BumpEnvMat11[1] = 0.25; "
                                "MinFilter[0] = POINT; MagFilter[0] = POINT; MinFilter[1] = POINT; MagFilter[1] = POINT; "
                                "MinFilter[2] = POINT; MagFilter[2] = POINT; AddressU[1] = CLAMP; AddressV[1] = CLAMP; "
                                "AddressU[2] = CLAMP; AddressV[2] = CLAMP; PixelShader = asm {\n") +
                    k.ps + "\n}; } }");
    ASSERT_TRUE(e) << k.name;
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "A"), &ta).ok);
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "B"), &tb).ok);
    rt::Image got = render_primitive(*e, layout, data, 4, 4);
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x) {
        float t0[4] = {a.at(x, y, 0), a.at(x, y, 1), a.at(x, y, 2), a.at(x, y, 3)};
        bool matched = false;
        std::string seen;
        for (const V4& w : k.want(t0)) {
          bool all = true;
          for (uint32_t c = 0; c < 4; ++c) all = all && std::fabs(got.at(x, y, c) - w[c]) <= 1e-5f;
          matched = matched || all;
          seen += " (" + std::to_string(w[0]) + ", " + std::to_string(w[1]) + ", " + std::to_string(w[2]) + ", " +
                  std::to_string(w[3]) + ")";
        }
        EXPECT_TRUE(matched) << k.name << " texel " << x << "," << y << ": got (" << got.at(x, y, 0) << ", "
                             << got.at(x, y, 1) << ", " << got.at(x, y, 2) << ", " << got.at(x, y, 3)
                             << "), expected one of" << seen;
      }
  }
}

// The same effect written in D3D9 assembly and in HLSL: a transform by VertexShaderConstant4
// (a non-symmetric matrix, so the register layout matters), a texture modulated by a tint.
TEST_P(AsmTexture, AssemblyAndHlslRenderTheSamePixels) {
  rt::Image img;
  rt::Texture& tex = texture(img);
  const std::string params = R"(
float4x4 Transform = { 0.8, 0.1, 0, 0,   -0.2, 0.9, 0, 0,   0, 0, 1, 0,   0.05, -0.1, 0, 1 };
float4 Tint = { 1.0, 0.75, 0.5, 1.0 };
texture Tex;
sampler S = sampler_state { Texture = <Tex>; MinFilter = LINEAR; MagFilter = LINEAR; AddressU = CLAMP; AddressV = CLAMP; };
)";
  auto hlsl = effect(params + R"(
struct V { float4 pos : POSITION; float2 uv : TEXCOORD0; float4 tint : COLOR0; };
V VS(float4 p : POSITION, float2 uv : TEXCOORD0) { V o; o.pos = mul(p, Transform); o.uv = uv; o.tint = Tint; return o; }
float4 PS(float2 uv : TEXCOORD0, float4 tint : COLOR0) : COLOR { return tex2D(S, uv) * tint; }
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } })");
  auto asm_fx = effect(params + R"(
VertexShader AsmVS = asm {
  vs_1_1
  dcl_position v0
  dcl_texcoord0 v1
  m4x4 oPos, v0, c0     // rows: the matrix's columns (column_major registers)
  mov oT0, v1
  mov oD0, c4
};
PixelShader AsmPS = asm {
  ps_1_1
  tex t0
  mul r0, t0, v0
};
technique T { pass P {
  VertexShaderConstant4[0] = <Transform>;
  VertexShaderConstant1[4] = <Tint>;
  Sampler[0] = (S);
  VertexShader = (AsmVS);
  PixelShader = (AsmPS);
} })");
  ASSERT_TRUE(hlsl && asm_fx);
  for (rt::Effect* e : {hlsl.get(), asm_fx.get()})
    ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "Tex"), &tex).ok);
  rt::Image want = render(*hlsl, 16, 16), got = render(*asm_fx, 16, 16);
  // Same rasterisation and sampling; the ps_1_1 result clamp is a no-op for these values.
  EXPECT_EQ(fx9_test::compare_images(got, want, 1e-5f, 0.0f, "asm_vs_hlsl_" + fx9_test::device_name({GetParam(), 0})),
            "");
  // And the picture is not empty: the tinted texture covers most of the target.
  double sum = 0;
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 16; ++x) sum += got.at(x, y, 0);
  EXPECT_GT(sum, 16.0);
}

INSTANTIATE_TEST_SUITE_P(Devices, Asm, ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);
INSTANTIATE_TEST_SUITE_P(Devices, AsmTexture,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
