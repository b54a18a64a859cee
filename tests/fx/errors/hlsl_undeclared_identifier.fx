#include "common.fxh"
float brightness = 1.0;
float4 PS(float2 uv : TEXCOORD0) : COLOR
{
    float4 c = tex2D(s, uv);
    return c * brightnes; // expected-error {{'brightnes': unknown variable}}
}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
