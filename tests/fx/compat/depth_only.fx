float4x4 WorldViewProj;
float4 VS(float4 p : POSITION) : POSITION { return mul(p, WorldViewProj); }
void VSColor(float4 p : POSITION, float4 c : COLOR0, out float4 op : POSITION, out float4 oc : COLOR0) { op = mul(p, WorldViewProj); oc = c; }
technique DepthOnly { pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = NULL; ColorWriteEnable = 0; ZEnable = true; ZWriteEnable = true; } }
technique VertexColor { pass P0 { VertexShader = compile vs_2_0 VSColor(); PixelShader = null; } }
