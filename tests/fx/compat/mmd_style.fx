// MikuMikuDance-style post effect: controller parameters, render-target textures with
// annotations, statics from parameters, Script annotations.
#define RADIUS 2
float Script : STANDARDSGLOBAL < string ScriptOutput = "color"; string ScriptClass = "scene"; string ScriptOrder = "postprocess"; > = 0.8;
float4 MaterialDiffuse : DIFFUSE < string Object = "Geometry"; >;
static float alpha1 = MaterialDiffuse.a;
float strength0 : CONTROLOBJECT < string name = "(self)"; string item = "Si"; >;
static float strength = strength0 * 0.1;
float2 ViewportSize : VIEWPORTPIXELSIZE;
static float2 ViewportOffset = (float2(0.5, 0.5) / ViewportSize);
static float2 texel = (float2(1, 1) / ViewportSize);
texture2D DepthBuffer : RENDERDEPTHSTENCILTARGET < float2 ViewPortRatio = {1.0, 1.0}; string Format = "D24S8"; >;
texture2D ScnMap : RENDERCOLORTARGET < float2 ViewPortRatio = {1.0, 1.0}; int MipLevels = 1; bool AntiAlias = false; string Format = "A8R8G8B8"; >;
sampler2D ScnSamp = sampler_state { texture = <ScnMap>; MinFilter = LINEAR; MagFilter = LINEAR; MipFilter = NONE; AddressU = CLAMP; AddressV = CLAMP; };
float4 ClearColor = {0, 0, 0, 0};
float ClearDepth = 1.0;
struct VS_OUTPUT { float4 Pos : POSITION; float2 Tex : TEXCOORD0; };
VS_OUTPUT VS_passDraw(float4 Pos : POSITION, float4 Tex : TEXCOORD0)
{
    VS_OUTPUT Out = (VS_OUTPUT)0;
    Out.Pos = Pos;
    Out.Tex = Tex + ViewportOffset;
    return Out;
}
static const float2 OFFS[3] = { float2(-1, 0), float2(0, 0), float2(1, 0), };
float4 PS_Blur(float2 pos : TEXCOORD0) : COLOR
{
    const float3 taps[3] = {
        tex2D(ScnSamp, pos + OFFS[0] * texel).xyz,
        tex2D(ScnSamp, pos + OFFS[1] * texel).xyz,
        tex2D(ScnSamp, pos + OFFS[2] * texel).xyz,
    };
    float3 sum = 0, centre;
    [loop] for (int d = -RADIUS; d <= RADIUS; ++d) {
        float3 diff = taps[1] - (centre = tex2Dlod(ScnSamp, float4(pos + float2(d, 0) * texel, 0, 0)));
        sum += exp(-diff * diff) * centre;
    }
    return float4(sum / (2 * RADIUS + 1) * strength + taps[0] * alpha1, 1);
}
technique Blur <
    string Script =
        "RenderColorTarget0=ScnMap;"
        "RenderDepthStencilTarget=DepthBuffer;"
        "ClearSetColor=ClearColor;"
        "Clear=Color;"
        "ScriptExternal=Color;"
        "RenderColorTarget0=;"
        "Pass=BlurPass;"
    ;
> {
    pass BlurPass < string Script = "Draw=Buffer;"; > {
        AlphaBlendEnable = FALSE;
        VertexShader = compile vs_3_0 VS_passDraw();
        PixelShader = compile ps_3_0 PS_Blur();
    }
}
