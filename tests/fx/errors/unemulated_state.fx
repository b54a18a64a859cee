#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        PointSpriteEnable = TRUE; // expected-warning {{state 'PointSpriteEnable' is not emulated and is ignored: point sprites are not emulated}}
        Wrap0 = 0;
        PixelShader = compile ps_3_0 PS();
    }
}
