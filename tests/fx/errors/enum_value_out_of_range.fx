#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        ZFunc = 12; // expected-error {{value 12 is not valid for state 'ZFunc'}}
        PixelShader = compile ps_3_0 PS();
    }
}
