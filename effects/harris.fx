// Harris cornerness and corner selection (thesis section 4.3.4-4.3.5). Input: the smoothed
// derivative products (D, F, E) = (<Ix^2>, <Iy^2>, <IxIy>) from prewitt.fx + gaussian.fx.
//   c = det(C) - k trace(C)^2, det = D F - E^2, trace = D + F
// (the thesis's equations 4.14/4.15 swap det and trace; this is the standard response).
#include "common.fxh"

float harrisK
<
    string UIName = "Harris k";
    float UIMin = 0.0;
    float UIMax = 0.25;
> = 0.04;

float cornerThreshold
<
    string UIName = "Threshold on c";
> = 5e-6;

PS_OUTPUT_STD ps_cornerness(VS_OUTPUT_STD vertexOutput, uniform float k)
{
    PS_OUTPUT_STD pixelOutput;
    float3 c = tex2D(clampSampler0, vertexOutput.texelCoordinate).xyz;
    float det = c.x * c.y - c.z * c.z;
    float trace = c.x + c.y;
    float response = det - k * trace * trace;
    pixelOutput.computedValue = float4(response, response, response, 1.0);
    return pixelOutput;
}

int nmsRadius
<
    string UIName = "Non-maximal suppression radius (pixels)";
    int UIMin = 1;
    int UIMax = 8;
> = 2;

bool nmsCircle
<
    string UIName = "Circular suppression window (false: the thesis's square)";
> = true;

// Non-maximal suppression over the cornerness image bound as inputImage, in a window of the
// given radius: a square (the thesis) or a circle (what the thesis said it should be: it
// treats every direction alike; x^2 + y^2 <= r (r + 1/2), so radius 2 leaves out the corners
// of the 5x5 square). Corners come out as 1, everything else as 0. Radius and shape are
// compile arguments, so each window is its own fully unrolled shader.
PS_OUTPUT_STD ps_nonMaximalSuppression(VS_OUTPUT_STD vertexOutput, uniform float threshold,
                                       uniform int radius, uniform bool circle)
{
    PS_OUTPUT_STD pixelOutput;
    float2 uv = vertexOutput.texelCoordinate;
    float centre = tex2D(clampSampler0, uv).r;
    bool isCorner = centre > threshold;
    for (int y = -radius; y <= radius; y++)
    {
        for (int x = -radius; x <= radius; x++)
        {
            if ((x != 0 || y != 0) && (!circle || x * x + y * y <= radius * (radius + 0.5)))
            {
                float neighbour = tex2D(clampSampler0, uv + float2(x, y) * texelSize).r;
                // Ties go to the top-left so a plateau keeps exactly one corner.
                bool beats = (y < 0 || (y == 0 && x < 0)) ? neighbour >= centre : neighbour > centre;
                isCorner = isCorner && !beats;
            }
        }
    }
    pixelOutput.computedValue = isCorner ? float4(1, 1, 1, 1) : float4(0, 0, 0, 1);
    return pixelOutput;
}

// Every window, indexed by (radius - 1) * 2 + (circle ? 0 : 1); the pass picks one from the
// parameters' current values, as skinning effects pick a shader by bone count.
#define NMS_SHADERS(r) compile ps_3_0 ps_nonMaximalSuppression(cornerThreshold, r, true), \
                       compile ps_3_0 ps_nonMaximalSuppression(cornerThreshold, r, false)
PixelShader nmsShaders[16] = { NMS_SHADERS(1), NMS_SHADERS(2), NMS_SHADERS(3), NMS_SHADERS(4),
                               NMS_SHADERS(5), NMS_SHADERS(6), NMS_SHADERS(7), NMS_SHADERS(8) };

technique aLive_Cornerness
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_cornerness(harrisK);
    }
}

technique aLive_CornerSelection
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = (nmsShaders[(nmsRadius - 1) * 2 + (nmsCircle ? 0 : 1)]);
    }
}
