// glslang 12 dereferences null on a post-increment of an intrinsic call inside a sum (found by
// the fuzzer). fx9 compiles in a child process, so the crash becomes this error.
#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR
{
    return 2 * tex2D(s, uv) ++ + 1;
}
technique T
{
    pass P
    {
        VertexShader = compile vs_3_0 VS();
        PixelShader = compile ps_3_0 PS(); // expected-error {{the HLSL compiler (glslang) crashed on this shader}}
    }
}
