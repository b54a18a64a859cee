#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : SV_Target { return tex2D(s, uv); }
RasterizerState NoCull { CullMode = NONE; };
technique10 T
{
    pass P
    {
        SetBlendState(NoCull, float4(0, 0, 0, 0), 0xFFFFFFFF); // expected-error {{'NoCull' is a RasterizerState, not a BlendState}}
        SetDepthStencilState(NoDepth, 0); // expected-error {{unknown DepthStencilState 'NoDepth'}}
        SetVertexShader(CompileShader(vs_4_0, VS()));
        SetPixelShader(CompileShader(ps_4_0, PS()));
    }
}
