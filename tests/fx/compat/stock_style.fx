// An effect in the style of XNA/MonoGame's stock effects, through portability macros.
#include "inc2/Macros.fxh"
DECLARE_TEXTURE(Texture, 0);
BEGIN_CONSTANTS
    float4 DiffuseColor     _vs(c0)  _cb(c0);
    float3 FogColor         _ps(c0)  _cb(c1);
    float4 FogVector        _vs(c5)  _cb(c2);
MATRIX_CONSTANTS
    float4x4 WorldViewProj  _vs(c1)  _cb(c0);
END_CONSTANTS
struct VSInput { float4 Position : SV_Position; float2 TexCoord : TEXCOORD0; };
struct VSOutput { float4 PositionPS : SV_Position; float4 Diffuse : COLOR0; float4 Specular : COLOR1; float2 TexCoord : TEXCOORD0; };
VSOutput VSBasic(VSInput vin)
{
    VSOutput vout;
    vout.PositionPS = mul(vin.Position, WorldViewProj);
    vout.Diffuse = DiffuseColor;
    vout.Specular = float4(0, 0, 0, saturate(dot(vin.Position, FogVector)));
    vout.TexCoord = vin.TexCoord;
    return vout;
}
float4 PSBasic(VSOutput pin) : SV_Target0
{
    float4 color = SAMPLE_TEXTURE(Texture, pin.TexCoord) * pin.Diffuse;
    color.rgb = lerp(color.rgb, FogColor * color.a, pin.Specular.w);
    return color;
}
TECHNIQUE(BasicEffect_Texture, VSBasic, PSBasic);
