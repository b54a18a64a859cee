float4x4 View;
float4x4 Projection;
float ViewportHeight;
float CurrentTime;
float Duration;
float3 Gravity;
float2 StartSize = float2(1, 2);
texture ParticleTexture;
sampler Sampler = sampler_state
{
    Texture = (ParticleTexture);
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Point;
    AddressU = Clamp;
    AddressV = Clamp;
};
struct VertexShaderInput
{
    float3 Position : POSITION0;
    float3 Velocity : NORMAL0;
    float4 Random : COLOR0;
    float Time : TEXCOORD0;
};
struct VertexShaderOutput
{
    float4 Position : POSITION0;
    float Size : PSIZE0;
    float4 Color : COLOR0;
    float4 Rotation : COLOR1;
};
VertexShaderOutput VertexShader(VertexShaderInput input)
{
    VertexShaderOutput output;
    float age = CurrentTime - input.Time;
    float normalizedAge = saturate(age / Duration);
    float3 position = input.Position + input.Velocity * age + Gravity * age * normalizedAge;
    float4 viewPosition = mul(float4(position, 1), View);
    output.Position = mul(viewPosition, Projection);
    float size = lerp(StartSize.x, StartSize.y, input.Random.x);
    output.Size = size * Projection._m11 / output.Position.w * ViewportHeight / 2;
    output.Color = input.Random;
    output.Rotation = float4(0.5, 0.5, 0.5, 0.5);
    return output;
}
struct PixelShaderInput
{
    float4 Color : COLOR0;
    float4 Rotation : COLOR1;
#ifdef XBOX
    float2 TextureCoordinate : SPRITETEXCOORD;
#else
    float2 TextureCoordinate : TEXCOORD0;
#endif
};
float4 PixelShader(PixelShaderInput input) : COLOR0
{
    float2 textureCoordinate = input.TextureCoordinate;
    return tex2D(Sampler, textureCoordinate) * input.Color;
}
technique Particles
{
    pass P0
    {
        VertexShader = compile vs_1_1 VertexShader();
        PixelShader = compile ps_1_1 PixelShader();
        PointSpriteEnable = true;
        PointScaleEnable = false;
        AlphaBlendEnable = true;
        SrcBlend = SrcAlpha;
        DestBlend = One;
        ZWriteEnable = false;
    }
}
