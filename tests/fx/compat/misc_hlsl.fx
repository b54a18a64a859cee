float4x4 M;
float4 v;
texture t; sampler s = sampler_state { Texture = <t>; };
float helper(float x) { return x * 2; }
float4 PS(float2 uv : TEXCOORD0) : COLOR
{
    float arr[4] = (float[4])v;
    float h = helper(v);
    float4 l = lit(v.x, v.y, v.z);
    float3 row = M._m00_m01_m02;
    float4 c = tex2D(s, uv);
    c.rgb *= row;
    return c * arr[2] * h + l;
}
technique T { pass P { PixelShader = compile ps_2_0 PS(); } }
