// A screen-quad header in the style of FX Composer 2 shader-library includes.
#ifndef _QUAD_FXH
#define _QUAD_FXH
#define QUAD_REAL half
#define QUAD_REAL2 half2
#define QUAD_REAL4 half4
#define QUAD_REAL3 half3
#define DECLARE_QUAD_TEX(TexName, SampName, PixFmt) \
texture TexName : RENDERCOLORTARGET < float2 ViewPortRatio = {1.0, 1.0}; int MipLevels = 1; string Format = PixFmt ; string UIWidget = "None"; >; \
sampler2D SampName = sampler_state { texture = <TexName>; AddressU = Clamp; AddressV = Clamp; Filter = MIN_MAG_LINEAR_MIP_POINT; };
QUAD_REAL2 QuadScreenSize : VIEWPORTPIXELSIZE < string UIName = "Screen Size"; string UIWidget = "None"; >;
struct QuadVertexOutput { QUAD_REAL4 Position : POSITION; QUAD_REAL2 UV : TEXCOORD0; };
QuadVertexOutput ScreenQuadVS2(QUAD_REAL3 Position : POSITION, QUAD_REAL3 TexCoord : TEXCOORD0, uniform QUAD_REAL2 TexelOffsets) {
  QuadVertexOutput OUT; OUT.Position = QUAD_REAL4(Position, 1); OUT.UV = QUAD_REAL2(TexCoord.xy + TexelOffsets); return OUT; }
#endif
