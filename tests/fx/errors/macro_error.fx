#include "common.fxh"
#define SCALE(c) ((c) * missing_factor)
float4 PS(float2 uv : TEXCOORD0) : COLOR
{
    return SCALE(tex2D(s, uv)); // expected-error {{'missing_factor': unknown variable}}
}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
