struct test_struct { float3 fv_1; float fv_2; float4 fv_3; };
struct test_struct_outer { test_struct inner; int n; };
shared float Shared_Param = 1.5;
struct { float e; } AnonStruct;
test_struct TS1 = {{1, 2, 3}, 4, {5, 6, 7, 8}};
test_struct TS2[2] = {{{1, 2, 3}, 4, {5, 6, 7, 8}}, {{9, 10, 11}, 12, {13, 14, 15, 16}}};
int IntArray[3] = {0101, 2, 3};
float4 fvec < test_struct ann = {{1, 2, 3}, 4, {5, 6, 7, 8}}; string s = "x"; > = {1, 2, 3, 4};
VertexShader VSArr[2] = { NULL, compile vs_3_sw VS_Main() };
float4 VS_Main(float4 p : POSITION) : POSITION { return p * TS1.fv_2 + TS2[1].fv_3 + AnonStruct.e; }
float4 PS_Main() : COLOR { return fvec * Shared_Param; }
technique tech0
{
    pass p0
    {
        VertexShader = compile vs_3_0 VS_Main();
        PixelShader = compile ps_3_0 PS_Main();
        PointScale_A = TS2[0].fv_2;
        FogStart = TS1.fv_1.y;
        PointSize = IntArray[1];
    }
}
