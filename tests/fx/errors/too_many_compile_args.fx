#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0, uniform float k) : COLOR { return tex2D(s, uv) * k; }
technique T
{
    pass P
    {
        PixelShader = compile ps_3_0 PS(1.0, 2.0); // expected-error {{'PS' takes 1 uniform argument, but compile passes 2}}
    }
}
