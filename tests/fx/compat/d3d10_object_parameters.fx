// D3D10-style texture and sampler objects handed to functions, as D3D10/11-era effects write
// helpers: a sampling helper taking (Texture2D, SamplerState), a helper calling another with
// its own object parameters, and an entry point whose uniform object parameters are bound by
// the compile arguments.
float4x4 WorldViewProj;
Texture2D DiffuseMap;
Texture2D DetailMap;
SamplerState LinearWrap { Filter = MIN_MAG_MIP_LINEAR; AddressU = Wrap; AddressV = Wrap; };
SamplerState PointClamp { Filter = MIN_MAG_MIP_POINT; AddressU = Clamp; AddressV = Clamp; };

struct VSOut { float4 Pos : SV_Position; float2 UV : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.Pos = mul(p, WorldViewProj); o.UV = uv; return o; }

float4 SampleTinted(Texture2D tex, SamplerState smp, float2 uv, float4 tint)
{
    return tex.Sample(smp, uv) * tint;
}

float4 Layered(Texture2D baseTex, Texture2D detailTex, SamplerState smp, float2 uv)
{
    return SampleTinted(baseTex, smp, uv, 1) * SampleTinted(detailTex, smp, uv * 8, float4(2, 2, 2, 1));
}

float4 PS(VSOut input, uniform Texture2D map, uniform SamplerState how) : SV_Target
{
    return Layered(map, DetailMap, how, input.UV) + SampleTinted(map, PointClamp, input.UV, 0.1);
}

technique Layers
{
    pass P0
    {
        VertexShader = compile vs_3_0 VS();
        PixelShader = compile ps_3_0 PS(DiffuseMap, LinearWrap);
    }
}
