#include "common.fxh"
float4 PS(float2 uv : TEXCOORD0) : SV_Target { return tex2D(s, uv); }
BlendState Additive
{
    BlendEnable[0] = TRUE;
    SrcBlnd = ONE; // expected-error {{unknown BlendState field 'SrcBlnd'}}
    DestBlend = ONE;
    BlendOp = PLUS; // expected-error {{invalid value 'PLUS' for BlendState field 'BlendOp' (expected ADD, SUBTRACT, REV_SUBTRACT, MIN, MAX)}}
};
technique10 T
{
    pass P
    {
        SetBlendState(Additive, float4(0, 0, 0, 0), 0xFFFFFFFF);
        SetVertexShader(CompileShader(vs_4_0, VS()));
        SetPixelShader(CompileShader(ps_4_0, PS()));
    }
}
