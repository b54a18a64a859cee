#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR
{
    return noise(uv); // expected-error {{noise() is not supported}}
}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
