#define NUM_TAPS 8
#define HALF (NUM_TAPS / 2)
static const int N = 13;
static const int M = N - 3;
float2 taps[N];
float weights[NUM_TAPS] < string UIName = "weights"; > = {0.1, 0.2, 0.3, 0.4, 0.4, 0.3, 0.2, 0.1};
float more[HALF * 2 + 1];
float w2[] = {0.25, 0.5, 0.25};
static const float kern[] = {1, 2, 1};
float4 colors[2] = { {1,0,0,1}, {0,1,0,1} };
float extra[M];
texture tex;
sampler s = sampler_state { texture = <tex>; };
float4 PS(float2 uv : TEXCOORD0) : COLOR
{
    float4 c = 0;
    for (int i = 0; i < N; ++i) c += tex2D(s, uv + taps[i]) * (i < NUM_TAPS ? weights[i] : 0);
    for (int j = 0; j < 3; ++j) c += w2[j] * kern[j] * more[j] * extra[j];
    return c + colors[1];
}
technique T { pass P { PixelShader = compile ps_3_0 PS(); } }
