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

// Non-maximal suppression in a circular window of radius 2 (the thesis used a rectangle; a
// circle treats every direction alike) over the cornerness image bound as inputImage.
// Corners come out as 1, everything else as 0.
PS_OUTPUT_STD ps_nonMaximalSuppression(VS_OUTPUT_STD vertexOutput, uniform float threshold)
{
    PS_OUTPUT_STD pixelOutput;
    float2 uv = vertexOutput.texelCoordinate;
    float centre = tex2D(clampSampler0, uv).r;
    bool isCorner = centre > threshold;
    for (int y = -2; y <= 2; y++)
    {
        for (int x = -2; x <= 2; x++)
        {
            if ((x != 0 || y != 0) && x * x + y * y <= 5)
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
        PixelShader = compile ps_3_0 ps_nonMaximalSuppression(cornerThreshold);
    }
}
