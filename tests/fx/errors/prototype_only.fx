#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR;
technique T
{
    pass P
    {
        PixelShader = compile ps_3_0 PS(); // expected-error {{function 'PS' is declared but never defined}}
    }
}
