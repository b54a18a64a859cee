#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        VertexShader = compile ps_3_0 VS(); // expected-error {{profile 'ps_3_0' compiles a pixel shader, but this state takes a vertex shader}}
        PixelShader = compile ps_3_0 PS();
    }
}
