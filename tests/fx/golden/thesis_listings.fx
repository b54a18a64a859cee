// Thesis listings 2.1, 2.2 and 4.1 completed into one effect: the structs and sampler of 2.2,
// the pixel shaders of 2.2 (with the struct names it meant) and 4.1, the vertex shader vs_std
// both techniques of 2.1 compile, and the clampSampler0 that 4.1 samples.

// Definition of structures used in the shader
struct VS_OUTPUT_STD
{
    float4 viewCoordinate : POSITION;
    float2 texelCoordinate : TEXCOORD0;
};
struct PS_OUTPUT_STD
{
    float4 computedValue : COLOR;
};

// Input image is loaded in GPU memory as a texture
// and texture filtering modes are set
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

sampler clampSampler0 = sampler_state
{
    Texture = <inputImage>;
    MipFilter = NONE;
    MinFilter = POINT;
    MagFilter = POINT;
    AddressU = CLAMP;
    AddressV = CLAMP;
};

VS_OUTPUT_STD vs_std(float4 position : POSITION, float2 texCoord : TEXCOORD0)
{
    VS_OUTPUT_STD vertexOutput;
    vertexOutput.viewCoordinate = position;
    vertexOutput.texelCoordinate = texCoord;
    return vertexOutput;
}

// Standard pixel shader that samples a texture to color the output pixels
PS_OUTPUT_STD ps_std(VS_OUTPUT_STD vertexOutput)
{
    PS_OUTPUT_STD pixelOutput;

    float4 sampledTexel = tex2D(inputSampler, vertexOutput.texelCoordinate);
    pixelOutput.computedValue.rgba = sampledTexel.rgba;

    return pixelOutput;
}

PS_OUTPUT_STD ps_greyConversion(VS_OUTPUT_STD vertexOutput)
{
    PS_OUTPUT_STD pixelOutput;

    float4 sampledTexel = tex2D(clampSampler0, vertexOutput.texelCoordinate);

    pixelOutput.computedValue.rgb = dot(sampledTexel.rgb, float3(0.299f, 0.587f, 0.114f));
    pixelOutput.computedValue.a = 1.0;

    return pixelOutput;
}

technique Example
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_std();
    }
}

technique Example_Backup
{
    pass P0
    {
        VertexShader = compile vs_1_1 vs_std();
        PixelShader = compile ps_1_3 ps_std();
    }
}

technique GreyConversion
{
    pass P0
    {
        VertexShader = compile vs_3_0 vs_std();
        PixelShader = compile ps_3_0 ps_greyConversion();
    }
}
