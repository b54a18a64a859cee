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
    vec2 _163 = _106.xy + (vec2(_77.fx9_RenderTargetSize.z, _77.fx9_RenderTargetSize.w * (-0.984375)) * _106.w);
    vec4 _203 = _106;
    _203.x = _163.x;
    _203.y = _163.y;
    gl_Position = _203;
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
} _52;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _288 = dFdy(v_TEXCOORD0);
    vec2 _359 = (fma((v_TEXCOORD0 - (_288 * 0.0078125)).xy, _52._imageSize, vec2(-0.5)) - _52.cameraIntrinsics.zw) / _52.cameraIntrinsics.xy;
    float _362 = dot(_359, _359);
    vec4 _337 = texture(linearBorderSampler, (fma((_359 * fma(_362, fma(_362, fma(_362, _52.radialDistortion.z, _52.radialDistortion.y), _52.radialDistortion.x), 1.0)) + vec2(fma((2.0 * _52.tangentialDistortion.x) * _359.x, _359.y, _52.tangentialDistortion.y * fma(2.0 * _359.x, _359.x, _362)), fma(_52.tangentialDistortion.x, fma(2.0 * _359.y, _359.y, _362), ((2.0 * _52.tangentialDistortion.y) * _359.x) * _359.y)), _52.cameraIntrinsics.xy, _52.cameraIntrinsics.zw) + vec2(0.5)) / _52._imageSize);
    int _444 = int(_52.fx9_AlphaTest.x);
    if (!((_444 == 0) || (((_444 - 1) & ((1.0 < _52.fx9_AlphaTest.y) ? 1 : ((1.0 == _52.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_337.xyz, 1.0);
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
    vec2 _163 = _106.xy + (vec2(_77.fx9_RenderTargetSize.z, _77.fx9_RenderTargetSize.w * (-0.984375)) * _106.w);
    vec4 _203 = _106;
    _203.x = _163.x;
    _203.y = _163.y;
    gl_Position = _203;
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
} _45;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

mat3 spvWorkaroundRowMajor(mat3 wrap) { return wrap; }

void main()
{
    vec4 _197 = dFdy(v_TEXCOORD0);
    vec3 _253 = spvWorkaroundRowMajor(_45.rectifiedToOriginal) * vec3(fma((v_TEXCOORD0 - (_197 * 0.0078125)).xy, _45._imageSize, vec2(-0.5)), 1.0);
    vec4 _236 = texture(linearBorderSampler, ((_253.xy / vec2(_253.z)) + vec2(0.5)) / _45._imageSize);
    int _271 = int(_45.fx9_AlphaTest.x);
    if (!((_271 == 0) || (((_271 - 1) & ((1.0 < _45.fx9_AlphaTest.y) ? 1 : ((1.0 == _45.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_236.xyz, 1.0);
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
    vec2 _163 = _106.xy + (vec2(_77.fx9_RenderTargetSize.z, _77.fx9_RenderTargetSize.w * (-0.984375)) * _106.w);
    vec4 _203 = _106;
    _203.x = _163.x;
    _203.y = _163.y;
    gl_Position = _203;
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
} _56;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

mat3 spvWorkaroundRowMajor(mat3 wrap) { return wrap; }

void main()
{
    vec3 _377 = spvWorkaroundRowMajor(_56.rectifiedToOriginal) * vec3(fma((v_TEXCOORD0 - (dFdy(v_TEXCOORD0) * 0.0078125)).xy, _56._imageSize, vec2(-0.5)), 1.0);
    vec2 _397 = ((_377.xy / vec2(_377.z)) - _56.cameraIntrinsics.zw) / _56.cameraIntrinsics.xy;
    float _400 = dot(_397, _397);
    vec4 _360 = texture(linearBorderSampler, (fma((_397 * fma(_400, fma(_400, fma(_400, _56.radialDistortion.z, _56.radialDistortion.y), _56.radialDistortion.x), 1.0)) + vec2(fma((2.0 * _56.tangentialDistortion.x) * _397.x, _397.y, _56.tangentialDistortion.y * fma(2.0 * _397.x, _397.x, _400)), fma(_56.tangentialDistortion.x, fma(2.0 * _397.y, _397.y, _400), ((2.0 * _56.tangentialDistortion.y) * _397.x) * _397.y)), _56.cameraIntrinsics.xy, _56.cameraIntrinsics.zw) + vec2(0.5)) / _56._imageSize);
    int _482 = int(_56.fx9_AlphaTest.x);
    if (!((_482 == 0) || (((_482 - 1) & ((1.0 < _56.fx9_AlphaTest.y) ? 1 : ((1.0 == _56.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_360.xyz, 1.0);
}

