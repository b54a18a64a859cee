// Stereo rectification by backward homography (thesis chapter 7, Fusiello-Trucco-Verri), the
// fused pass that undistorts and rectifies in one lookup, and the same fused map precomputed
// into a texture (OpenCV's initUndistortRectifyMap + remap, done on the GPU).
// rectifiedToOriginal maps a rectified pixel (x, y, 1) to the original camera's pixel, as a
// row-vector D3DX matrix: q = mul(float3(x, y, 1), rectifiedToOriginal).
#include "undistort.fx"

float3x3 rectifiedToOriginal = { 1, 0, 0,
                                 0, 1, 0,
                                 0, 0, 1 };

float2 originalPixel(float2 rectifiedPixel)
{
    float3 q = mul(float3(rectifiedPixel, 1.0), rectifiedToOriginal);
    return q.xy / q.z;
}

PS_OUTPUT_STD ps_rectify(VS_OUTPUT_STD vertexOutput)
{
    PS_OUTPUT_STD pixelOutput;
    float2 pixel = vertexOutput.texelCoordinate * imageSize - 0.5;
    float2 source = originalPixel(pixel);
    pixelOutput.computedValue = float4(tex2D(linearBorderSampler, (source + 0.5) / imageSize).rgb, 1.0);
    return pixelOutput;
}

// The homography maps into the ideal (undistorted) image of the original camera; the lens
// model then finds the pixel in the raw input.
PS_OUTPUT_STD ps_undistortRectify(VS_OUTPUT_STD vertexOutput, uniform float4 K,
                                  uniform float3 k, uniform float2 p)
{
    PS_OUTPUT_STD pixelOutput;
    float2 pixel = vertexOutput.texelCoordinate * imageSize - 0.5;
    float2 source = distortPixel(originalPixel(pixel), K, k, p);
    pixelOutput.computedValue = float4(tex2D(linearBorderSampler, (source + 0.5) / imageSize).rgb, 1.0);
    return pixelOutput;
}

// The fused backward map as a G32R32F texture of the output's size: each texel holds the raw
// input pixel (x, y) that the rectified pixel shows, computed on the host once per calibration.
// One point fetch replaces the homography and the lens polynomial.
texture backwardMap;

sampler backwardMapSampler = sampler_state
{
    Texture = <backwardMap>;
    MipFilter = NONE;
    MinFilter = POINT;
    MagFilter = POINT;
    AddressU = CLAMP;
    AddressV = CLAMP;
};

PS_OUTPUT_STD ps_remap(VS_OUTPUT_STD vertexOutput)
{
    PS_OUTPUT_STD pixelOutput;
    float2 source = tex2D(backwardMapSampler, vertexOutput.texelCoordinate).xy;
    pixelOutput.computedValue = float4(tex2D(linearBorderSampler, (source + 0.5) / imageSize).rgb, 1.0);
    return pixelOutput;
}

technique aLive_Rectification
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_rectify();
    }
}

technique aLive_UndistortRectify
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_undistortRectify(cameraIntrinsics, radialDistortion,
                                                         tangentialDistortion);
    }
}

technique aLive_MapRectify
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_remap();
    }
}
