// The D3D9 effect surface in one file: parameter classes and modifiers, annotations of every
// type, sampler states of every kind, render states with flags and indices, shader arrays
// selected by parameters, passes without a vertex shader, D3D10 spellings.
#include "features.fxh"
#pragma pack_matrix(column_major)

float4x4 WorldViewProj : WORLDVIEWPROJECTION <string UIWidget = "None";>;
row_major float4x3 Bones[4] : register(c20);
float3 LightDir <string UIName = "Light"; float3 UIDefault = {0, 0, 1};> = {0.0, 0.7071, 0.7071};
int NumBones <int UIMin = 1; int UIMax = 4;> = 2;
bool UseTint = true;
float4 Tint : COLOR = float4(1.0, 0.5, 0.25, 1.0);
static const float kOffsets[3] = {-1.0, 0.0, 1.0};
const float Exposure = 1.5;
string Description = "fx9 feature coverage";
shared float SharedTime : TIME;
float4 Accumulator;

texture2D diffuseMap <string ResourceName = "diffuse.png";>;
textureCUBE envMap;
texture3D volumeMap;
texture1D rampMap;

sampler2D diffuseSampler = sampler_state
{
    Texture = (diffuseMap);
    MinFilter = ANISOTROPIC; MagFilter = LINEAR; MipFilter = LINEAR;
    MaxAnisotropy = 8; MipMapLodBias = -0.5; MaxMipLevel = 1;
    AddressU = MIRROR; AddressV = MIRRORONCE;
    SRGBTexture = TRUE;
};
samplerCUBE envSampler = sampler_state { Texture = <envMap>; AddressU = CLAMP; AddressV = CLAMP; AddressW = CLAMP; };
sampler volumeSampler = sampler_state { Texture = <volumeMap>; AddressW = BORDER; BorderColor = float4(0, 0, 0, 1); };
sampler1D rampSampler = sampler_state { Texture = <rampMap>; BorderColor = 0xff808080; AddressU = BORDER; };

struct SkinIn { float4 pos : POSITION; float4 weights : BLENDWEIGHT; float4 indices : BLENDINDICES; float3 normal : NORMAL; float2 uv : TEXCOORD0; };
struct SkinOut { float4 pos : POSITION; float2 uv : TEXCOORD0; float3 normal : TEXCOORD1; float4 tint : COLOR0; };

SkinOut vsSkin(SkinIn i, uniform int bones)
{
    SkinOut o;
    float3 p = 0;
    for (int b = 0; b < bones; b++)
        p += mul(i.pos, Bones[(int)i.indices[b]]) * i.weights[b];
    o.pos = mul(float4(p, 1), WorldViewProj);
    o.uv = i.uv;
    o.normal = i.normal;
    o.tint = UseTint ? Tint : float4(1, 1, 1, 1);
    return o;
}

VertexShader skinning[4] = { compile vs_2_0 vsSkin(1), compile vs_2_0 vsSkin(2),
                             compile vs_3_0 vsSkin(3), compile vs_3_0 vsSkin(4) };

QuadOut vsQuad(float4 pos : POSITION, float2 uv : TEXCOORD0)
{
    QuadOut o;
    o.pos = pos;
    o.uv = uv;
    return o;
}

float4 psLit(SkinOut i, uniform float exposure) : COLOR0
{
    float diffuse = saturate(dot(normalize(i.normal), LightDir));
    float3 env = texCUBE(envSampler, i.normal).rgb;
    float3 ramp = tex1D(rampSampler, diffuse).rgb;
    float4 albedo = tex2D(diffuseSampler, i.uv) * i.tint;
    return float4(albedo.rgb * ramp * exposure + env * 0.1, albedo.a);
}

struct MrtOut { float4 colour : COLOR0; float4 normal : COLOR1; float depth : DEPTH; };

MrtOut psMrt(float2 uv : TEXCOORD0, float2 pixel : VPOS, float face : VFACE)
{
    MrtOut o;
    Accumulator += float4(uv, 0, 0);  // fxc lets shaders write globals
    float3 v = tex3D(volumeSampler, float3(uv, kOffsets[2])).rgb;
    o.colour = float4(v * Exposure, 1);
    o.normal = float4(pixel / 512.0, face, Accumulator.x);
    o.depth = WorldViewProj._m00_m11_m22.x * 0.5;
    return o;
}

float4 psPost(float2 uv : TEXCOORD0) : COLOR
{
    return tex2D(diffuseSampler, uv) * Tint;
}

technique Skinned < string Script = "Technique=Skinned;"; int Quality = 2; >
{
    pass Base < string Desc = "base"; >
    {
        VertexShader = (skinning[NumBones - 1]);
        PixelShader = compile PROFILE_PS psLit(Exposure);
        ZEnable = TRUE; ZWriteEnable = TRUE; ZFunc = LESSEQUAL; CullMode = CCW;
        AlphaBlendEnable = UseTint; SrcBlend = SRCALPHA; DestBlend = INVSRCALPHA; BlendOp = ADD;
        SeparateAlphaBlendEnable = FALSE; ColorWriteEnable = RED | GREEN | BLUE;
        ColorWriteEnable1 = RED | GREEN | BLUE | ALPHA;
        StencilEnable = TRUE; StencilFunc = ALWAYS; StencilPass = REPLACE; StencilRef = 1;
        StencilMask = 0xffffffff; StencilWriteMask = 0xff;
        AlphaTestEnable = TRUE; AlphaFunc = GREATER; AlphaRef = 128;
        DepthBias = 0.0; SlopeScaleDepthBias = 1.0; ScissorTestEnable = FALSE;
        BlendFactor = 0x80808080; SRGBWriteEnable = FALSE; FillMode = SOLID;
        AddressU[0] = WRAP; MinFilter[0] = LINEAR; Sampler[1] = (envSampler); Texture[0] = <diffuseMap>;
        Lighting = FALSE; FogEnable = FALSE; ColorOp[0] = MODULATE; ColorArg1[0] = TEXTURE | ALPHAREPLICATE;
    }
}

technique Deferred
{
    pass Gbuffer
    {
        VertexShader = QUAD_VS;
        PixelShader = compile ps_3_0 psMrt();
        ZFunc = ALWAYS;
    }
}

technique PostProcess
{
    pass NoVertexShader
    {
        VertexShader = NULL;
        PixelShader = compile ps_2_0 psPost();
        ZEnable = FALSE;
    }
    pass NoVertexShaderAtAll
    {
        PixelShader = compile ps_2_0 psPost();
    }
}

technique10 Direct3D10Spelling
{
    pass P0
    {
        SetVertexShader(CompileShader(vs_4_0, vsQuad()));
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, psPost()));
    }
}
