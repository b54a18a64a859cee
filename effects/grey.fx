// Grey conversion (thesis section 4.3.1, listing 4.1): Y = 0.299 R + 0.587 G + 0.114 B.
#include "common.fxh"

PS_OUTPUT_STD ps_greyConversion(VS_OUTPUT_STD vertexOutput)
{
    PS_OUTPUT_STD pixelOutput;

    float4 sampledTexel = tex2D(clampSampler0, vertexOutput.texelCoordinate);

    pixelOutput.computedValue.rgb = dot(sampledTexel.rgb, float3(0.299f, 0.587f, 0.114f));
    pixelOutput.computedValue.a = 1.0;

    return pixelOutput;
}

technique aLive_GreyConversion
<
    string Description = "RGB to luminance, eq. 4.4";
>
{
    pass P0
    {
        CullMode = NONE;
        ZEnable = FALSE;
        ZWriteEnable = FALSE;
        AlphaBlendEnable = FALSE;
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_greyConversion();
    }
}
