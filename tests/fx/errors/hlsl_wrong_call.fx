#include "common.fxh"
float scale(float x, float y) { return x * y; }
float4 PS(float2 uv : TEXCOORD0) : COLOR
{
    return tex2D(s, uv) * scale(uv.x); // expected-error {{no matching overloaded function found}}
}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
