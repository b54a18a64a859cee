#include "no_such_file.fxh" // expected-error {{cannot open include file 'no_such_file.fxh'}}
float4 PS(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0, 1); }
