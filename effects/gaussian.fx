// Separable Gaussian convolution (thesis section 4.3.3, listing 4.2): a horizontal pass feeding
// a vertical pass. As in the aLive framework, the vertex shader computes the tap coordinates and
// the rasteriser interpolates them ("rasterizer exploitation"), so the pixel shader does no
// address arithmetic.
#include "common.fxh"

// 5-tap binomial kernel, sigma about 1.
float horConv_weightDistribution[5] = { 1.0, 4.0, 6.0, 4.0, 1.0 };
float verConv_weightDistribution[5] = { 1.0, 4.0, 6.0, 4.0, 1.0 };
float horConv_normalisationFactor = 1.0 / 16.0;
float verConv_normalisationFactor = 1.0 / 16.0;
float horConv_horTexelStride = 1.0 / 450.0;
float verConv_verTexelStride = 1.0 / 375.0;

struct VS_OUTPUT_CONV
{
    float4 viewCoordinate : POSITION;
    float2 centre         : TEXCOORD0;
    float4 before         : TEXCOORD1;  // xy: one tap before, zw: two taps before
    float4 after          : TEXCOORD2;  // xy: one tap after,  zw: two taps after
};

VS_OUTPUT_CONV convolutionTaps(float4 position, float2 texCoord, float2 stride)
{
    VS_OUTPUT_CONV o;
    o.viewCoordinate = position;
    o.centre = texCoord;
    o.before = float4(texCoord - stride, texCoord - 2.0 * stride);
    o.after  = float4(texCoord + stride, texCoord + 2.0 * stride);
    return o;
}

VS_OUTPUT_CONV vs_horConvolution(float4 position : POSITION, float2 texCoord : TEXCOORD0,
                                 uniform float texelStride)
{
    return convolutionTaps(position, texCoord, float2(texelStride, 0.0));
}

VS_OUTPUT_CONV vs_verConvolution(float4 position : POSITION, float2 texCoord : TEXCOORD0,
                                 uniform float texelStride)
{
    return convolutionTaps(position, texCoord, float2(0.0, texelStride));
}

float4 convolve(VS_OUTPUT_CONV taps, float weights[5], float normalisation)
{
    float4 sum = weights[0] * tex2D(clampSampler0, taps.before.zw)
               + weights[1] * tex2D(clampSampler0, taps.before.xy)
               + weights[2] * tex2D(clampSampler0, taps.centre)
               + weights[3] * tex2D(clampSampler0, taps.after.xy)
               + weights[4] * tex2D(clampSampler0, taps.after.zw);
    return sum * normalisation;
}

PS_OUTPUT_STD ps_horConvolution(VS_OUTPUT_CONV taps, uniform float weights[5],
                                uniform float normalisation)
{
    PS_OUTPUT_STD pixelOutput;
    pixelOutput.computedValue = convolve(taps, weights, normalisation);
    return pixelOutput;
}

PS_OUTPUT_STD ps_verConvolution(VS_OUTPUT_CONV taps, uniform float weights[5],
                                uniform float normalisation)
{
    PS_OUTPUT_STD pixelOutput;
    pixelOutput.computedValue = convolve(taps, weights, normalisation);
    return pixelOutput;
}

technique aLive_HorizontalConvolution
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_horConvolution(horConv_horTexelStride);
        PixelShader = compile ps_3_0 ps_horConvolution(horConv_weightDistribution,
                                                       horConv_normalisationFactor);
    }
}

technique aLive_VerticalConvolution
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_verConvolution(verConv_verTexelStride);
        PixelShader = compile ps_3_0 ps_verConvolution(verConv_weightDistribution,
                                                       verConv_normalisationFactor);
    }
}
