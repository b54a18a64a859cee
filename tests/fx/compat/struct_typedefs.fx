// One struct under several names, as shared headers alias their interface structs
// (typedef VS_OUTPUT PS_INPUT;), used in entry-point signatures and locals.
struct Interpolants { float4 pos : POSITION; float2 uv : TEXCOORD0; float4 tint : COLOR0; };
typedef Interpolants VertexToPixel;
typedef Interpolants PixelInput;
texture Image;
sampler ImageSampler = sampler_state { Texture = <Image>; MinFilter = LINEAR; MagFilter = LINEAR; };
VertexToPixel VS(float4 p : POSITION, float2 uv : TEXCOORD0) {
    VertexToPixel o = (VertexToPixel)0;
    o.pos = p;
    o.uv = uv;
    o.tint = float4(1, 0.5, 0.25, 1);
    return o;
}
float4 PS(PixelInput i) : COLOR { return tex2D(ImageSampler, i.uv) * i.tint; }
technique Aliased { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
