#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        AddressU[16] = WRAP; // expected-error {{index 16 of state 'AddressU' is out of range 0..15}}
        PixelShader = compile ps_3_0 PS();
    }
}
