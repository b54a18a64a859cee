// A stand-alone pixel shader in the Torque / OGRE style: the constants and samplers are
// uniform parameters of the entry point, bound by register.
struct ConnectData
{
    float2 texCoord : TEXCOORD0;
    float4 lum      : COLOR0;
    float4 fogCoord : TEXCOORD1;
};

float4 main(ConnectData IN,
            uniform sampler2D diffuseMap : register(S0),
            uniform sampler2D fogMap     : register(S1),
            uniform float4    ambient    : register(C1),
            uniform float     fogDensity = 0.5) : COLOR
{
    float4 colour = tex2D(diffuseMap, IN.texCoord) * (IN.lum + ambient);
    return lerp(colour, tex2D(fogMap, IN.fogCoord.xy), IN.fogCoord.z * fogDensity);
}
