Texture Texture;
sampler TextureSampler = sampler_state
{
    Texture = (Texture);
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Clamp; AddressV = Clamp;
};
float4 PixelShaderFunction(float2 texCoord : TEXCOORD0, float4 color : COLOR0) : COLOR0
{
    return tex2D(TextureSampler, texCoord) * color;
}
Technique Technique1
{
    Pass Pass1
    {
        PixelShader = compile ps_2_0 PixelShaderFunction();
    }
}
