// ==== technique aLive_HorizontalConvolution, pass P0: vertex (vs_3_0 vs_horConvolution)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    vec4 horConv_weightDistribution[2];
    vec4 verConv_weightDistribution[2];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
} _130;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_TEXCOORD2;
out vec4 v_TEXCOORD3;

void main()
{
    vec4 _184 = a_POSITION0;
    vec2 _279 = vec2(_130.horConv_horTexelStride, 0.0);
    vec2 _269 = _184.xy + (vec2(_130.fx9_RenderTargetSize.z, _130.fx9_RenderTargetSize.w * (-0.984375)) * _184.w);
    vec4 _404 = _184;
    _404.x = _269.x;
    _404.y = _269.y;
    gl_Position = _404;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - (_279 * 3.0), a_TEXCOORD0 - (_279 * 2.0));
    v_TEXCOORD2 = vec4(a_TEXCOORD0 - _279, a_TEXCOORD0 + _279);
    v_TEXCOORD3 = vec4(a_TEXCOORD0 + (_279 * 2.0), a_TEXCOORD0 + (_279 * 3.0));
}

// ==== technique aLive_HorizontalConvolution, pass P0: pixel (ps_3_0 ps_horConvolution)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    vec4 horConv_weightDistribution[2];
    vec4 verConv_weightDistribution[2];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
} _53;

layout(binding = 0) uniform sampler2D convolutionSampler;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
in vec4 v_TEXCOORD3;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _281 = dFdy(v_TEXCOORD0);
    vec4 _288 = dFdy(v_TEXCOORD1);
    vec4 _290 = v_TEXCOORD1 - (_288 * 0.0078125);
    vec4 _294 = dFdy(v_TEXCOORD2);
    vec4 _296 = v_TEXCOORD2 - (_294 * 0.0078125);
    vec4 _300 = dFdy(v_TEXCOORD3);
    vec4 _302 = v_TEXCOORD3 - (_300 * 0.0078125);
    vec4 _344 = texture(convolutionSampler, _290.xy);
    vec4 _352 = texture(convolutionSampler, _290.zw);
    vec4 _361 = texture(convolutionSampler, _296.xy);
    vec4 _369 = texture(convolutionSampler, (v_TEXCOORD0 - (_281 * 0.0078125)).xy);
    vec4 _378 = texture(convolutionSampler, _296.zw);
    vec4 _387 = texture(convolutionSampler, _302.xy);
    vec4 _396 = texture(convolutionSampler, _302.zw);
    vec4 _401 = (((((((_344 * _53.horConv_weightDistribution[0].x) + (_352 * _53.horConv_weightDistribution[0].y)) + (_361 * _53.horConv_weightDistribution[0].z)) + (_369 * _53.horConv_weightDistribution[0].w)) + (_378 * _53.horConv_weightDistribution[1].x)) + (_387 * _53.horConv_weightDistribution[1].y)) + (_396 * _53.horConv_weightDistribution[1].z)) * _53.horConv_normalisationFactor;
    float _319 = _401.w;
    if (!((_53.fx9_AlphaTest.x == 0.0) || (mod(floor((_53.fx9_AlphaTest.x - 1.0) / ((_319 < _53.fx9_AlphaTest.y) ? 1.0 : ((_319 == _53.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _401;
}

// ==== technique aLive_VerticalConvolution, pass P0: vertex (vs_3_0 vs_verConvolution)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    vec4 horConv_weightDistribution[2];
    vec4 verConv_weightDistribution[2];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
} _130;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_TEXCOORD2;
out vec4 v_TEXCOORD3;

void main()
{
    vec4 _184 = a_POSITION0;
    vec2 _279 = vec2(0.0, _130.verConv_verTexelStride);
    vec2 _269 = _184.xy + (vec2(_130.fx9_RenderTargetSize.z, _130.fx9_RenderTargetSize.w * (-0.984375)) * _184.w);
    vec4 _404 = _184;
    _404.x = _269.x;
    _404.y = _269.y;
    gl_Position = _404;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - (_279 * 3.0), a_TEXCOORD0 - (_279 * 2.0));
    v_TEXCOORD2 = vec4(a_TEXCOORD0 - _279, a_TEXCOORD0 + _279);
    v_TEXCOORD3 = vec4(a_TEXCOORD0 + (_279 * 2.0), a_TEXCOORD0 + (_279 * 3.0));
}

// ==== technique aLive_VerticalConvolution, pass P0: pixel (ps_3_0 ps_verConvolution)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    vec4 horConv_weightDistribution[2];
    vec4 verConv_weightDistribution[2];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
} _53;

layout(binding = 0) uniform sampler2D convolutionSampler;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
in vec4 v_TEXCOORD3;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _281 = dFdy(v_TEXCOORD0);
    vec4 _288 = dFdy(v_TEXCOORD1);
    vec4 _290 = v_TEXCOORD1 - (_288 * 0.0078125);
    vec4 _294 = dFdy(v_TEXCOORD2);
    vec4 _296 = v_TEXCOORD2 - (_294 * 0.0078125);
    vec4 _300 = dFdy(v_TEXCOORD3);
    vec4 _302 = v_TEXCOORD3 - (_300 * 0.0078125);
    vec4 _344 = texture(convolutionSampler, _290.xy);
    vec4 _352 = texture(convolutionSampler, _290.zw);
    vec4 _361 = texture(convolutionSampler, _296.xy);
    vec4 _369 = texture(convolutionSampler, (v_TEXCOORD0 - (_281 * 0.0078125)).xy);
    vec4 _378 = texture(convolutionSampler, _296.zw);
    vec4 _387 = texture(convolutionSampler, _302.xy);
    vec4 _396 = texture(convolutionSampler, _302.zw);
    vec4 _401 = (((((((_344 * _53.verConv_weightDistribution[0].x) + (_352 * _53.verConv_weightDistribution[0].y)) + (_361 * _53.verConv_weightDistribution[0].z)) + (_369 * _53.verConv_weightDistribution[0].w)) + (_378 * _53.verConv_weightDistribution[1].x)) + (_387 * _53.verConv_weightDistribution[1].y)) + (_396 * _53.verConv_weightDistribution[1].z)) * _53.verConv_normalisationFactor;
    float _319 = _401.w;
    if (!((_53.fx9_AlphaTest.x == 0.0) || (mod(floor((_53.fx9_AlphaTest.x - 1.0) / ((_319 < _53.fx9_AlphaTest.y) ? 1.0 : ((_319 == _53.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _401;
}

