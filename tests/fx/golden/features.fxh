// Included by features.fx: macros used inside technique blocks, a shared struct.
#define PROFILE_VS vs_3_0
#define PROFILE_PS ps_3_0
#define QUAD_VS compile PROFILE_VS vsQuad()
struct QuadOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
