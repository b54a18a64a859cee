#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        ZEnable = "yes"; // expected-error {{state 'ZEnable' expects a value of type enum}}
        PixelShader = compile ps_3_0 PS();
    }
}
