// ==== technique aLive_HorizontalConvolution, pass P0: vertex (vs_3_0 vs_horConvolution)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
} _113;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_TEXCOORD2;

void main()
{
    vec4 _165 = a_POSITION0;
    vec2 _253 = vec2(_113.horConv_horTexelStride, 0.0);
    vec2 _243 = _165.xy + (vec2(_113.fx9_RenderTargetSize.z, _113.fx9_RenderTargetSize.w * (-0.984375)) * _165.w);
    vec4 _351 = _165;
    _351.x = _243.x;
    _351.y = _243.y;
    gl_Position = _351;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - _253, a_TEXCOORD0 - (_253 * 2.0));
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + _253, a_TEXCOORD0 + (_253 * 2.0));
}

// ==== technique aLive_HorizontalConvolution, pass P0: pixel (ps_3_0 ps_horConvolution)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
} _54;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _255 = dFdy(v_TEXCOORD0);
    vec4 _262 = dFdy(v_TEXCOORD1);
    vec4 _264 = v_TEXCOORD1 - (_262 * 0.0078125);
    vec4 _268 = dFdy(v_TEXCOORD2);
    vec4 _270 = v_TEXCOORD2 - (_268 * 0.0078125);
    vec4 _318 = texture(clampSampler0, _264.zw);
    vec4 _326 = texture(clampSampler0, _264.xy);
    vec4 _334 = texture(clampSampler0, (v_TEXCOORD0 - (_255 * 0.0078125)).xy);
    vec4 _343 = texture(clampSampler0, _270.xy);
    vec4 _352 = texture(clampSampler0, _270.zw);
    vec4 _357 = (((((_318 * _54.horConv_weightDistribution[0]) + (_326 * _54.horConv_weightDistribution[1])) + (_334 * _54.horConv_weightDistribution[2])) + (_343 * _54.horConv_weightDistribution[3])) + (_352 * _54.horConv_weightDistribution[4])) * _54.horConv_normalisationFactor;
    float _293 = _357.w;
    int _369 = int(_54.fx9_AlphaTest.x);
    if (!((_369 == 0) || (((_369 - 1) & ((_293 < _54.fx9_AlphaTest.y) ? 1 : ((_293 == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _357;
}

// ==== technique aLive_VerticalConvolution, pass P0: vertex (vs_3_0 vs_verConvolution)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
} _113;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_TEXCOORD2;

void main()
{
    vec4 _165 = a_POSITION0;
    vec2 _253 = vec2(0.0, _113.verConv_verTexelStride);
    vec2 _243 = _165.xy + (vec2(_113.fx9_RenderTargetSize.z, _113.fx9_RenderTargetSize.w * (-0.984375)) * _165.w);
    vec4 _351 = _165;
    _351.x = _243.x;
    _351.y = _243.y;
    gl_Position = _351;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - _253, a_TEXCOORD0 - (_253 * 2.0));
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + _253, a_TEXCOORD0 + (_253 * 2.0));
}

// ==== technique aLive_VerticalConvolution, pass P0: pixel (ps_3_0 ps_verConvolution)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
} _54;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _255 = dFdy(v_TEXCOORD0);
    vec4 _262 = dFdy(v_TEXCOORD1);
    vec4 _264 = v_TEXCOORD1 - (_262 * 0.0078125);
    vec4 _268 = dFdy(v_TEXCOORD2);
    vec4 _270 = v_TEXCOORD2 - (_268 * 0.0078125);
    vec4 _318 = texture(clampSampler0, _264.zw);
    vec4 _326 = texture(clampSampler0, _264.xy);
    vec4 _334 = texture(clampSampler0, (v_TEXCOORD0 - (_255 * 0.0078125)).xy);
    vec4 _343 = texture(clampSampler0, _270.xy);
    vec4 _352 = texture(clampSampler0, _270.zw);
    vec4 _357 = (((((_318 * _54.verConv_weightDistribution[0]) + (_326 * _54.verConv_weightDistribution[1])) + (_334 * _54.verConv_weightDistribution[2])) + (_343 * _54.verConv_weightDistribution[3])) + (_352 * _54.verConv_weightDistribution[4])) * _54.verConv_normalisationFactor;
    float _293 = _357.w;
    int _369 = int(_54.fx9_AlphaTest.x);
    if (!((_369 == 0) || (((_369 - 1) & ((_293 < _54.fx9_AlphaTest.y) ? 1 : ((_293 == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _357;
}

// ==== technique aLive_HorizontalConvolutionBilinear, pass P0: vertex (vs_3_0 vs_horPairs)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
} _121;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_TEXCOORD2;

void main()
{
    vec4 _187 = a_POSITION0;
    vec2 _290 = vec2(_121.horConv_horTexelStride, 0.0);
    vec2 _279 = _187.xy + (vec2(_121.fx9_RenderTargetSize.z, _121.fx9_RenderTargetSize.w * (-0.984375)) * _187.w);
    vec4 _416 = _187;
    _416.x = _279.x;
    _416.y = _279.y;
    gl_Position = _416;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - (_290 * (1.0 + (_121.horConv_weightDistribution[0] / (_121.horConv_weightDistribution[0] + _121.horConv_weightDistribution[1])))), 0.0, 1.0);
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + (_290 * (1.0 + (_121.horConv_weightDistribution[4] / (_121.horConv_weightDistribution[3] + _121.horConv_weightDistribution[4])))), 0.0, 1.0);
}

// ==== technique aLive_HorizontalConvolutionBilinear, pass P0: pixel (ps_3_0 ps_pairs)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
} _47;

layout(binding = 2) uniform sampler2D linearClampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _224 = dFdy(v_TEXCOORD0);
    vec4 _231 = dFdy(v_TEXCOORD1);
    vec4 _238 = dFdy(v_TEXCOORD2);
    vec4 _280 = texture(linearClampSampler0, (v_TEXCOORD1 - (_231 * 0.0078125)).xy);
    vec4 _286 = texture(linearClampSampler0, (v_TEXCOORD0 - (_224 * 0.0078125)).xy);
    vec4 _295 = texture(linearClampSampler0, (v_TEXCOORD2 - (_238 * 0.0078125)).xy);
    vec4 _299 = (((_280 * (_47.horConv_weightDistribution[0] + _47.horConv_weightDistribution[1])) + (_286 * _47.horConv_weightDistribution[2])) + (_295 * (_47.horConv_weightDistribution[3] + _47.horConv_weightDistribution[4]))) * _47.horConv_normalisationFactor;
    float _264 = _299.w;
    int _313 = int(_47.fx9_AlphaTest.x);
    if (!((_313 == 0) || (((_313 - 1) & ((_264 < _47.fx9_AlphaTest.y) ? 1 : ((_264 == _47.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _299;
}

// ==== technique aLive_VerticalConvolutionBilinear, pass P0: vertex (vs_3_0 vs_verPairs)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
} _121;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_TEXCOORD2;

void main()
{
    vec4 _187 = a_POSITION0;
    vec2 _290 = vec2(0.0, _121.verConv_verTexelStride);
    vec2 _279 = _187.xy + (vec2(_121.fx9_RenderTargetSize.z, _121.fx9_RenderTargetSize.w * (-0.984375)) * _187.w);
    vec4 _416 = _187;
    _416.x = _279.x;
    _416.y = _279.y;
    gl_Position = _416;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - (_290 * (1.0 + (_121.verConv_weightDistribution[0] / (_121.verConv_weightDistribution[0] + _121.verConv_weightDistribution[1])))), 0.0, 1.0);
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + (_290 * (1.0 + (_121.verConv_weightDistribution[4] / (_121.verConv_weightDistribution[3] + _121.verConv_weightDistribution[4])))), 0.0, 1.0);
}

// ==== technique aLive_VerticalConvolutionBilinear, pass P0: pixel (ps_3_0 ps_pairs)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
} _47;

layout(binding = 2) uniform sampler2D linearClampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _224 = dFdy(v_TEXCOORD0);
    vec4 _231 = dFdy(v_TEXCOORD1);
    vec4 _238 = dFdy(v_TEXCOORD2);
    vec4 _280 = texture(linearClampSampler0, (v_TEXCOORD1 - (_231 * 0.0078125)).xy);
    vec4 _286 = texture(linearClampSampler0, (v_TEXCOORD0 - (_224 * 0.0078125)).xy);
    vec4 _295 = texture(linearClampSampler0, (v_TEXCOORD2 - (_238 * 0.0078125)).xy);
    vec4 _299 = (((_280 * (_47.verConv_weightDistribution[0] + _47.verConv_weightDistribution[1])) + (_286 * _47.verConv_weightDistribution[2])) + (_295 * (_47.verConv_weightDistribution[3] + _47.verConv_weightDistribution[4]))) * _47.verConv_normalisationFactor;
    float _264 = _299.w;
    int _313 = int(_47.fx9_AlphaTest.x);
    if (!((_313 == 0) || (((_313 - 1) & ((_264 < _47.fx9_AlphaTest.y) ? 1 : ((_264 == _47.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _299;
}

