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
    vec2 _350 = (fma(v_TEXCOORD0.xy, _52._imageSize, vec2(-0.5)) - _52.cameraIntrinsics.zw) / _52.cameraIntrinsics.xy;
    float _353 = dot(_350, _350);
    vec4 _328 = texture(linearBorderSampler, (fma((_350 * fma(_353, fma(_353, fma(_353, _52.radialDistortion.z, _52.radialDistortion.y), _52.radialDistortion.x), 1.0)) + vec2(fma((2.0 * _52.tangentialDistortion.x) * _350.x, _350.y, _52.tangentialDistortion.y * fma(2.0 * _350.x, _350.x, _353)), fma(_52.tangentialDistortion.x, fma(2.0 * _350.y, _350.y, _353), ((2.0 * _52.tangentialDistortion.y) * _350.x) * _350.y)), _52.cameraIntrinsics.xy, _52.cameraIntrinsics.zw) + vec2(0.5)) / _52._imageSize);
    int _435 = int(_52.fx9_AlphaTest.x);
    if (!((_435 == 0) || (((_435 - 1) & ((1.0 < _52.fx9_AlphaTest.y) ? 1 : ((1.0 == _52.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_328.xyz, 1.0);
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
    vec3 _244 = spvWorkaroundRowMajor(_45.rectifiedToOriginal) * vec3(fma(v_TEXCOORD0.xy, _45._imageSize, vec2(-0.5)), 1.0);
    vec4 _227 = texture(linearBorderSampler, ((_244.xy / vec2(_244.z)) + vec2(0.5)) / _45._imageSize);
    int _262 = int(_45.fx9_AlphaTest.x);
    if (!((_262 == 0) || (((_262 - 1) & ((1.0 < _45.fx9_AlphaTest.y) ? 1 : ((1.0 == _45.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_227.xyz, 1.0);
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
    vec3 _368 = spvWorkaroundRowMajor(_56.rectifiedToOriginal) * vec3(fma(v_TEXCOORD0.xy, _56._imageSize, vec2(-0.5)), 1.0);
    vec2 _388 = ((_368.xy / vec2(_368.z)) - _56.cameraIntrinsics.zw) / _56.cameraIntrinsics.xy;
    float _391 = dot(_388, _388);
    vec4 _351 = texture(linearBorderSampler, (fma((_388 * fma(_391, fma(_391, fma(_391, _56.radialDistortion.z, _56.radialDistortion.y), _56.radialDistortion.x), 1.0)) + vec2(fma((2.0 * _56.tangentialDistortion.x) * _388.x, _388.y, _56.tangentialDistortion.y * fma(2.0 * _388.x, _388.x, _391)), fma(_56.tangentialDistortion.x, fma(2.0 * _388.y, _388.y, _391), ((2.0 * _56.tangentialDistortion.y) * _388.x) * _388.y)), _56.cameraIntrinsics.xy, _56.cameraIntrinsics.zw) + vec2(0.5)) / _56._imageSize);
    int _473 = int(_56.fx9_AlphaTest.x);
    if (!((_473 == 0) || (((_473 - 1) & ((1.0 < _56.fx9_AlphaTest.y) ? 1 : ((1.0 == _56.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_351.xyz, 1.0);
}

