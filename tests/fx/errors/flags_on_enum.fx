#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        CullMode = CW | CCW; // expected-error {{takes one value; '|' combines flags only}}
        PixelShader = compile ps_3_0 PS();
    }
}
