texture t; sampler s = sampler_state { Texture = <t>; };
float4 PS(float2 uv : TEXCOORD0, uniform float4 bias = {1, 2, 3, 4}, uniform float scale = 0.5, uniform bool flip = false) : COLOR
{
    if (flip) uv.y = 1 - uv.y;
    return tex2D(s, uv) * scale + bias;
}
technique A { pass P { PixelShader = compile ps_2_0 PS(); } }
technique B { pass P { PixelShader = compile ps_2_0 PS(float4(0,0,0,0)); } }
technique C { pass P { PixelShader = compile ps_2_0 PS(0, 2.0, true); } }
