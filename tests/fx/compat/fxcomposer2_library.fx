// FX Composer 2 shader-library habits: an angle-bracket include with a backslash, a macro
// that declares a render target and its sampler, typedef-like QUAD_REAL macros, string
// annotations from macros in parentheses, D3D10 filter spellings in a D3D9 sampler, and a
// technique10 twin with state objects beside the D3D9 technique.
#define LIGHT_COORDS "World"
#include <include\\Quad.fxh>
float Script : STANDARDSGLOBAL < string UIWidget = "none"; string ScriptClass = "object"; string ScriptOrder = "standard"; string ScriptOutput = "color"; string Script = "Technique=Technique?Main:Main10;"; > = 0.8;
float4x4 gWorldITXf : WorldInverseTranspose < string UIWidget = "None"; >;
float4x4 gWvpXf : WorldViewProjection < string UIWidget = "None"; >;
float4x4 gWorldXf : World < string UIWidget = "None"; >;
float4x4 gViewIXf : ViewInverse < string UIWidget = "None"; >;
float3 gLamp0Pos : POSITION < string Object = "PointLight0"; string UIName = "Lamp 0 Position"; string Space = (LIGHT_COORDS); > = {-0.5f, 2.0f, 1.25f};
float3 gLamp0Color : SPECULAR < string UIName = "Lamp 0"; string Object = "Pointlight0"; string UIWidget = "Color"; > = {1.0f, 1.0f, 1.0f};
float3 gSurfaceColor : DIFFUSE < string UIName = "Surface"; string UIWidget = "Color"; > = {1, 1, 1};
texture gColorTexture : DIFFUSE < string ResourceName = "default_color.dds"; string UIName = "Diffuse Texture"; string ResourceType = "2D"; >;
sampler2D gColorSampler = sampler_state { Texture = <gColorTexture>; FILTER = MIN_MAG_MIP_LINEAR; AddressU = Wrap; AddressV = Wrap; };
DECLARE_QUAD_TEX(SceneTexture, SceneSampler, "A8R8G8B8")
QUAD_REAL2 QuadTexelOffsets = {0.5, 0.5};
#ifdef _XSI_
#error no
#endif
struct appdata { float3 Position : POSITION; float4 UV : TEXCOORD0; float4 Normal : NORMAL; };
struct vertexOutput { float4 HPosition : POSITION; float2 UV : TEXCOORD0; float3 LightVec : TEXCOORD1; float3 WorldNormal : TEXCOORD2; };
vertexOutput std_VS(appdata IN, uniform float4x4 WorldITXf, uniform float4x4 WorldXf, uniform float4x4 ViewIXf, uniform float4x4 WvpXf, uniform float3 LampPos) {
  vertexOutput OUT = (vertexOutput)0; OUT.WorldNormal = mul(IN.Normal, WorldITXf).xyz; float4 Po = float4(IN.Position.xyz, 1); float3 Pw = mul(Po, WorldXf).xyz;
  OUT.LightVec = (LampPos - Pw); OUT.UV = IN.UV.xy; OUT.HPosition = mul(Po, WvpXf); return OUT; }
float4 blinn_PS(vertexOutput IN, uniform float3 SurfaceColor, uniform sampler2D ColorSampler, uniform float3 LampColor) : COLOR {
  float3 Ln = normalize(IN.LightVec); float3 Nn = normalize(IN.WorldNormal); float ldn = max(dot(Ln, Nn), 0);
  return float4(SurfaceColor * tex2D(ColorSampler, IN.UV).rgb * LampColor * ldn, 1); }
QUAD_REAL4 post_PS(QuadVertexOutput IN, uniform sampler2D Samp) : COLOR { return tex2D(Samp, IN.UV); }
RasterizerState DisableCulling { CullMode = NONE; };
DepthStencilState DepthEnabling { DepthEnable = TRUE; };
BlendState DisableBlend { BlendEnable[0] = FALSE; };
technique Main < string Script = "Pass=p0;"; > {
  pass p0 < string Script = "Draw=geometry;"; > {
    VertexShader = compile vs_3_0 std_VS(gWorldITXf, gWorldXf, gViewIXf, gWvpXf, gLamp0Pos);
    ZEnable = true; ZWriteEnable = true; ZFunc = LessEqual; AlphaBlendEnable = false; CullMode = None;
    PixelShader = compile ps_3_0 blinn_PS(gSurfaceColor, gColorSampler, gLamp0Color); }
  pass post < string Script = "RenderColorTarget0=;" "Draw=Buffer;"; > {
    VertexShader = compile vs_3_0 ScreenQuadVS2(QuadTexelOffsets); cullmode = none; ZEnable = false;
    PixelShader = compile ps_3_0 post_PS(SceneSampler); } }
technique10 Main10 < string Script = "Pass=p0;"; > {
  pass p0 < string Script = "Draw=geometry;"; > {
    SetVertexShader( CompileShader( vs_4_0, std_VS(gWorldITXf,gWorldXf, gViewIXf,gWvpXf, gLamp0Pos) ) );
    SetGeometryShader( NULL );
    SetPixelShader( CompileShader( ps_4_0, blinn_PS(gSurfaceColor, gColorSampler, gLamp0Color) ) );
    SetRasterizerState(DisableCulling); SetDepthStencilState(DepthEnabling, 0); SetBlendState(DisableBlend, float4( 0.0f, 0.0f, 0.0f, 0.0f ), 0xFFFFFFFF); } }
