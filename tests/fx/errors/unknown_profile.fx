#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        PixelShader = compile ps_3_1 PS(); // expected-error {{unknown shader profile 'ps_3_1'}}
    }
}
