// DirectX SDK sample habits: the SAS global with an int3 annotation, SasBindAddress strings,
// a ModelData string with escaped backslashes, out-parameter vertex shaders.
int sas : SasGlobal < bool SasUiVisible = false; int3 SasVersion = {1, 0, 1}; >;
float3 g_vLightDir : Direction < string SasBindAddress = "Sas.DirectionalLight[0].Direction"; string SasUiLabel = "Light"; string SasUiControl = "Direction"; > = normalize(float3(-1, 1, -1));
float4 g_vDiff < string SasUiLabel = "Diffuse"; string SasUiControl = "ColorPicker"; > = float4(1, 1, 1, 1);
float4x4 g_mWorld : World < string SasBindAddress = "Sas.Skeleton.MeshToJointToWorld[0]"; >;
float4x4 g_mWVP : WorldViewProjection;
string Model : ModelData = "..\\..\\media\\sphere.x";
texture g_txScene : Diffuse < string ResourceName = "..\\misc\\flyer.dds"; >;
sampler2D g_samScene = sampler_state { Texture = <g_txScene>; MinFilter = Linear; MagFilter = Linear; MipFilter = Linear; };
void VS(float4 vPos : POSITION, float3 vNormal : NORMAL, float2 vTex : TEXCOORD0, out float4 oPos : POSITION, out float4 oDiff : COLOR0, out float2 oTex : TEXCOORD0) {
  oPos = mul(vPos, g_mWVP); float3 n = normalize(mul(vNormal, (float3x3)g_mWorld)); oDiff = g_vDiff * max(0, dot(n, g_vLightDir)); oTex = vTex; }
float4 PS(float4 Diff : COLOR0, float2 Tex : TEXCOORD0) : COLOR0 { return tex2D(g_samScene, Tex) * Diff; }
technique RenderScene { pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
