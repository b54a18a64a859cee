float4x4 WVP : WORLDVIEWPROJECTION;
int Index = 1;
bool UseBlend = true;
float Alpha = 0.5f;
texture Tex;
sampler2D Samp = sampler_state { Texture = (Tex); MinFilter = Anisotropic; MagFilter = Anisotropic; MaxAnisotropy = 4; AddressU = Mirror; AddressV = mirror; };
struct VS_OUT { float4 pos : POSITION; float2 uv : TEXCOORD0; float4 col : COLOR0; };
VS_OUT vs_main(float4 pos : POSITION, float2 uv : TEXCOORD0, float4 col : COLOR0)
{
    VS_OUT o;
    o.pos = mul(pos, WVP);
    o.uv = uv;
    o.col = col;
    return o;
}
float4 ps_plain(VS_OUT i) : COLOR { return tex2D(Samp, i.uv) * i.col; }
float4 ps_tinted(VS_OUT i, uniform float3 tint) : COLOR { return tex2D(Samp, i.uv) * float4(tint, 1); }
VertexShader VS = compile vs_2_0 vs_main();
PixelShader PSArray[3] = { compile ps_2_0 ps_plain(), compile ps_2_0 ps_tinted(float3(1, 0, 0)), compile ps_2_0 ps_tinted(float3(0, 1, 0)) };
technique Indexed
{
    pass P0
    {
        VertexShader = (VS);
        PixelShader = (PSArray[Index]);
        AlphaBlendEnable = (UseBlend);
        SrcBlend = SrcAlpha;
        DestBlend = InvSrcAlpha;
        BlendFactor = 0xffffffff;
        TextureFactor = 0x80808080;
        AlphaRef = (int)(Alpha * 255);
        AlphaFunc = Greater;
        AlphaTestEnable = Alpha > 0.25 ? true : false;
        PointSize = exp(0.0f) * 2;
        PointSize_Min = max(1.0, 0.5);
        FogDensity = sin(0.5) + cos(0.5) + atan2(1, 2) + frac(1.5) + log(2.0) + rsq(4.0);
    }
}
technique Plain
{
    pass P0
    {
        VertexShader = <VS>;
        PixelShader = compile ps_2_0 ps_plain();
        Lighting = false;
        FogEnable = false;
        ZWriteEnable = false;
        ShadeMode = Gouraud;
        DitherEnable = true;
        StencilEnable = false;
        ColorWriteEnable = Red | Green | Blue | Alpha;
        ZFunc = Always;
        FillMode = Solid;
        Sampler[0] = (Samp);
        Texture[0] = <Tex>;
        MinFilter[0] = Linear;
        ColorOp[0] = Modulate;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;
        AlphaOp[0] = SelectArg1;
        AddressU[0] = Clamp;
        WorldTransform[0] = (WVP);
        ViewTransform = (WVP);
        ProjectionTransform = (WVP);
    }
}
