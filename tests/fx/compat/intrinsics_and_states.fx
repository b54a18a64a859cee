// Intrinsics and conversions fxc takes that glslang may not.
float4x4 World : WORLD;
float4x4 ViewProj : VIEWPROJECTION;
float3 LightDir = normalize(float3(1, 1, -1));
texture Layers[2];
sampler2D Layer0 = sampler_state { Texture = <Layers[0]>; };
sampler2D Layer1 = sampler_state { Texture = (Layers[1]); };
struct VS_INPUT { float3 Position : POSITION; float3 Normal : NORMAL; float2 UV : TEXCOORD; float4 Tangent : TANGENT; };
struct VS_OUTPUT { float4 Position : POSITION0; float2 UV : TEXCOORD0; float3 Normal : TEXCOORD1; float Fog : FOG; float4 Diffuse : COLOR; };
float3 lighting(float3 n) { return saturate(dot(n, -LightDir)); }
VS_OUTPUT VS(VS_INPUT i)
{
    VS_OUTPUT o = (VS_OUTPUT)0;
    float4 wp = mul(float4(i.Position, 1), World);
    o.Position = mul(wp, ViewProj);
    o.UV = i.UV;
    o.Normal = mul(i.Normal, World);
    float s, c;
    sincos(wp.x, s, c);
    o.Fog = s * c;
    o.Diffuse.rgb = lighting(o.Normal);
    o.Diffuse.a = 1;
    return o;
}
float3 truncating_return(float4 v) { return v; }
float4 PS(VS_OUTPUT i) : COLOR
{
    float3 t = tex2D(Layer0, i.UV);
    float2 t2 = tex2D(Layer1, i.UV);
    float3 n = truncating_return(float4(i.Normal, 1));
    float3x3 m = (float3x3)World;
    float4 res = float4(t * n + mul(m, t), 1) * i.Diffuse;
    res.rg += t2 * fmod(i.UV.x, 0.5) + log10(2) + exp2(1) + determinant(m);
    int k = (int)res.x;
    res.b += k % 3;
    return res;
}
technique T
{
    pass P0
    {
        VertexShader = compile vs_2_0 VS();
        PixelShader = compile ps_2_0 PS();
        AlphaBlendEnable = TRUE; BlendOp = Add; SrcBlend = One; DestBlend = One;
        ZEnable = FALSE; ColorWriteEnable = 0x0000000F; StencilEnable = true; StencilFunc = Always;
        StencilPass = Replace; StencilRef = 1; CullMode = CW; FillMode = WireFrame;
        DepthBias = 0.0001; SlopeScaleDepthBias = 1.0; ScissorTestEnable = false;
        MultiSampleAntialias = true; SrgbWriteEnable = false; FogEnable = false; Lighting = false;
        LightEnable[0] = true; MaterialDiffuse = {1, 1, 1, 1};
    }
}
technique FixedFunction
{
    pass P0
    {
        Texture[0] = <Layers[0]>;
        ColorOp[0] = SelectArg1;
        ColorArg1[0] = Texture;
    }
}
