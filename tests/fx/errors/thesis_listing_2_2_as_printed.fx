// Thesis listing 2.2 exactly as printed: ps_std names PS_OUTPUT and VS_OUTPUT, which the
// listing never declares (it declares the *_STD structs), and samples an undeclared InputSampler.
struct VS_OUTPUT_STD
{
    float4 viewCoordinate : POSITION;
    float2 texelCoordinate : TEXCOORD0;
};
struct PS_OUTPUT_STD
{
    float4 computedValue : COLOR;
};

texture inputImage;
sampler inputSampler = sampler_state
{
    Texture = <inputImage>;
    MipFilter = NONE;
    MinFilter = LINEAR;
    MagFilter = LINEAR;
    AddressU = BORDER;
    AddressV = BORDER;
    AddressW = BORDER;
};

// Standard pixel shader that samples a texture to color the output pixels
PS_OUTPUT ps_std(VS_OUTPUT vertexOutput) // expected-error {{unknown type 'PS_OUTPUT'}} expected-error {{unknown type 'VS_OUTPUT'}}
{
    PS_OUTPUT_STD pixelOutput;

    float4 sampledTexel = tex2D(InputSampler, vertexOutput.texelCoordinate);
    pixelOutput.computedValue.rgba = sampledTexel.rgba;

    return pixelOutput;
}
