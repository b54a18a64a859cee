#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0, uniform float a, uniform float b, uniform float c = 1) : COLOR
{
    return tex2D(s, uv) * a * b * c;
}
technique T
{
    pass P
    {
        PixelShader = compile ps_3_0 PS(1.0); // expected-error {{'PS' takes 2 to 3 uniform arguments, but compile passes 1}}
    }
}
