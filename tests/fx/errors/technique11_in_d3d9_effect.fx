#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }
technique11 T // expected-error {{'technique11' belongs to Direct3D 11 effects (fx_5_0); a Direct3D 9 effect uses 'technique'}}
{
    pass P { SetPixelShader(CompileShader(ps_4_0, PS())); }
}
