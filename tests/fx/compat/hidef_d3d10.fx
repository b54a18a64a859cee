Texture2D DiffuseTexture : register(t0);
SamplerState DiffuseSampler : register(s0)
{
    Filter = MIN_MAG_MIP_LINEAR;
    AddressU = Wrap;
    AddressV = Clamp;
    MipLODBias = 0.0f;
};
TextureCube EnvMap;
SamplerState EnvSampler { Filter = ANISOTROPIC; MaxAnisotropy = 8; AddressU = Clamp; AddressV = Clamp; AddressW = Clamp; };
float4x4 World;
float4x4 ViewProjection;
float3 EyePosition;

struct VSIn { float4 Position : SV_Position; float3 Normal : NORMAL; float2 UV : TEXCOORD0; };
struct VSOut { float4 Position : SV_Position; float3 Normal : TEXCOORD1; float2 UV : TEXCOORD0; float3 WorldPos : TEXCOORD2; };

VSOut VS(VSIn input)
{
    VSOut o;
    float4 wp = mul(input.Position, World);
    o.WorldPos = wp.xyz;
    o.Position = mul(wp, ViewProjection);
    o.Normal = mul(input.Normal, (float3x3)World);
    o.UV = input.UV;
    return o;
}
float4 PS(VSOut input) : SV_Target
{
    float4 albedo = DiffuseTexture.Sample(DiffuseSampler, input.UV);
    float3 r = reflect(normalize(input.WorldPos - EyePosition), normalize(input.Normal));
    float4 env = EnvMap.SampleLevel(EnvSampler, r, 0);
    float w, h;
    DiffuseTexture.GetDimensions(w, h);
    float4 g = DiffuseTexture.SampleGrad(DiffuseSampler, input.UV, float2(1.0 / w, 0), float2(0, 1.0 / h));
    float4 b = DiffuseTexture.SampleBias(DiffuseSampler, input.UV, 1.0);
    return lerp(albedo, env, 0.25) + 0.01 * (g + b);
}
technique HiDef
{
    pass P0
    {
        VertexShader = compile vs_4_0_level_9_3 VS();
        PixelShader = compile ps_4_0_level_9_3 PS();
    }
}
