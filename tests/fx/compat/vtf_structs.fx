struct Light { float3 Direction; float4 Color; float Intensity; };
Light Lights[3];
Light KeyLight = { {0, 0, 1}, {1, 1, 1, 1}, 2.0 };
int LightCount = 2;
float4x4 WorldViewProj;
texture HeightMap;
sampler HeightSampler = sampler_state { Texture = <HeightMap>; MinFilter = Point; MagFilter = Point; MipFilter = None; };
struct VSOut { float4 Pos : POSITION; float3 N : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float3 n : NORMAL, float2 uv : TEXCOORD0)
{
    VSOut o;
    float h = tex2Dlod(HeightSampler, float4(uv, 0, 0)).r;
    o.Pos = mul(p + float4(0, h, 0, 0), WorldViewProj);
    o.N = n;
    return o;
}
float4 PS(VSOut i) : COLOR
{
    float4 c = KeyLight.Color * saturate(dot(i.N, KeyLight.Direction)) * KeyLight.Intensity;
    for (int k = 0; k < LightCount; k++)
        c += Lights[k].Color * saturate(dot(i.N, Lights[k].Direction)) * Lights[k].Intensity;
    return c;
}
technique VertexTextureFetch { pass P0 { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
