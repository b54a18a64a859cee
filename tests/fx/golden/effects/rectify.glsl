// ==== technique aLive_DistortionCorrection, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    vec4 cameraIntrinsics;
    vec3 radialDistortion;
    vec2 tangentialDistortion;
    layout(row_major) mat3 rectifiedToOriginal;
} _77;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _106 = a_POSITION0;
    vec2 _164 = _106.xy + (vec2(_77.fx9_RenderTargetSize.z, _77.fx9_RenderTargetSize.w * (-0.984375)) * _106.w);
    vec4 _204 = _106;
    _204.x = _164.x;
    _204.y = _164.y;
    gl_Position = _204;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_DistortionCorrection, pass P0: pixel (ps_3_0 ps_distortion)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    vec4 cameraIntrinsics;
    vec3 radialDistortion;
    vec2 tangentialDistortion;
    layout(row_major) mat3 rectifiedToOriginal;
} _50;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _290 = dFdy(v_TEXCOORD0);
    vec2 _361 = (fma((v_TEXCOORD0 - (_290 * 0.0078125)).xy, _50._imageSize, vec2(-0.5)) - _50.cameraIntrinsics.zw) / _50.cameraIntrinsics.xy;
    float _364 = dot(_361, _361);
    vec4 _339 = texture(linearBorderSampler, (fma((_361 * fma(_364, fma(_364, fma(_364, _50.radialDistortion.z, _50.radialDistortion.y), _50.radialDistortion.x), 1.0)) + vec2(fma((2.0 * _50.tangentialDistortion.x) * _361.x, _361.y, _50.tangentialDistortion.y * fma(2.0 * _361.x, _361.x, _364)), fma(_50.tangentialDistortion.x, fma(2.0 * _361.y, _361.y, _364), ((2.0 * _50.tangentialDistortion.y) * _361.x) * _361.y)), _50.cameraIntrinsics.xy, _50.cameraIntrinsics.zw) + vec2(0.5)) / _50._imageSize);
    if (!((_50.fx9_AlphaTest.x == 0.0) || (mod(floor((_50.fx9_AlphaTest.x - 1.0) / ((1.0 < _50.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _50.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_339.xyz, 1.0);
}

// ==== technique aLive_Rectification, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    vec4 cameraIntrinsics;
    vec3 radialDistortion;
    vec2 tangentialDistortion;
    layout(row_major) mat3 rectifiedToOriginal;
} _77;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _106 = a_POSITION0;
    vec2 _164 = _106.xy + (vec2(_77.fx9_RenderTargetSize.z, _77.fx9_RenderTargetSize.w * (-0.984375)) * _106.w);
    vec4 _204 = _106;
    _204.x = _164.x;
    _204.y = _164.y;
    gl_Position = _204;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_Rectification, pass P0: pixel (ps_3_0 ps_rectify)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    vec4 cameraIntrinsics;
    vec3 radialDistortion;
    vec2 tangentialDistortion;
    layout(row_major) mat3 rectifiedToOriginal;
} _43;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

mat3 spvWorkaroundRowMajor(mat3 wrap) { return wrap; }

void main()
{
    vec4 _199 = dFdy(v_TEXCOORD0);
    vec3 _255 = spvWorkaroundRowMajor(_43.rectifiedToOriginal) * vec3(fma((v_TEXCOORD0 - (_199 * 0.0078125)).xy, _43._imageSize, vec2(-0.5)), 1.0);
    vec4 _238 = texture(linearBorderSampler, ((_255.xy / vec2(_255.z)) + vec2(0.5)) / _43._imageSize);
    if (!((_43.fx9_AlphaTest.x == 0.0) || (mod(floor((_43.fx9_AlphaTest.x - 1.0) / ((1.0 < _43.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _43.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_238.xyz, 1.0);
}

// ==== technique aLive_UndistortRectify, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    vec4 cameraIntrinsics;
    vec3 radialDistortion;
    vec2 tangentialDistortion;
    layout(row_major) mat3 rectifiedToOriginal;
} _77;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _106 = a_POSITION0;
    vec2 _164 = _106.xy + (vec2(_77.fx9_RenderTargetSize.z, _77.fx9_RenderTargetSize.w * (-0.984375)) * _106.w);
    vec4 _204 = _106;
    _204.x = _164.x;
    _204.y = _164.y;
    gl_Position = _204;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_UndistortRectify, pass P0: pixel (ps_3_0 ps_undistortRectify)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    vec4 cameraIntrinsics;
    vec3 radialDistortion;
    vec2 tangentialDistortion;
    layout(row_major) mat3 rectifiedToOriginal;
} _54;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

mat3 spvWorkaroundRowMajor(mat3 wrap) { return wrap; }

void main()
{
    vec3 _379 = spvWorkaroundRowMajor(_54.rectifiedToOriginal) * vec3(fma((v_TEXCOORD0 - (dFdy(v_TEXCOORD0) * 0.0078125)).xy, _54._imageSize, vec2(-0.5)), 1.0);
    vec2 _399 = ((_379.xy / vec2(_379.z)) - _54.cameraIntrinsics.zw) / _54.cameraIntrinsics.xy;
    float _402 = dot(_399, _399);
    vec4 _362 = texture(linearBorderSampler, (fma((_399 * fma(_402, fma(_402, fma(_402, _54.radialDistortion.z, _54.radialDistortion.y), _54.radialDistortion.x), 1.0)) + vec2(fma((2.0 * _54.tangentialDistortion.x) * _399.x, _399.y, _54.tangentialDistortion.y * fma(2.0 * _399.x, _399.x, _402)), fma(_54.tangentialDistortion.x, fma(2.0 * _399.y, _399.y, _402), ((2.0 * _54.tangentialDistortion.y) * _399.x) * _399.y)), _54.cameraIntrinsics.xy, _54.cameraIntrinsics.zw) + vec2(0.5)) / _54._imageSize);
    if (!((_54.fx9_AlphaTest.x == 0.0) || (mod(floor((_54.fx9_AlphaTest.x - 1.0) / ((1.0 < _54.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _54.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_362.xyz, 1.0);
}

// ==== technique aLive_MapRectify, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    vec4 cameraIntrinsics;
    vec3 radialDistortion;
    vec2 tangentialDistortion;
    layout(row_major) mat3 rectifiedToOriginal;
} _77;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _106 = a_POSITION0;
    vec2 _164 = _106.xy + (vec2(_77.fx9_RenderTargetSize.z, _77.fx9_RenderTargetSize.w * (-0.984375)) * _106.w);
    vec4 _204 = _106;
    _204.x = _164.x;
    _204.y = _164.y;
    gl_Position = _204;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_MapRectify, pass P0: pixel (ps_3_0 ps_remap)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    vec4 cameraIntrinsics;
    vec3 radialDistortion;
    vec2 tangentialDistortion;
    layout(row_major) mat3 rectifiedToOriginal;
} _38;

layout(binding = 2) uniform sampler2D backwardMapSampler;
layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _169 = dFdy(v_TEXCOORD0);
    vec4 _193 = texture(backwardMapSampler, (v_TEXCOORD0 - (_169 * 0.0078125)).xy);
    vec4 _202 = texture(linearBorderSampler, (_193.xy + vec2(0.5)) / _38._imageSize);
    if (!((_38.fx9_AlphaTest.x == 0.0) || (mod(floor((_38.fx9_AlphaTest.x - 1.0) / ((1.0 < _38.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _38.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_202.xyz, 1.0);
}

