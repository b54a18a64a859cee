// Listing 6.1 with the trailing comma removed: now the HLSL compiler sees the body, which
// assigns to r_square and m_distort without declaring them.
struct VS_OUTPUT_STD { float4 viewCoordinate : POSITION; float2 texelCoordinate : TEXCOORD0; };
struct PS_OUTPUT_STD { float4 computedValue : COLOR; };
texture inputImage;
sampler inputSampler = sampler_state { Texture = <inputImage>; MinFilter = LINEAR; MagFilter = LINEAR; };
VS_OUTPUT_STD vs_std(float4 p : POSITION, float2 t : TEXCOORD0) { VS_OUTPUT_STD o; o.viewCoordinate = p; o.texelCoordinate = t; return o; }

PS_OUTPUT_STD ps_distortion(VS_OUTPUT_STD vertexOutput, uniform float k1,
                                                         uniform float k2,
                                                         uniform float k3,
                                                         uniform float k4)
{
    PS_OUTPUT_STD pixelOutput;
    float3 m_undist, m_dist;
    r_square = pow(m_undist, 2) + pow(m_undist, 2); // expected-error {{'r_square': unknown variable}}
    pixelOutput.computedValue = float4(m_undist, 1);
    return pixelOutput;
}
technique T { pass P { VertexShader = compile vs_3_0 vs_std(); PixelShader = compile ps_3_0 ps_distortion(0.1, 0.01, 0.001, 0); } }
