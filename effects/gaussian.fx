// Separable Gaussian convolution (thesis section 4.3.3, listing 4.2): a horizontal pass feeding
// a vertical pass. As in the aLive framework, the vertex shader computes the tap coordinates and
// the rasteriser interpolates them ("rasterizer exploitation"), so the pixel shader does no
// address arithmetic. The *Bilinear techniques give the same kernel with three fetches instead
// of five: bilinear filtering lets one fetch weigh two neighbouring texels.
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

// Two taps in one fetch: between texels at distance 1 and 2 from the centre, a bilinear fetch at
// 1 + w2 / (w1 + w2) returns (w1 t1 + w2 t2) / (w1 + w2); weighted by w1 + w2 it is the two
// taps' sum. CLAMP addressing clamps both texels of a border fetch, as the exact pass does. The
// filtering weights' fixed-point precision (8 bits on most hardware and llvmpipe) is the only
// difference from the exact pass.
sampler linearClampSampler0 = sampler_state
{
    Texture = <inputImage>;
    MipFilter = NONE;
    MinFilter = LINEAR;
    MagFilter = LINEAR;
    AddressU = CLAMP;
    AddressV = CLAMP;
};

struct VS_OUTPUT_PAIRS
{
    float4 viewCoordinate : POSITION;
    float2 centre         : TEXCOORD0;
    float2 before         : TEXCOORD1;  // taps -1 and -2 in one fetch
    float2 after          : TEXCOORD2;  // taps +1 and +2 in one fetch
};

VS_OUTPUT_PAIRS pairedTaps(float4 position, float2 texCoord, float2 stride, float weights[5])
{
    VS_OUTPUT_PAIRS o;
    o.viewCoordinate = position;
    o.centre = texCoord;
    o.before = texCoord - stride * (1.0 + weights[0] / (weights[0] + weights[1]));
    o.after  = texCoord + stride * (1.0 + weights[4] / (weights[3] + weights[4]));
    return o;
}

VS_OUTPUT_PAIRS vs_horPairs(float4 position : POSITION, float2 texCoord : TEXCOORD0,
                            uniform float texelStride, uniform float weights[5])
{
    return pairedTaps(position, texCoord, float2(texelStride, 0.0), weights);
}

VS_OUTPUT_PAIRS vs_verPairs(float4 position : POSITION, float2 texCoord : TEXCOORD0,
                            uniform float texelStride, uniform float weights[5])
{
    return pairedTaps(position, texCoord, float2(0.0, texelStride), weights);
}

PS_OUTPUT_STD ps_pairs(VS_OUTPUT_PAIRS taps, uniform float weights[5], uniform float normalisation)
{
    PS_OUTPUT_STD pixelOutput;
    float4 sum = (weights[0] + weights[1]) * tex2D(linearClampSampler0, taps.before)
               + weights[2] * tex2D(linearClampSampler0, taps.centre)
               + (weights[3] + weights[4]) * tex2D(linearClampSampler0, taps.after);
    pixelOutput.computedValue = sum * normalisation;
    return pixelOutput;
}

technique aLive_HorizontalConvolutionBilinear
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_horPairs(horConv_horTexelStride, horConv_weightDistribution);
        PixelShader = compile ps_3_0 ps_pairs(horConv_weightDistribution, horConv_normalisationFactor);
    }
}

technique aLive_VerticalConvolutionBilinear
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_verPairs(verConv_verTexelStride, verConv_weightDistribution);
        PixelShader = compile ps_3_0 ps_pairs(verConv_weightDistribution, verConv_normalisationFactor);
    }
}
