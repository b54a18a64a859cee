// D3D10 state objects in effects (`RasterizerState`, `DepthStencilState`, `BlendState`, set in a
// technique10 pass with SetRasterizerState(r), SetDepthStencilState(d, ref) and
// SetBlendState(b, factor, mask)), lowered to the D3D9 render states the rest of fx9 knows:
//
//   CullMode = BACK (FrontCounterClockwise = FALSE)  -> CullMode = CCW
//   DepthEnable / DepthWriteMask / DepthFunc          -> ZEnable / ZWriteEnable / ZFunc
//   FrontFace* / BackFace* stencil                    -> Stencil* / CCW_Stencil*, two-sided
//   BlendEnable[0], SrcBlend, ..., BlendOpAlpha       -> AlphaBlendEnable, ..., separate alpha
//   RenderTargetWriteMask[i]                          -> ColorWriteEnable, ColorWriteEnable1..3
//   DepthBias (integer units)                         -> DepthBias / 2^24 (a 24-bit depth buffer)
//
// Setting an object sets every field of its kind, as D3D10 does: fields the object leaves out
// take D3D10's defaults. A NULL object means all defaults.
#pragma once

#include "fx/ast.h"
#include "fx/diagnostics.h"

namespace fx {

// Replaces each SetRasterizerState / SetDepthStencilState / SetBlendState in a pass with the D3D9
// states it stands for; unknown objects, fields and values are errors (call after parsing).
void lower_state_objects(Effect& effect, Diagnostics& diags);

}  // namespace fx
