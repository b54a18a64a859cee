#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        CulMode = NONE; // expected-error {{unknown state 'CulMode'; did you mean 'CullMode'?}}
        PixelShader = compile ps_3_0 PS();
    }
}
