#include "common.fxh"
float4 PS(float2 uv : TEXCOORD99999999999999999999) : COLOR { return tex2D(s, uv); } // expected-error {{semantic 'TEXCOORD99999999999999999999' has an index past 31}}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
