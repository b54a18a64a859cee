#define QUALITY 2
#define CONCAT(a, b) a##b
#define STR(x) #x
#define SAMPLE(s, uv) tex2D(s, uv)
#define LONG_MACRO(x) \
    ((x) * 2.0 + \
     1.0)
#if defined(QUALITY) && QUALITY > 1
  #define TAPS 8
#elif QUALITY == 1
  #define TAPS 4
#else
  #define TAPS 1
#endif
#ifndef TAPS
#error TAPS missing
#endif
#pragma pack_matrix(row_major)
#pragma warning(disable : 3571)
float4x4 CONCAT(World, ViewProj);
row_major float4x4 RowMat;
column_major float3x3 ColMat;
texture tex < string name = STR(tex.dds); >;
sampler s = sampler_state { Texture = <tex>; };
float offsets[TAPS];
float4 PS(float2 uv : texcoord0, float2 vpos : VPOS, float face : VFACE) : color0
{
    float4 c = 0;
    [unroll] for (int i = 0; i < TAPS; i++) c += SAMPLE(s, uv + offsets[i]);
    clip(c.a - 0.01);
    if (face < 0) discard;
    c.rg += ddx(uv) + ddy(uv) + vpos * 0.001;
    return c / TAPS * LONG_MACRO(1.0) + mul(float4(uv, 0, 1), RowMat).x + mul(float3(uv, 1), ColMat).x;
}
float4 VS(float4 p : position, out float2 uv : TEXCOORD0) : POSITION { uv = p.xy; return mul(p, WorldViewProj); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
