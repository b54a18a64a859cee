#include "common.fxh"
float2 VSnoPos(float2 uv : TEXCOORD0) : TEXCOORD0 { return uv; }
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T { pass P { VertexShader = compile vs_3_0 VSnoPos(); PixelShader = compile ps_3_0 PS(); } } // expected-error {{'VSnoPos' writes no POSITION, so it cannot be compiled as a vertex shader}}
