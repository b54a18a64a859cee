sampler TextureSampler : register(s0);
float Saturation = 0.5;
float4 main(float4 color : COLOR0, float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 c = tex2D(TextureSampler, texCoord);
    float grey = dot(c.rgb, float3(0.3, 0.59, 0.11));
    c.rgb = lerp(grey, c.rgb, Saturation);
    return c * color;
}
technique Desaturate
{
    pass Pass1
    {
        PixelShader = compile ps_2_0 main();
    }
}
