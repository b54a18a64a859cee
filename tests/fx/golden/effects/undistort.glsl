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
} _49;

layout(binding = 1) uniform sampler2D linearBorderSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _288 = dFdy(v_TEXCOORD0);
    vec2 _359 = (fma((v_TEXCOORD0 - (_288 * 0.0078125)).xy, _49._imageSize, vec2(-0.5)) - _49.cameraIntrinsics.zw) / _49.cameraIntrinsics.xy;
    float _362 = dot(_359, _359);
    vec4 _337 = texture(linearBorderSampler, (fma((_359 * fma(_362, fma(_362, fma(_362, _49.radialDistortion.z, _49.radialDistortion.y), _49.radialDistortion.x), 1.0)) + vec2(fma((2.0 * _49.tangentialDistortion.x) * _359.x, _359.y, _49.tangentialDistortion.y * fma(2.0 * _359.x, _359.x, _362)), fma(_49.tangentialDistortion.x, fma(2.0 * _359.y, _359.y, _362), ((2.0 * _49.tangentialDistortion.y) * _359.x) * _359.y)), _49.cameraIntrinsics.xy, _49.cameraIntrinsics.zw) + vec2(0.5)) / _49._imageSize);
    if (!((_49.fx9_AlphaTest.x == 0.0) || (mod(floor((_49.fx9_AlphaTest.x - 1.0) / ((1.0 < _49.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _49.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_337.xyz, 1.0);
}

