; A stand-alone vs_1_1 assembly file, as D3D8/D3D9 samples shipped them.
; c0..c3: the world-view-projection matrix's columns; c4: the colour.
vs_1_1
dcl_position v0
dcl_texcoord0 v1
m4x4 oPos, v0, c0
mov oD0, c4
mov oT0.xy, v1      // texture coordinates
