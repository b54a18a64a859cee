#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } } // expected-warning {{technique 'T' is defined twice: both are kept, and its name finds the first}}
