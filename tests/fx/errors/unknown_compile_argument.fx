#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0, uniform float k) : COLOR { return tex2D(s, uv) * k; }
technique T
{
    pass P
    {
        PixelShader = compile ps_3_0 PS(brightnes); // expected-error {{unknown name 'brightnes' in a compile argument}}
    }
}
