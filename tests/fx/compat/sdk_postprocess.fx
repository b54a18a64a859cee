static const int MAX_SAMPLES = 16;
float2 g_avSampleOffsets[MAX_SAMPLES];
float4 g_avSampleWeights[MAX_SAMPLES];
static const float3 LUMINANCE_VECTOR = float3(0.2125f, 0.7154f, 0.0721f);
texture g_txSrcColor;
sampler2D g_samSrcColor = sampler_state
{
    Texture = <g_txSrcColor>;
    AddressU = Clamp;
    AddressV = Clamp;
    MinFilter = Point;
    MagFilter = Linear;
    MipFilter = Linear;
};
#define KERNEL_SIZE 13
static const float BlurWeights[KERNEL_SIZE] =
{
    0.002216, 0.008764, 0.026995, 0.064759, 0.120985, 0.176033, 0.199471,
    0.176033, 0.120985, 0.064759, 0.026995, 0.008764, 0.002216,
};
float2 PixelKernel[KERNEL_SIZE];
float BloomScale = 1.5f;
void VS_Quad(float4 Pos : POSITION, float2 Tex : TEXCOORD0, out float4 oPos : POSITION, out float2 oTex : TEXCOORD0)
{
    oPos = Pos;
    oTex = Tex;
}
float4 PostProcessPS(float2 Tex : TEXCOORD0) : COLOR0
{
    float4 Color = 0;
    for (int i = 0; i < KERNEL_SIZE; i++)
    {
        Color += tex2D(g_samSrcColor, Tex + PixelKernel[i].xy) * BlurWeights[i];
    }
    return Color * BloomScale;
}
float4 DownScale4x4PS(in float2 vScreenPosition : TEXCOORD0) : COLOR
{
    float4 sample = 0.0f;
    for (int i = 0; i < 16; i++)
        sample += tex2D(g_samSrcColor, vScreenPosition + g_avSampleOffsets[i]);
    return sample / 16;
}
float4 SampleLumInitial(in float2 vScreenPosition : TEXCOORD0) : COLOR
{
    float3 vSample = 0.0f;
    float fLogLumSum = 0.0f;
    for (int iSample = 0; iSample < 9; iSample++)
    {
        vSample = tex2D(g_samSrcColor, vScreenPosition + g_avSampleOffsets[iSample]);
        fLogLumSum += log(dot(vSample, LUMINANCE_VECTOR) + 0.0001f);
    }
    fLogLumSum /= 9;
    return float4(fLogLumSum, fLogLumSum, fLogLumSum, 1.0f);
}
technique PostProcess
{
    pass p0
    {
        VertexShader = compile vs_2_0 VS_Quad();
        PixelShader = compile ps_2_0 PostProcessPS();
        ZEnable = false;
    }
}
technique DownScale4x4 { pass P0 { PixelShader = compile ps_2_0 DownScale4x4PS(); } }
technique SampleAvgLum { pass P0 { PixelShader = compile ps_2_0 SampleLumInitial(); } }
