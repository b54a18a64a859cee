#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        SrcBlend = SOURCEALPHA; // expected-error {{unknown value 'SOURCEALPHA' for state 'SrcBlend'}}
        PixelShader = compile ps_3_0 PS();
    }
}
