// Shared by the fixtures: a quad vertex shader and a sampler.
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv; return o; }
texture tex;
sampler s = sampler_state { Texture = <tex>; };
