float4x4 WorldViewProj;
teXture DiffuseMap;
Sampler DiffuseSampler = Sampler_State
{
    Texture = <DiffuseMap>;
    MinFilter = LINEAR;
    MagFilter = linear;
    AddressU = wrap;
};
VertexShader vsNull = NULL;
float4 VSMain(float4 p : POSITION, inout float2 uv : TEXCOORD0) : POSITION { return mul(p, WorldViewProj); }
float4 PSMain(float2 uv : TEXCOORD0) : COLOR { return tex2D(DiffuseSampler, uv); }
TECHNIQUE UpperCase
{
    PASS P0
    {
        verteXshadeR = compile vs_2_0 VSMain();
        PIXELSHADER = compile ps_2_0 PSMain();
        CULLMODE = NONE;
        zenable = TRUE;
    }
}
tEchnique MixedCase
{
    pass P0
    {
        VertexShader = null;
        PixelShader = compile ps_2_0 PSMain();
    }
    pass P1
    {
        VertexShader = compile vs_2_0 VSMain();
        PixelShader = 0;
    }
}
// D3D9 HLSL's other case-insensitive keywords: XNA-era files write Matrix (and VECTOR), and asm.
Matrix Rotation;
float4 VSOtherCase(float4 p : POSITION) : POSITION { Matrix m = Rotation; VECTOR v = mul(p, m); return v; }
technique OtherKeywords
{
    pass P0
    {
        VertexShader = compile vs_2_0 VSOtherCase();
        PixelShader = ASM { ps_2_0 mov oC0, c0 };
    }
}
