matrix World;
matrix<float, 4, 4> View;
matrix<float, 4, 3> Bones[4];
vector LightDir = {0, 0, 1, 0};
vector<float, 3> Tint = {1, 1, 1};
half4 HalfColor = {1, 0.5, 0.25, 1};
double Exposure = 1.0;
dword Flags = 0x3;
uint Count = 2;
int  Mode = 1;
string Description = "types test";
typedef float4 color4;
typedef vector<float, 2> vec2;
color4 Ambient = {0.1, 0.1, 0.1, 1};
texture2D Tex2;
Texture3D Vol;
textureCUBE Cube;
sampler2D S2 = sampler_state { Texture = <Tex2>; };
sampler3D S3 = sampler_state { Texture = <Vol>; };
samplerCUBE SC = sampler_state { Texture = <Cube>; };
struct VSIn { float4 Pos : POSITION; float4 Idx : BLENDINDICES; float3 N : NORMAL; };
struct VSOut { float4 Pos : POSITION; half4 Col : COLOR0; vec2 uv : TEXCOORD0; };
VSOut VS(VSIn i)
{
    VSOut o;
    float3 skinned = mul(i.Pos, Bones[(int)i.Idx.x]);
    o.Pos = mul(mul(float4(skinned, 1), World), View);
    o.Col = HalfColor * max(0, dot(i.N, LightDir.xyz)) * (half)Exposure + Ambient;
    o.uv = i.Pos.xy;
    return o;
}
half4 PS(VSOut i) : COLOR
{
    half4 c = i.Col * tex2D(S2, i.uv) * float4(Tint, 1);
    c += tex3D(S3, float3(i.uv, 0.5)) * (Flags & 1) + texCUBE(SC, float3(i.uv, 1)) * Count * Mode;
    return c;
}
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
