// Saved by Visual Studio with a byte-order mark.
float4x4 WorldViewProjection;
texture Texture;
sampler TextureSampler = sampler_state { Texture = <Texture>; };
struct VertexShaderInput { float4 Position : POSITION0; float2 TexCoord : TEXCOORD0; };
struct VertexShaderOutput { float4 Position : POSITION0; float2 TexCoord : TEXCOORD0; };
VertexShaderOutput VertexShaderFunction(VertexShaderInput input)
{
    VertexShaderOutput output;
    output.Position = mul(input.Position, WorldViewProjection);
    output.TexCoord = input.TexCoord;
    return output;
}
float4 PixelShaderFunction(VertexShaderOutput input) : COLOR0
{
    return tex2D(TextureSampler, input.TexCoord);
}
technique Technique1
{
    pass Pass1
    {
        VertexShader = compile vs_2_0 VertexShaderFunction();
        PixelShader = compile ps_2_0 PixelShaderFunction();
    }
}
