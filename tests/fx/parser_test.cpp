#include <gtest/gtest.h>

#include "fx/ast.h"
#include "fx/preprocessor.h"

namespace {

struct Parsed {
  fx::SourceManager sources;
  fx::Diagnostics diags;
  std::unique_ptr<fx::Effect> fx;
};

std::unique_ptr<Parsed> parse(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  uint32_t id = p->sources.add("t.fx", text);
  p->fx = fx::parse(fx::preprocess(p->sources, id, {}, p->diags), p->diags);
  return p;
}

TEST(Parser, ParametersOfEveryClass) {
  auto p = parse(R"(
    float f : SEMANTIC <string UIName = "F"; float UIMin = -1.5;> = 0.5;
    uniform row_major float4x4 M : WORLD;
    static const float w[3] = {0.25, 0.5, 0.25};
    shared extern int counts[2][3];
    bool enabled = true;
    string note = "hello " "world";
    texture2D t2; texture3D t3; textureCUBE tc; texture t;
    float4 c : register(c4);
    struct S { float a; float2 b[2] : TEXCOORD0; };
    S s;
    half3 h;
    matrix<float, 3, 4> m34;
  )");
  ASSERT_FALSE(p->diags.has_errors()) << p->diags.format(&p->sources);
  const fx::Effect& e = *p->fx;
  const fx::Variable* f = e.find_variable("f");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->semantic, "SEMANTIC");
  ASSERT_EQ(f->annotations.size(), 2u);
  EXPECT_EQ(f->annotations[0].value->text, "F");
  EXPECT_EQ(fx::expr_to_hlsl(*f->annotations[1].value), "-1.5");
  EXPECT_EQ(fx::expr_to_hlsl(*f->initializer), "0.5");
  const fx::Variable* M = e.find_variable("M");
  EXPECT_TRUE(M->type.is_matrix);
  EXPECT_EQ(M->type.rows, 4u);
  EXPECT_EQ(M->modifiers, std::vector<std::string>{"row_major"});
  EXPECT_TRUE(e.find_variable("w")->is_static());
  EXPECT_EQ(e.find_variable("counts")->array_dims, (std::vector<uint32_t>{2, 3}));
  EXPECT_EQ(e.find_variable("note")->initializer->text, "hello world");
  EXPECT_EQ(e.find_variable("t3")->type.dim, fx::TextureDim::Tex3D);
  EXPECT_EQ(e.find_variable("tc")->type.dim, fx::TextureDim::Cube);
  EXPECT_EQ(e.find_variable("c")->register_binding, "c4");
  EXPECT_EQ(e.find_variable("s")->type.base, fx::BaseType::Struct);
  EXPECT_EQ(e.find_variable("h")->type.base, fx::BaseType::Half);
  EXPECT_EQ(e.find_variable("m34")->type.rows, 3u);
  EXPECT_EQ(e.find_variable("m34")->type.cols, 4u);
  ASSERT_TRUE(e.find_struct("S"));
  EXPECT_EQ(e.find_struct("S")->members[1].semantic, "TEXCOORD0");
}

TEST(Parser, SamplerStatesAllSpellings) {
  auto p = parse(R"(
    texture t;
    sampler s = sampler_state {
      Texture = <t>; MinFilter = LINEAR; AddressU = BORDER; BorderColor = 0xff00ff00;
      MaxAnisotropy = 4; MipMapLodBias = -0.5; SRGBTexture = TRUE;
    };
    sampler2D s2 = sampler_state { Texture = (t); BorderColor = float4(1, 0, 0, 1); };
  )");
  ASSERT_FALSE(p->diags.has_errors()) << p->diags.format(&p->sources);
  const auto& states = p->fx->find_variable("s")->initializer->states;
  ASSERT_EQ(states.size(), 7u);
  EXPECT_EQ(states[0].value->kind, fx::Expr::Kind::TextureRef);
  EXPECT_EQ(fx::expr_to_hlsl(*states[3].value), "0xff00ff00");
  const auto& s2 = p->fx->find_variable("s2")->initializer->states;
  EXPECT_EQ(s2[0].value->kind, fx::Expr::Kind::Name);
  EXPECT_EQ(s2[1].value->kind, fx::Expr::Kind::Call);
}

TEST(Parser, TechniquesPassesAndStateValues) {
  auto p = parse(R"(
    float4 PS(uniform float a, uniform float b) : COLOR { return a + b; }
    VertexShader vsa[2] = { compile vs_2_0 VS(1), compile vs_2_0 VS(2) };
    int NumBones = 2;
    technique T < string Group = "g"; > {
      pass { ColorWriteEnable = RED | GREEN; ColorWriteEnable1 = 0; AddressU[0] = WRAP;
             Sampler[1] = (s); VertexShader = (vsa[NumBones - 1]); PixelShader = compile ps_2_0 PS(0.5, 1 + 2); }
      pass P1 { VertexShader = NULL; }
    }
    technique { pass {} }
    technique10 T10 { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetPixelShader(NULL); } }
  )");
  ASSERT_FALSE(p->diags.has_errors()) << p->diags.format(&p->sources);
  const fx::Effect& e = *p->fx;
  ASSERT_EQ(e.techniques.size(), 3u);
  const fx::Technique& t = e.techniques[0];
  EXPECT_EQ(t.annotations[0].name, "Group");
  ASSERT_EQ(t.passes.size(), 2u);
  EXPECT_TRUE(t.passes[0].name.empty());
  const auto& s = t.passes[0].states;
  EXPECT_EQ(fx::expr_to_hlsl(*s[0].value), "(RED | GREEN)");
  EXPECT_EQ(s[1].name, "ColorWriteEnable1");
  EXPECT_EQ(fx::expr_to_hlsl(*s[2].index), "0");
  EXPECT_EQ(fx::expr_to_hlsl(*s[4].value), "vsa[(NumBones - 1)]");
  EXPECT_EQ(s[5].value->kind, fx::Expr::Kind::Compile);
  EXPECT_EQ(s[5].value->text, "ps_2_0");
  EXPECT_EQ(s[5].value->name, "PS");
  EXPECT_EQ(s[5].value->children.size(), 2u);
  EXPECT_EQ(t.passes[1].states[0].value->kind, fx::Expr::Kind::Null);
  EXPECT_TRUE(e.techniques[1].name.empty());
  const auto& d10 = e.techniques[2].passes[0].states;
  EXPECT_EQ(d10[0].name, "VertexShader");
  EXPECT_EQ(d10[0].value->text, "vs_4_0");
  EXPECT_EQ(d10[1].value->kind, fx::Expr::Kind::Null);
  EXPECT_EQ(e.find_variable("vsa")->initializer->children.size(), 2u);
}

TEST(Parser, FunctionsRecordParametersAndReferences) {
  auto p = parse(R"(
    float helper(float x);
    [unroll] float4 PS(in float2 uv : TEXCOORD0, uniform sampler2D s, out float d : DEPTH,
                       uniform float k = 2) : COLOR0 { d = 0; return tex2D(s, uv) * helper(k); }
  )");
  ASSERT_FALSE(p->diags.has_errors()) << p->diags.format(&p->sources);
  auto fns = p->fx->find_functions("PS");
  ASSERT_EQ(fns.size(), 1u);
  const fx::Function& f = *fns[0];
  EXPECT_EQ(f.return_semantic, "COLOR0");
  ASSERT_EQ(f.params.size(), 4u);
  EXPECT_TRUE(f.params[1].is_uniform());
  EXPECT_TRUE(f.params[2].is_out());
  EXPECT_TRUE(f.params[3].has_default);
  EXPECT_EQ(f.uniform_param_count(), 2u);
  EXPECT_NE(std::find(f.referenced.begin(), f.referenced.end(), "helper"), f.referenced.end());
  EXPECT_FALSE(p->fx->find_functions("helper")[0]->is_definition);
}

TEST(Parser, RecoversAfterAnErrorAndReportsTheNext) {
  auto p = parse("flaot a;\nfloat b;\ntechnique T { pass P { CullMode = ; } }\nfloat4 c;");
  ASSERT_EQ(p->diags.error_count(), 2u) << p->diags.format(&p->sources);
  EXPECT_EQ(p->diags.list()[0].loc.line, 1u);
  EXPECT_NE(p->diags.list()[0].message.find("unknown type 'flaot'"), std::string::npos);
  EXPECT_EQ(p->diags.list()[1].loc.line, 3u);
  EXPECT_TRUE(p->fx->find_variable("b"));
  EXPECT_TRUE(p->fx->find_variable("c"));
}

TEST(Parser, DumpIsStable) {
  auto p = parse("float a <int x = 1;> = 2;\ntechnique T { pass P { ZEnable = FALSE; } }");
  EXPECT_EQ(fx::dump_ast(*p->fx),
            "effect\n  variable float a = 2\n    annotation int x = 1\n  technique T\n    pass P\n"
            "      state ZEnable = FALSE\n");
}

}  // namespace
