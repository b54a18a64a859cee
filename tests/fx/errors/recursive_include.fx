#include "recursive_include.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0, 1); }
