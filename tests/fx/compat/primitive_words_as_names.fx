// Geometry-shader primitive words are ordinary names in D3D9 HLSL: a local `point`, a
// parameter `line`, a local `triangle` (glslang's HLSL front end reserves them).
float4x4 WorldViewProj : WORLDVIEWPROJECTION;
void VS(float4 p : POSITION, float3 n : NORMAL, out float4 op : POSITION, out float3 on : TEXCOORD0) {
    op = mul(p, WorldViewProj);
    on = n;
}
float3 remap(float3 line) { return line * 0.5 + 0.5; }
float4 PS(float3 n : TEXCOORD0) : COLOR {
    float3 point = remap(normalize(n));
    float triangle = dot(point, float3(0.3, 0.59, 0.11));
    return float4(point, triangle);
}
technique Names { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
