uniform sampler2D UniformSampler;
const float Gain = 2.0;
extern float Bias;
float lighten(float a, float b = 0.5) { return a + b; }
struct Skin { float4 pos : POSITION; int4 idx : BLENDINDICES; float4 w : BLENDWEIGHT; };
float4x3 Bones[20];
float4 VS(Skin s) : POSITION
{
    float3 p = 0;
    for (int i = 0; i < 4; i++) p += mul(s.pos, Bones[s.idx[i]]) * s.w[i];
    return float4(p, 1);
}
void PS(in float2 uv : TEXCOORD0, in float face : VFACE, out float4 oColor : COLOR0, out float oDepth : DEPTH)
{
    struct Local { float a; } l;
    l.a = lighten(uv.x);
    oColor = tex2D(UniformSampler, uv) * Gain + Bias + l.a * face;
    oDepth = 0.5;
};
technique VertexOnly { pass { VertexShader = compile vs_3_0 VS(); } };
technique Both { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } };
