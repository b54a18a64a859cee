float4x4 WorldViewProj;
float4x4 World;
texture DiffuseTex;
sampler DiffuseSampler = sampler_state { Texture = <DiffuseTex>; MINFILTER = LINEAR; MAGFILTER = LINEAR; };
struct VSO { float4 pos : POSITION; float2 uv : TEXCOORD0; float3 n : TEXCOORD1; float2 depth : TEXCOORD2; };
VSO VS(float4 pos : POSITION, float3 n : NORMAL, float2 uv : TEXCOORD0)
{
    VSO o;
    o.pos = mul(pos, WorldViewProj);
    o.uv = uv;
    o.n = mul(n, (float3x3)World);
    o.depth = o.pos.zw;
    return o;
}
struct PSO { float4 color : COLOR0; float4 normal : COLOR1; float4 depth : COLOR2; float z : DEPTH; };
PSO PS(VSO i)
{
    PSO o;
    o.color = tex2D(DiffuseSampler, i.uv);
    o.normal = float4(normalize(i.n) * 0.5 + 0.5, 1);
    o.depth = i.depth.x / i.depth.y;
    o.z = i.depth.x / i.depth.y;
    return o;
}
void PS2(VSO i, out float4 c0 : COLOR0, out float4 c1 : COLOR1) { c0 = tex2Dproj(DiffuseSampler, float4(i.uv, 0, 1)); c1 = tex2Dbias(DiffuseSampler, float4(i.uv, 0, -1)) + tex2Dlod(DiffuseSampler, float4(i.uv, 0, 2)) + tex2Dgrad(DiffuseSampler, i.uv, ddx(i.uv), ddy(i.uv)); }
technique GBuffer
{
    pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); CullMode = CCW; }
    pass P1 { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS2(); }
}
