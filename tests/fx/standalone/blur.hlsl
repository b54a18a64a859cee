// A stand-alone ps_2_0 shader as fxc /T ps_2_0 /E main compiles it.
sampler2D input : register(s0);
float4 offsets[4] : register(c0);
float4 main(float2 uv : TEXCOORD0) : COLOR0
{
    float4 c = 0;
    for (int i = 0; i < 4; i++) c += tex2D(input, uv + offsets[i].xy);
    return c * 0.25;
}
