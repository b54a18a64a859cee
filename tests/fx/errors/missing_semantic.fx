#include "common.fxh"
float4 PS(float2 uv) : COLOR { return tex2D(s, uv); } // expected-error {{parameter 'uv' in the interface of 'PS' has no semantic}}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
