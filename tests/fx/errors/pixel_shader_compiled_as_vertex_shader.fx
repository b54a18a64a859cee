#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        VertexShader = compile vs_2_0 PS(); // expected-error {{'PS' writes no POSITION, so it cannot be compiled as a vertex shader}}
        PixelShader = compile ps_2_0 PS();
    }
}
