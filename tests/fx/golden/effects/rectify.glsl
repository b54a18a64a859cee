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
} _52;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _289 = dFdy(v_TEXCOORD0);
    vec2 _360 = (fma((v_TEXCOORD0 - (_289 * 0.0078125)).xy, _52._imageSize, vec2(-0.5)) - _52.cameraIntrinsics.zw) / _52.cameraIntrinsics.xy;
    float _363 = dot(_360, _360);
    vec4 _338 = texture(linearBorderSampler, (fma((_360 * fma(_363, fma(_363, fma(_363, _52.radialDistortion.z, _52.radialDistortion.y), _52.radialDistortion.x), 1.0)) + vec2(fma((2.0 * _52.tangentialDistortion.x) * _360.x, _360.y, _52.tangentialDistortion.y * fma(2.0 * _360.x, _360.x, _363)), fma(_52.tangentialDistortion.x, fma(2.0 * _360.y, _360.y, _363), ((2.0 * _52.tangentialDistortion.y) * _360.x) * _360.y)), _52.cameraIntrinsics.xy, _52.cameraIntrinsics.zw) + vec2(0.5)) / _52._imageSize);
    int _445 = int(_52.fx9_AlphaTest.x);
    if (!((_445 == 0) || (((_445 - 1) & ((1.0 < _52.fx9_AlphaTest.y) ? 1 : ((1.0 == _52.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_338.xyz, 1.0);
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
} _45;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

mat3 spvWorkaroundRowMajor(mat3 wrap) { return wrap; }

void main()
{
    vec4 _198 = dFdy(v_TEXCOORD0);
    vec3 _254 = spvWorkaroundRowMajor(_45.rectifiedToOriginal) * vec3(fma((v_TEXCOORD0 - (_198 * 0.0078125)).xy, _45._imageSize, vec2(-0.5)), 1.0);
    vec4 _237 = texture(linearBorderSampler, ((_254.xy / vec2(_254.z)) + vec2(0.5)) / _45._imageSize);
    int _272 = int(_45.fx9_AlphaTest.x);
    if (!((_272 == 0) || (((_272 - 1) & ((1.0 < _45.fx9_AlphaTest.y) ? 1 : ((1.0 == _45.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_237.xyz, 1.0);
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
} _56;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

mat3 spvWorkaroundRowMajor(mat3 wrap) { return wrap; }

void main()
{
    vec3 _378 = spvWorkaroundRowMajor(_56.rectifiedToOriginal) * vec3(fma((v_TEXCOORD0 - (dFdy(v_TEXCOORD0) * 0.0078125)).xy, _56._imageSize, vec2(-0.5)), 1.0);
    vec2 _398 = ((_378.xy / vec2(_378.z)) - _56.cameraIntrinsics.zw) / _56.cameraIntrinsics.xy;
    float _401 = dot(_398, _398);
    vec4 _361 = texture(linearBorderSampler, (fma((_398 * fma(_401, fma(_401, fma(_401, _56.radialDistortion.z, _56.radialDistortion.y), _56.radialDistortion.x), 1.0)) + vec2(fma((2.0 * _56.tangentialDistortion.x) * _398.x, _398.y, _56.tangentialDistortion.y * fma(2.0 * _398.x, _398.x, _401)), fma(_56.tangentialDistortion.x, fma(2.0 * _398.y, _398.y, _401), ((2.0 * _56.tangentialDistortion.y) * _398.x) * _398.y)), _56.cameraIntrinsics.xy, _56.cameraIntrinsics.zw) + vec2(0.5)) / _56._imageSize);
    int _483 = int(_56.fx9_AlphaTest.x);
    if (!((_483 == 0) || (((_483 - 1) & ((1.0 < _56.fx9_AlphaTest.y) ? 1 : ((1.0 == _56.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_361.xyz, 1.0);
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
} _40;

layout(binding = 2) uniform sampler2D backwardMapSampler;
layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _168 = dFdy(v_TEXCOORD0);
    vec4 _192 = texture(backwardMapSampler, (v_TEXCOORD0 - (_168 * 0.0078125)).xy);
    vec4 _201 = texture(linearBorderSampler, (_192.xy + vec2(0.5)) / _40._imageSize);
    int _220 = int(_40.fx9_AlphaTest.x);
    if (!((_220 == 0) || (((_220 - 1) & ((1.0 < _40.fx9_AlphaTest.y) ? 1 : ((1.0 == _40.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_201.xyz, 1.0);
}

