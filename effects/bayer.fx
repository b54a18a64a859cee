// Demosaicing of Bayer-tiled raw frames (the thesis's cameras sent the raw tiles as Y8 and
// converted after capture, chapter 3). inputImage holds the raw frame as it arrived, one channel
// (L8 or L16: 8- or 16-bit samples read as 0..1); the output is the same size, RGB, or grey for
// the corner path (Y = 0.299 R + 0.587 G + 0.114 B, as grey.fx).
//
// Two methods, a technique each: bilinear interpolation, and Malvar, He and Cutler's
// gradient-corrected linear interpolation ("High-quality linear interpolation for demosaicing of
// Bayer-patterned color images", ICASSP 2004), its 5x5 kernels in /8 units.
//
// Borders mirror without repeating the edge (pixel -1 reads pixel 1, -2 reads 2): that keeps the
// colour of every mirrored sample, which clamping or D3D9's MIRROR (edge repeated) would not.
#include "common.fxh"

// Which colour the top-left pixel of the frame holds: 0 RGGB, 1 BGGR, 2 GRBG, 3 GBRG.
int bayerPattern
<
    string UIName = "Bayer pattern";
    string UIHelp = "0 RGGB, 1 BGGR, 2 GRBG, 3 GBRG (the first row's first two pixels, then the second row's)";
> = 0;

// Multiplies the raw samples: 1 for data that fills its 8 or 16 bits; 65535 / 4095 for 12-bit
// samples in 16-bit words, 65535 / 1023 for 10-bit ones.
float rawScale
<
    string UIName = "Raw sample scale";
> = 1.0;

sampler rawSampler = sampler_state
{
    Texture = <inputImage>;
    MipFilter = NONE;
    MinFilter = POINT;
    MagFilter = POINT;
    AddressU = CLAMP;
    AddressV = CLAMP;
};

// The raw sample at an integer pixel, mirrored into the frame (frames are at least 3x3).
float rawAt(float2 pixel, float dx, float dy)
{
    float2 last = imageSize - 1.0;
    float2 p = abs(pixel + float2(dx, dy));
    p = last - abs(last - p);
    return tex2D(rawSampler, (p + 0.5) / imageSize).r * rawScale;
}

// Bilinear: the missing colours are the means of the nearest samples of that colour.
float3 bilinearAt(float2 pixel, float2 parity)
{
    float c = rawAt(pixel, 0, 0);
    float horizontal = (rawAt(pixel, -1, 0) + rawAt(pixel, 1, 0)) * 0.5;
    float vertical = (rawAt(pixel, 0, -1) + rawAt(pixel, 0, 1)) * 0.5;
    float cross = (horizontal + vertical) * 0.5;
    float diagonal = (rawAt(pixel, -1, -1) + rawAt(pixel, 1, -1) + rawAt(pixel, -1, 1) +
                      rawAt(pixel, 1, 1)) * 0.25;

    float3 rgb;
    if (parity.x == parity.y)
    {
        // Red (parity 0, 0) or blue (1, 1): green from the cross, the other from the diagonals.
        float3 atRed = float3(c, cross, diagonal);
        rgb = parity.x == 0 ? atRed : atRed.bgr;
    }
    else
    {
        // Green on a red row (1, 0): red left and right, blue above and below; on a blue row,
        // the other way round.
        float3 onRedRow = float3(horizontal, c, vertical);
        rgb = parity.y == 0 ? onRedRow : onRedRow.bgr;
    }
    return rgb;
}

// Malvar-He-Cutler: the bilinear estimate corrected by the Laplacian of the sample's own colour.
float3 malvarAt(float2 pixel, float2 parity)
{
    float c = rawAt(pixel, 0, 0);
    float axis1h = rawAt(pixel, -1, 0) + rawAt(pixel, 1, 0);
    float axis1v = rawAt(pixel, 0, -1) + rawAt(pixel, 0, 1);
    float axis2h = rawAt(pixel, -2, 0) + rawAt(pixel, 2, 0);
    float axis2v = rawAt(pixel, 0, -2) + rawAt(pixel, 0, 2);
    float diagonal = rawAt(pixel, -1, -1) + rawAt(pixel, 1, -1) + rawAt(pixel, -1, 1) +
                     rawAt(pixel, 1, 1);

    // Green at red or blue: 4 c + 2 (4 neighbours) - (4 at distance 2).
    float green = (4.0 * c + 2.0 * (axis1h + axis1v) - (axis2h + axis2v)) * 0.125;
    // Red at blue or blue at red: 6 c + 2 diagonals - 3/2 (4 at distance 2).
    float opposite = (6.0 * c + 2.0 * diagonal - 1.5 * (axis2h + axis2v)) * 0.125;
    // At green, the colour whose samples lie left and right, and the one above and below.
    float alongRow = (5.0 * c + 4.0 * axis1h - axis2h - diagonal + 0.5 * axis2v) * 0.125;
    float alongColumn = (5.0 * c + 4.0 * axis1v - axis2v - diagonal + 0.5 * axis2h) * 0.125;

    float3 rgb;
    if (parity.x == parity.y)
    {
        float3 atRed = float3(c, green, opposite);
        rgb = parity.x == 0 ? atRed : atRed.bgr;
    }
    else
    {
        float3 onRedRow = float3(alongRow, c, alongColumn);
        rgb = parity.y == 0 ? onRedRow : onRedRow.bgr;
    }
    // The correction overshoots at edges; the result is kept to the samples' range.
    return saturate(rgb);
}

PS_OUTPUT_STD ps_demosaic(VS_OUTPUT_STD vertexOutput, uniform bool malvar, uniform bool grey)
{
    PS_OUTPUT_STD pixelOutput;
    float2 pixel = floor(vertexOutput.texelCoordinate * imageSize);

    // The position of the frame's first red sample in the 2x2 tile, and this pixel's offset from
    // the red samples' rows and columns (0 or 1 each).
    float2 redOrigin = float2(bayerPattern == 1 || bayerPattern == 2 ? 1.0 : 0.0,
                              bayerPattern == 1 || bayerPattern == 3 ? 1.0 : 0.0);
    float2 parity = frac((pixel + redOrigin) * 0.5) * 2.0;

    float3 rgb = malvar ? malvarAt(pixel, parity) : bilinearAt(pixel, parity);
    if (grey)
        rgb = dot(rgb, float3(0.299f, 0.587f, 0.114f));
    pixelOutput.computedValue = float4(rgb, 1.0);
    return pixelOutput;
}

technique aLive_BayerBilinear
<
    string Description = "Bayer raw to RGB, bilinear";
>
{
    pass P0
    {
        CullMode = NONE;
        ZEnable = FALSE;
        ZWriteEnable = FALSE;
        AlphaBlendEnable = FALSE;
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_demosaic(false, false);
    }
}

technique aLive_BayerMalvar
<
    string Description = "Bayer raw to RGB, Malvar-He-Cutler gradient-corrected";
>
{
    pass P0
    {
        CullMode = NONE;
        ZEnable = FALSE;
        ZWriteEnable = FALSE;
        AlphaBlendEnable = FALSE;
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_demosaic(true, false);
    }
}

technique aLive_BayerBilinearGrey
<
    string Description = "Bayer raw to luminance (eq. 4.4), bilinear";
>
{
    pass P0
    {
        CullMode = NONE;
        ZEnable = FALSE;
        ZWriteEnable = FALSE;
        AlphaBlendEnable = FALSE;
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_demosaic(false, true);
    }
}

technique aLive_BayerMalvarGrey
<
    string Description = "Bayer raw to luminance (eq. 4.4), Malvar-He-Cutler";
>
{
    pass P0
    {
        CullMode = NONE;
        ZEnable = FALSE;
        ZWriteEnable = FALSE;
        AlphaBlendEnable = FALSE;
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_demosaic(true, true);
    }
}
