// MikuMikuEffect accessory style: statics read from the world matrix by multi-component matrix
// swizzles (the offset, the scale of an axis, a pair of axes), and two techniques of one name
// that MME tells apart by their annotations.
float4x4 WorldMatrix : WORLD;
float4x4 ViewProjMatrix : VIEWPROJECTION;
static float3 AcsOffset = WorldMatrix._41_42_43;
static float AcsScale = length(WorldMatrix._11_12_13) * 0.1;
static float3 AcsAxes[2] = { WorldMatrix._11_12_13, WorldMatrix._m20_m21_m22 };
static const float4x4 Fixed = { 1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0.25, 0.5, 0, 1 };
static float2 FixedShift = Fixed._41_42;
float4 VS_Object(float4 p : POSITION) : POSITION {
    return mul(float4(p.xyz * AcsScale + AcsOffset + AcsAxes[1] * 0.01, 1), ViewProjMatrix);
}
float4 PS_Plain() : COLOR { return float4(FixedShift, AcsAxes[0].x, 1); }
float4 PS_Textured() : COLOR { return float4(AcsOffset * 0.01, 1); }
technique MainTec < string MMDPass = "object"; bool UseTexture = false; > {
    pass DrawObject { VertexShader = compile vs_2_0 VS_Object(); PixelShader = compile ps_2_0 PS_Plain(); }
}
technique MainTec < string MMDPass = "object"; bool UseTexture = true; > {
    pass DrawObject { VertexShader = compile vs_2_0 VS_Object(); PixelShader = compile ps_2_0 PS_Textured(); }
}
