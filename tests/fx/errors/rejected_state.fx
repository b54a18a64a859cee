#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        PointSpriteEnable = TRUE; // expected-error {{state 'PointSpriteEnable' is not supported: point sprites are not emulated}}
        Wrap0 = 0;
        PixelShader = compile ps_3_0 PS();
    }
}
