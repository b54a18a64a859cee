// FX Composer 1.x and DirectX 8-era habits: shader parameters passed from globals and
// functions in the compile call, samplers passed to uniform sampler parameters, script strings
// split over several literals, registers written by pass states, <param> in numeric states.
float4x4 wvp : WorldViewProjection < string UIWidget = "None"; >;
float4x4 world : World < string UIWidget = "None"; >;
float4x4 viewInverse : ViewInverse < string UIWidget = "None"; >;
float bumpHeight < string UIWidget = "slider"; float UIMin = 0.0; float UIMax = 2.0; > = 0.5;
bool twoSided = false;
int depthFunc = 4;

texture normalMap < string ResourceName = "default_bump_normal.dds"; >;
texture cubeMap < string ResourceName = "default_reflection.dds"; string ResourceType = "Cube"; >;
sampler2D normalMapSampler = sampler_state { Texture = <normalMap>; MinFilter = Linear; MagFilter = Linear; MipFilter = Linear; };
samplerCUBE envMapSampler = sampler_state { Texture = <cubeMap>; MinFilter = Linear; MagFilter = Linear; MipFilter = Linear; };

float fadeout() { return bumpHeight * 0.5; }
float lerpsize() { return 1.0 - bumpHeight; }

struct a2v { float4 Position : POSITION; float2 TexCoord : TEXCOORD0; float3 Normal : NORMAL; };
struct v2f { float4 Position : POSITION; float2 TexCoord : TEXCOORD0; float3 Reflect : TEXCOORD1; };

v2f BumpReflectVS(a2v IN, uniform float4x4 WorldViewProj, uniform float4x4 World,
                  uniform float4x4 ViewIT, uniform float BumpScale)
{
    v2f OUT;
    OUT.Position = mul(IN.Position, WorldViewProj);
    OUT.TexCoord = IN.TexCoord;
    float3 n = normalize(mul(IN.Normal, (float3x3)World));
    float3 eye = normalize(ViewIT[3].xyz - mul(IN.Position, World).xyz);
    OUT.Reflect = reflect(-eye, n) * BumpScale;
    return OUT;
}

float4 BumpReflectPS(v2f IN, uniform sampler2D NormalMap, uniform samplerCUBE EnvironmentMap) : COLOR
{
    float3 bump = tex2D(NormalMap, IN.TexCoord).xyz * 2 - 1;
    return texCUBE(EnvironmentMap, IN.Reflect + bump);
}

float4 strokePS(v2f IN, uniform float Fade, uniform float Size) : COLOR
{
    return float4(Fade.xxx, Size);
}

technique BumpReflect < string Script = "Pass=p0;"
                                        "Pass=p1;"; >
{
    pass p0 < string Script = "RenderColorTarget0=;"
                              "Draw=Geometry;"; >
    {
        VertexShader = compile vs_1_1 BumpReflectVS(wvp, world, viewInverse, bumpHeight);
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = <depthFunc>;
        CullMode = (twoSided ? 1 : 3);
        AlphaBlendEnable = <twoSided>;
        VertexShaderConstant4[0] = <wvp>;
        VertexShaderConstant1[4] = <bumpHeight>;
        PixelShader = compile ps_2_0 BumpReflectPS(normalMapSampler, envMapSampler);
    }
    pass p1
    {
        VertexShader = compile vs_1_1 BumpReflectVS(wvp, world, viewInverse, 1.0);
        PixelShader = compile ps_2_0 strokePS(fadeout(), lerpsize());
        PixelShaderConstantF[0] = float4(1, 0, 0, 1);
        AlphaBlendEnable = true;
        SrcBlend = SrcAlpha;
        DestBlend = InvSrcAlpha;
    }
}
