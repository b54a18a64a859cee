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
} _76;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _105 = a_POSITION0;
    vec2 _162 = _105.xy + (vec2(_76.fx9_RenderTargetSize.z, _76.fx9_RenderTargetSize.w * (-0.984375)) * _105.w);
    vec4 _202 = _105;
    _202.x = _162.x;
    _202.y = _162.y;
    gl_Position = _202;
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
} _51;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _287 = dFdy(v_TEXCOORD0);
    vec2 _358 = (fma((v_TEXCOORD0 - (_287 * 0.0078125)).xy, _51._imageSize, vec2(-0.5)) - _51.cameraIntrinsics.zw) / _51.cameraIntrinsics.xy;
    float _361 = dot(_358, _358);
    vec4 _336 = texture(linearBorderSampler, (fma((_358 * fma(_361, fma(_361, fma(_361, _51.radialDistortion.z, _51.radialDistortion.y), _51.radialDistortion.x), 1.0)) + vec2(fma((2.0 * _51.tangentialDistortion.x) * _358.x, _358.y, _51.tangentialDistortion.y * fma(2.0 * _358.x, _358.x, _361)), fma(_51.tangentialDistortion.x, fma(2.0 * _358.y, _358.y, _361), ((2.0 * _51.tangentialDistortion.y) * _358.x) * _358.y)), _51.cameraIntrinsics.xy, _51.cameraIntrinsics.zw) + vec2(0.5)) / _51._imageSize);
    int _443 = int(_51.fx9_AlphaTest.x);
    if (!((_443 == 0) || (((_443 - 1) & ((1.0 < _51.fx9_AlphaTest.y) ? 1 : ((1.0 == _51.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_336.xyz, 1.0);
}

