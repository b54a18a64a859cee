// Thesis listing 4.2 (two 1D convolution kernels) with the functions and parameters it names
// written out: 7-tap kernels whose tap coordinates the vertex shader computes.
struct VS_OUTPUT_CONV
{
    float4 position : POSITION;
    float2 tap0 : TEXCOORD0;
    float4 tap12 : TEXCOORD1;
    float4 tap34 : TEXCOORD2;
    float4 tap56 : TEXCOORD3;
};
struct PS_OUTPUT_STD
{
    float4 computedValue : COLOR;
};

texture inputImage;
sampler convolutionSampler = sampler_state
{
    Texture = <inputImage>;
    MipFilter = NONE;
    MinFilter = POINT;
    MagFilter = POINT;
    AddressU = CLAMP;
    AddressV = CLAMP;
};

float horConv_horTexelStride = 1.0 / 450.0;
float verConv_verTexelStride = 1.0 / 375.0;
float4 horConv_weightDistribution[2] = { { 0.0044, 0.0540, 0.2420, 0.3992 }, { 0.2420, 0.0540, 0.0044, 0.0 } };
float4 verConv_weightDistribution[2] = { { 0.0044, 0.0540, 0.2420, 0.3992 }, { 0.2420, 0.0540, 0.0044, 0.0 } };
float horConv_normalisationFactor = 1.0;
float verConv_normalisationFactor = 1.0;

VS_OUTPUT_CONV taps(float4 position, float2 uv, float2 d)
{
    VS_OUTPUT_CONV o;
    o.position = position;
    o.tap0 = uv;
    o.tap12 = float4(uv - 3 * d, uv - 2 * d);
    o.tap34 = float4(uv - d, uv + d);
    o.tap56 = float4(uv + 2 * d, uv + 3 * d);
    return o;
}

VS_OUTPUT_CONV vs_horConvolution(float4 position : POSITION, float2 uv : TEXCOORD0,
                                 uniform float stride)
{
    return taps(position, uv, float2(stride, 0));
}

VS_OUTPUT_CONV vs_verConvolution(float4 position : POSITION, float2 uv : TEXCOORD0,
                                 uniform float stride)
{
    return taps(position, uv, float2(0, stride));
}

float4 convolve(VS_OUTPUT_CONV i, float4 w[2], float n)
{
    float4 sum = w[0].x * tex2D(convolutionSampler, i.tap12.xy)
               + w[0].y * tex2D(convolutionSampler, i.tap12.zw)
               + w[0].z * tex2D(convolutionSampler, i.tap34.xy)
               + w[0].w * tex2D(convolutionSampler, i.tap0)
               + w[1].x * tex2D(convolutionSampler, i.tap34.zw)
               + w[1].y * tex2D(convolutionSampler, i.tap56.xy)
               + w[1].z * tex2D(convolutionSampler, i.tap56.zw);
    return sum * n;
}

PS_OUTPUT_STD ps_horConvolution(VS_OUTPUT_CONV i, uniform float4 weights[2], uniform float n)
{
    PS_OUTPUT_STD o;
    o.computedValue = convolve(i, weights, n);
    return o;
}

PS_OUTPUT_STD ps_verConvolution(VS_OUTPUT_CONV i, uniform float4 weights[2], uniform float n)
{
    PS_OUTPUT_STD o;
    o.computedValue = convolve(i, weights, n);
    return o;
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
