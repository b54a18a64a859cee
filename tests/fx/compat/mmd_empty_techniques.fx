// MikuMikuEffect habits: MMDPass technique annotations, bool shader arguments, and the empty
// edge and shadow techniques that switch MMD's own passes off.
float4x4 WorldViewProjMatrix : WORLDVIEWPROJECTION;
float3 LightDirection : DIRECTION < string Object = "Light"; >;
float4 MaterialDiffuse : DIFFUSE < string Object = "Geometry"; >;
texture ObjectTexture : MATERIALTEXTURE;
sampler ObjTexSampler = sampler_state { texture = <ObjectTexture>; MINFILTER = LINEAR; MAGFILTER = LINEAR; };
bool use_texture;
struct VS_OUTPUT { float4 Pos : POSITION; float2 Tex : TEXCOORD1; float3 Normal : TEXCOORD2; };
VS_OUTPUT Basic_VS(float4 Pos : POSITION, float3 Normal : NORMAL, float2 Tex : TEXCOORD0, uniform bool useTexture, uniform bool useSphereMap) {
  VS_OUTPUT Out = (VS_OUTPUT)0; Out.Pos = mul(Pos, WorldViewProjMatrix); Out.Normal = Normal; Out.Tex = Tex; return Out; }
float4 Basic_PS(VS_OUTPUT IN, uniform bool useTexture) : COLOR0 { float4 Color = MaterialDiffuse * saturate(dot(IN.Normal, -LightDirection)); if (useTexture) Color *= tex2D(ObjTexSampler, IN.Tex); return Color; }
technique MainTec0 < string MMDPass = "object"; bool UseTexture = false; > {
  pass DrawObject { VertexShader = compile vs_2_0 Basic_VS(false, false); PixelShader = compile ps_2_0 Basic_PS(false); } }
technique MainTec1 < string MMDPass = "object"; bool UseTexture = true; > {
  pass DrawObject { VertexShader = compile vs_2_0 Basic_VS(true, false); PixelShader = compile ps_2_0 Basic_PS(true); } }
technique EdgeTec < string MMDPass = "edge"; > { }
technique ShadowTec < string MMDPass = "shadow"; > { }
