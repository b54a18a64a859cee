float4x4 ViewProjection;
struct VSIn { float4 Position : POSITION0; float3 Normal : NORMAL0; };
struct VSOut { float4 Position : POSITION0; float3x3 TangentToWorld : TEXCOORD3; float2 taps[4] : TEXCOORD0; float4 Color : COLOR0; };
VSOut VS(VSIn input, float4x4 instanceTransform : TEXCOORD1, float4 instanceColor : COLOR1)
{
    VSOut o;
    float4 wp = mul(input.Position, transpose(instanceTransform));
    o.Position = mul(wp, ViewProjection);
    o.TangentToWorld = (float3x3)instanceTransform;
    for (int i = 0; i < 4; i++) o.taps[i] = wp.xy + i;
    o.Color = instanceColor;
    return o;
}
float4 PS(VSOut i) : COLOR0
{
    float3 n = mul(float3(0, 0, 1), i.TangentToWorld);
    return i.Color * n.z + float4(i.taps[3], i.taps[0]);
}
technique Instancing { pass P0 { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
