#include "COMMON.FXH" // expected-warning {{'COMMON.FXH' is 'common.fxh' on disk (names differ in case; Windows ignores that, other systems do not)}}
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
