// Prewitt derivatives of a grey image and their products (thesis section 4.3.2), the input of
// the Harris detector: out = (Ix^2, Iy^2, Ix*Iy, 1) into a float render target.
#include "common.fxh"

// Prewitt kernels are normalised by the number of samples of each difference (3 x 2 px).
static const float prewittNormalisation = 1.0 / 6.0;

float luminance(float2 uv, float2 offset)
{
    return tex2D(clampSampler0, uv + offset * texelSize).r;
}

PS_OUTPUT_STD ps_prewittProducts(VS_OUTPUT_STD vertexOutput, uniform float scale)
{
    PS_OUTPUT_STD pixelOutput;
    float2 uv = vertexOutput.texelCoordinate;

    float tl = luminance(uv, float2(-1, -1));
    float t  = luminance(uv, float2( 0, -1));
    float tr = luminance(uv, float2( 1, -1));
    float l  = luminance(uv, float2(-1,  0));
    float r  = luminance(uv, float2( 1,  0));
    float bl = luminance(uv, float2(-1,  1));
    float b  = luminance(uv, float2( 0,  1));
    float br = luminance(uv, float2( 1,  1));

    float ix = ((tr + r + br) - (tl + l + bl)) * prewittNormalisation * scale;
    float iy = ((bl + b + br) - (tl + t + tr)) * prewittNormalisation * scale;

    pixelOutput.computedValue = float4(ix * ix, iy * iy, ix * iy, 1.0);
    return pixelOutput;
}

technique aLive_PrewittProducts
{
    pass P0
    {
        CullMode = NONE;
        ZEnable = FALSE;
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_prewittProducts(1.0);
    }
}
