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
