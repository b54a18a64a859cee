// Shared declarations of the thesis's preprocessing effects (Leuven 2008, chapters 4-7),
// written in the D3D9 effect style the originals used.
#ifndef FX9_THESIS_COMMON_FXH
#define FX9_THESIS_COMMON_FXH

// Size of the image being processed, in pixels, and one texel in texture coordinates.
float2 imageSize : VIEWPORTPIXELSIZE = { 450.0, 375.0 };
float2 texelSize = { 1.0 / 450.0, 1.0 / 375.0 };

struct VS_OUTPUT_STD
{
    float4 viewCoordinate  : POSITION;
    float2 texelCoordinate : TEXCOORD0;
};

struct PS_OUTPUT_STD
{
    float4 computedValue : COLOR;
};

// The input image of every pass; passes of a chain bind the previous pass's render target.
texture inputImage
<
    string ResourceName = "input.png";
    string UIName = "Input image";
>;

sampler clampSampler0 = sampler_state
{
    Texture = <inputImage>;
    MipFilter = NONE;
    MinFilter = POINT;
    MagFilter = POINT;
    AddressU = CLAMP;
    AddressV = CLAMP;
};

sampler linearBorderSampler = sampler_state
{
    Texture = <inputImage>;
    MipFilter = NONE;
    MinFilter = LINEAR;
    MagFilter = LINEAR;
    AddressU = BORDER;
    AddressV = BORDER;
    AddressW = BORDER;
    BorderColor = 0x00000000;
};

// A screen-aligned quad arrives in clip space with texture coordinates 0..1; fx9 moves it by
// half a pixel exactly as D3D9's rasteriser would place it.
VS_OUTPUT_STD vs_std(float4 position : POSITION, float2 texCoord : TEXCOORD0)
{
    VS_OUTPUT_STD vertexOutput;
    vertexOutput.viewCoordinate = position;
    vertexOutput.texelCoordinate = texCoord;
    return vertexOutput;
}

#endif
