// One file for both APIs, as many D3D10-era samples ship: a technique10 and a D3D9 technique.
float4x4 WorldViewProj;
Texture2D Tex;
SamplerState Linear { Filter = MIN_MAG_MIP_LINEAR; AddressU = Wrap; AddressV = Wrap; };
sampler2D Tex9 = sampler_state { Texture = <Tex>; MinFilter = Linear; MagFilter = Linear; };
struct VSOut { float4 pos : SV_POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = mul(p, WorldViewProj); o.uv = uv; return o; }
float4 PS10(VSOut i) : SV_Target { return Tex.Sample(Linear, i.uv); }
float4 PS9(VSOut i) : COLOR0 { return tex2D(Tex9, i.uv); }
technique10 Render10
{
    pass P0
    {
        SetGeometryShader( 0 );
        SetVertexShader( CompileShader( vs_4_0, VS() ) );
        SetPixelShader( CompileShader( ps_4_0, PS10() ) );
    }
}
technique Render9
{
    pass
    {
        VertexShader = compile vs_2_0 VS();
        PixelShader = compile ps_2_0 PS9();
    }
}
