#include "common.fxh"
#include "error_in_include.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return helper(tex2D(s, uv)); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
