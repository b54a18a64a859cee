// Radial (and tangential) distortion correction by reverse mapping (thesis chapter 6,
// listing 6.1 made to compile). For each output pixel m of the ideal image:
//   mu = K^-1 m,  r^2 = x^2 + y^2,
//   md = (1 + k1 r^2 + k2 r^4 + k3 r^6) mu  (+ the tangential terms, p = 0 in the thesis),
//   sample the distorted input at K md with bilinear filtering.
// Coefficients follow OpenCV's order and normalized coordinates.
#include "common.fxh"

float4 cameraIntrinsics = { 535.91573, 535.91573, 342.28315, 235.57083 };  // fx, fy, cx, cy
float3 radialDistortion = { -0.26637261, -0.03858890, 0.23839153 };        // k1, k2, k3
float2 tangentialDistortion = { 0.00178319, -0.00028122 };                 // p1, p2

// Pixel (D3D9: integer centres) -> where the lens put it in the distorted input, in pixels.
float2 distortPixel(float2 pixel, float4 K, float3 k, float2 p)
{
    float2 mu = (pixel - K.zw) / K.xy;
    float r2 = dot(mu, mu);
    float radial = 1.0 + r2 * (k.x + r2 * (k.y + r2 * k.z));
    float2 tangential = float2(2.0 * p.x * mu.x * mu.y + p.y * (r2 + 2.0 * mu.x * mu.x),
                               p.x * (r2 + 2.0 * mu.y * mu.y) + 2.0 * p.y * mu.x * mu.y);
    float2 md = mu * radial + tangential;
    return md * K.xy + K.zw;
}

PS_OUTPUT_STD ps_distortion(VS_OUTPUT_STD vertexOutput,
                            uniform float4 K,
                            uniform float3 k,
                            uniform float2 p)
{
    PS_OUTPUT_STD pixelOutput;
    // Texel centres sit at (i + 0.5) / size in both APIs.
    float2 pixel = vertexOutput.texelCoordinate * imageSize - 0.5;
    float2 source = distortPixel(pixel, K, k, p);
    float4 sampledTexel = tex2D(linearBorderSampler, (source + 0.5) / imageSize);
    pixelOutput.computedValue = float4(sampledTexel.rgb, 1.0);
    return pixelOutput;
}

technique aLive_DistortionCorrection
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_distortion(cameraIntrinsics, radialDistortion,
                                                   tangentialDistortion);
    }
}
