// Thesis listing 6.1 as printed, after the structs of listings 2.2/4.1 it relies on. The
// parameter list ends in a comma, and the body uses names it never declares.
struct VS_OUTPUT_STD { float4 viewCoordinate : POSITION; float2 texelCoordinate : TEXCOORD0; };
struct PS_OUTPUT_STD { float4 computedValue : COLOR; };
texture inputImage;
sampler inputSampler = sampler_state { Texture = <inputImage>; MinFilter = LINEAR; MagFilter = LINEAR; };

PS_OUTPUT_STD ps_distortion(VS_OUTPUT_STD vertexOutput, uniform float k1,
                                                         uniform float k2,
                                                         uniform float k3,
                                                         uniform float k4,
                                                         ) // expected-error {{expected a parameter after ','}}
{
    PS_OUTPUT_STD pixelOutput;
    float3 m_undist, m_dist;

    r_square = pow(m_undist, 2) + pow(m_undist, 2);

    m_distort.x = (1 + k1 * r_square + k2 * (pow(r_square, 2))
                  + k3 * (pow(r_square, 3))) * m_undist.x;
    m_distort.y = (1 + k1 * r_square + k2 * (pow(r_square, 2))
                  + k3 * (pow(r_square, 3))) * m_undist.y;
    m_distort.z = m_undist.z;

    // perform texture sampling at calculated locations
    float4 sampledTexel = tex2D(inputSampler, float2(m_distort.x, m_distort.y));

    // color the fragment with the calculated distorted pixel's color
    pixelOutput.computedValue.rgb = sampledTexel.rgb;

    return pixelOutput;
}
