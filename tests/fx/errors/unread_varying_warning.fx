#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0, float4 extra : TEXCOORD5) : COLOR // expected-warning {{reads TEXCOORD5, which the vertex shader does not write}}
{
    return tex2D(s, uv) + extra + missing; // expected-error {{'missing': unknown variable}}
}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
