; Constant slots named by #defines before the version, as D3D8-era engines kept them.
#define CV_OFFSET   4
#define CV_MATRIX   0

vs.1.1
dcl_position v0
add r0, v0, c[CV_OFFSET]            ; move the vertex
mul r1, r0.x, c[CV_MATRIX + 0]      ; and transform it row by row
mad r1, r0.y, c[CV_MATRIX + 1], r1
mad r1, r0.z, c[CV_MATRIX + 2], r1
add oPos, c[CV_MATRIX + 3], r1
