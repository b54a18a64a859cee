texture t; sampler2D s = sampler_state { Texture = <t>; };
samplerCUBE c = sampler_state { Texture = <t>; };
sampler1D s1 = sampler_state { Texture = <t>; };
float4 PS(float2 uv : TEXCOORD0, float3 n : TEXCOORD1) : COLOR
{
    float4 a = tex2D(s, uv, ddx(uv), ddy(uv));
    float4 b = texCUBEproj(c, float4(n, 1)) + texCUBEbias(c, float4(n, 0.5)) + texCUBEgrad(c, n, ddx(n), ddy(n));
    float4 d = tex1D(s1, uv.x) + tex1Dlod(s1, float4(uv.x, 0, 0, 0)) + tex1Dproj(s1, float4(uv, 0, 1));
    float3 f = faceforward(n, n, n) + refract(n, n, 0.5) + reflect(n, n);
    float l = lit(dot(n, n), 0.5, 16).y + dst(float4(1,2,3,4), float4(1,2,3,4)).x;
    bool4 fin = isfinite(a);
    float4 r = any(fin) ? a : b;
    return r + d + float4(f, l) + fwidth(uv).x + round(uv.y) + trunc(uv.x) + sign(uv.x) + smoothstep(0, 1, uv.x) + ldexp(1.0, 2.0) + modf(uv.x, uv.y);
}
technique T { pass { PixelShader = compile ps_3_0 PS(); } }
