sampler2D input : register(s0);
float4 main(float2 uv : TEXCOORD) : COLOR
{
    float4 color = tex2D(input, uv);
    return float4(1 - color.rgb, color.a);
}
technique Invert { pass P0 { PixelShader = compile ps_2_0 main(); } }
