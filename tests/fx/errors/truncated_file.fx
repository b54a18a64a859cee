#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique T
{
    pass P
    {
        PixelShader = compile ps_2_0 PS();
// expected-error@+1 {{expected '}' to close the pass, found end of file}}
