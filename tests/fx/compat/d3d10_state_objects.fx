// A technique10 effect in the D3D10 SDK and course-material style: rasterizer, blend and
// depth-stencil objects set in the pass, next to a D3D9 technique of the same effect.
float4x4 gWorldViewProj : WorldViewProjection;
Texture2D gDiffuseMap : DiffuseMap;

SamplerState samLinear
{
    Filter = MIN_MAG_MIP_LINEAR;
    AddressU = Wrap;
    AddressV = Wrap;
};

RasterizerState gRasterizerState
{
    CullMode = none;
    FrontCounterClockwise = false;
    FillMode = SOLID;
    DepthBias = 16;
    SlopeScaledDepthBias = 1.5;
};

BlendState gBlendState
{
    BlendEnable[0] = true;
    SrcBlend = src_alpha;
    DestBlend = inv_src_alpha;
    BlendOp = add;
    SrcBlendAlpha = zero;
    DestBlendAlpha = zero;
    BlendOpAlpha = add;
    RenderTargetWriteMask[0] = 0x0F;
};

DepthStencilState gDepthStencilState
{
    DepthEnable = true;
    DepthWriteMask = zero;
    DepthFunc = less_equal;
    StencilEnable = false;
    StencilReadMask = 0x0F;
    StencilWriteMask = 0x0F;
    FrontFaceStencilFunc = always;
    BackFaceStencilFunc = always;
    FrontFaceStencilDepthFail = keep;
    BackFaceStencilDepthFail = keep;
    FrontFaceStencilPass = keep;
    BackFaceStencilPass = keep;
    FrontFaceStencilFail = keep;
    BackFaceStencilFail = keep;
};

struct VS_INPUT { float3 Position : POSITION; float2 UV : TEXCOORD; };
struct VS_OUTPUT { float4 Position : SV_POSITION; float2 UV : TEXCOORD0; };

VS_OUTPUT VS(VS_INPUT input)
{
    VS_OUTPUT output = (VS_OUTPUT)0;
    output.Position = mul(float4(input.Position, 1.f), gWorldViewProj);
    output.UV = input.UV;
    return output;
}

float4 PS(VS_OUTPUT input) : SV_TARGET
{
    return gDiffuseMap.Sample(samLinear, input.UV);
}

technique10 DefaultTechnique
{
    pass P0
    {
        SetRasterizerState(gRasterizerState);
        SetDepthStencilState(gDepthStencilState, 0);
        SetBlendState(gBlendState, float4(0.0f, 0.0f, 0.0f, 0.0f), 0xFFFFFFFF);
        SetVertexShader(CompileShader(vs_4_0, VS()));
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, PS()));
    }
    pass Defaults
    {
        SetRasterizerState(NULL);
        SetBlendState(NULL, float4(1, 1, 1, 1), 0xFFFFFFFF);
        SetDepthStencilState(NULL, 0);
        SetVertexShader(CompileShader(vs_4_0, VS()));
        SetPixelShader(CompileShader(ps_4_0, PS()));
    }
}

technique D3D9
{
    pass P0
    {
        VertexShader = compile vs_2_0 VS();
        PixelShader = compile ps_2_0 PS();
    }
}
