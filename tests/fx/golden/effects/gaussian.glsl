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
} _52;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _259 = dFdy(v_TEXCOORD0);
    vec4 _266 = dFdy(v_TEXCOORD1);
    vec4 _268 = v_TEXCOORD1 - (_266 * 0.0078125);
    vec4 _272 = dFdy(v_TEXCOORD2);
    vec4 _274 = v_TEXCOORD2 - (_272 * 0.0078125);
    vec4 _322 = texture(clampSampler0, _268.zw);
    vec4 _330 = texture(clampSampler0, _268.xy);
    vec4 _338 = texture(clampSampler0, (v_TEXCOORD0 - (_259 * 0.0078125)).xy);
    vec4 _347 = texture(clampSampler0, _274.xy);
    vec4 _356 = texture(clampSampler0, _274.zw);
    vec4 _361 = (((((_322 * _52.horConv_weightDistribution[0]) + (_330 * _52.horConv_weightDistribution[1])) + (_338 * _52.horConv_weightDistribution[2])) + (_347 * _52.horConv_weightDistribution[3])) + (_356 * _52.horConv_weightDistribution[4])) * _52.horConv_normalisationFactor;
    float _297 = _361.w;
    if (!((_52.fx9_AlphaTest.x == 0.0) || (mod(floor((_52.fx9_AlphaTest.x - 1.0) / ((_297 < _52.fx9_AlphaTest.y) ? 1.0 : ((_297 == _52.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _361;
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
} _52;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _259 = dFdy(v_TEXCOORD0);
    vec4 _266 = dFdy(v_TEXCOORD1);
    vec4 _268 = v_TEXCOORD1 - (_266 * 0.0078125);
    vec4 _272 = dFdy(v_TEXCOORD2);
    vec4 _274 = v_TEXCOORD2 - (_272 * 0.0078125);
    vec4 _322 = texture(clampSampler0, _268.zw);
    vec4 _330 = texture(clampSampler0, _268.xy);
    vec4 _338 = texture(clampSampler0, (v_TEXCOORD0 - (_259 * 0.0078125)).xy);
    vec4 _347 = texture(clampSampler0, _274.xy);
    vec4 _356 = texture(clampSampler0, _274.zw);
    vec4 _361 = (((((_322 * _52.verConv_weightDistribution[0]) + (_330 * _52.verConv_weightDistribution[1])) + (_338 * _52.verConv_weightDistribution[2])) + (_347 * _52.verConv_weightDistribution[3])) + (_356 * _52.verConv_weightDistribution[4])) * _52.verConv_normalisationFactor;
    float _297 = _361.w;
    if (!((_52.fx9_AlphaTest.x == 0.0) || (mod(floor((_52.fx9_AlphaTest.x - 1.0) / ((_297 < _52.fx9_AlphaTest.y) ? 1.0 : ((_297 == _52.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _361;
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
} _45;

layout(binding = 2) uniform sampler2D linearClampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _228 = dFdy(v_TEXCOORD0);
    vec4 _235 = dFdy(v_TEXCOORD1);
    vec4 _242 = dFdy(v_TEXCOORD2);
    vec4 _284 = texture(linearClampSampler0, (v_TEXCOORD1 - (_235 * 0.0078125)).xy);
    vec4 _290 = texture(linearClampSampler0, (v_TEXCOORD0 - (_228 * 0.0078125)).xy);
    vec4 _299 = texture(linearClampSampler0, (v_TEXCOORD2 - (_242 * 0.0078125)).xy);
    vec4 _303 = (((_284 * (_45.horConv_weightDistribution[0] + _45.horConv_weightDistribution[1])) + (_290 * _45.horConv_weightDistribution[2])) + (_299 * (_45.horConv_weightDistribution[3] + _45.horConv_weightDistribution[4]))) * _45.horConv_normalisationFactor;
    float _268 = _303.w;
    if (!((_45.fx9_AlphaTest.x == 0.0) || (mod(floor((_45.fx9_AlphaTest.x - 1.0) / ((_268 < _45.fx9_AlphaTest.y) ? 1.0 : ((_268 == _45.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _303;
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
} _45;

layout(binding = 2) uniform sampler2D linearClampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _228 = dFdy(v_TEXCOORD0);
    vec4 _235 = dFdy(v_TEXCOORD1);
    vec4 _242 = dFdy(v_TEXCOORD2);
    vec4 _284 = texture(linearClampSampler0, (v_TEXCOORD1 - (_235 * 0.0078125)).xy);
    vec4 _290 = texture(linearClampSampler0, (v_TEXCOORD0 - (_228 * 0.0078125)).xy);
    vec4 _299 = texture(linearClampSampler0, (v_TEXCOORD2 - (_242 * 0.0078125)).xy);
    vec4 _303 = (((_284 * (_45.verConv_weightDistribution[0] + _45.verConv_weightDistribution[1])) + (_290 * _45.verConv_weightDistribution[2])) + (_299 * (_45.verConv_weightDistribution[3] + _45.verConv_weightDistribution[4]))) * _45.verConv_normalisationFactor;
    float _268 = _303.w;
    if (!((_45.fx9_AlphaTest.x == 0.0) || (mod(floor((_45.fx9_AlphaTest.x - 1.0) / ((_268 < _45.fx9_AlphaTest.y) ? 1.0 : ((_268 == _45.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _303;
}

