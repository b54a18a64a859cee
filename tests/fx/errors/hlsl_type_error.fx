#include "common.fxh"
struct Pair { float a; float b; };
float4 PS(float2 uv : TEXCOORD0) : COLOR
{
    Pair p;
    p.a = 1; p.b = 2;
    float4 c = p; // expected-error {{cannot convert}}
    return c;
}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
