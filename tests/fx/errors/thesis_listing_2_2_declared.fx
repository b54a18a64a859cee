// Thesis listing 2.2 with the structs it names declared: what remains is the sampler spelled
// with a capital I (InputSampler), which HLSL, being case-sensitive, does not find.
struct VS_OUTPUT
{
    float4 viewCoordinate : POSITION;
    float2 texelCoordinate : TEXCOORD0;
};
struct PS_OUTPUT
{
    float4 computedValue : COLOR;
};
texture inputImage;
sampler inputSampler = sampler_state { Texture = <inputImage>; MinFilter = LINEAR; MagFilter = LINEAR; };
VS_OUTPUT vs_std(float4 p : POSITION, float2 t : TEXCOORD0) { VS_OUTPUT o; o.viewCoordinate = p; o.texelCoordinate = t; return o; }
PS_OUTPUT ps_std(VS_OUTPUT vertexOutput)
{
    PS_OUTPUT pixelOutput;
    float4 sampledTexel = tex2D(InputSampler, vertexOutput.texelCoordinate); // expected-error {{'InputSampler': unknown variable}}
    pixelOutput.computedValue.rgba = sampledTexel.rgba;
    return pixelOutput;
}
technique Example { pass P0 { VertexShader = compile vs_3_0 vs_std(); PixelShader = compile ps_3_0 ps_std(); } }
