float4x4 WorldViewProj : register(c0);
struct VS_OUT { float4 pos : POSITION; float4 color : COLOR0; };
VS_OUT VSMain(float4 pos : POSITION, float4 color : COLOR0) { VS_OUT o; o.pos = mul(pos, WorldViewProj); o.color = color; return o; }
