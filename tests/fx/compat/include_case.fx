#include "inc\common.fxh"
texture t; sampler s = sampler_state { Texture = <t>; };
float4 PS(float2 uv : TEXCOORD0) : COLOR { return apply_tint(tex2D(s, uv)); }
technique T { pass P { PixelShader = compile ps_2_0 PS(); } }
