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
} _55;

layout(binding = 0) uniform sampler2D convolutionSampler;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
in vec4 v_TEXCOORD3;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _277 = dFdy(v_TEXCOORD0);
    vec4 _284 = dFdy(v_TEXCOORD1);
    vec4 _286 = v_TEXCOORD1 - (_284 * 0.0078125);
    vec4 _290 = dFdy(v_TEXCOORD2);
    vec4 _292 = v_TEXCOORD2 - (_290 * 0.0078125);
    vec4 _296 = dFdy(v_TEXCOORD3);
    vec4 _298 = v_TEXCOORD3 - (_296 * 0.0078125);
    vec4 _340 = texture(convolutionSampler, _286.xy);
    vec4 _348 = texture(convolutionSampler, _286.zw);
    vec4 _357 = texture(convolutionSampler, _292.xy);
    vec4 _365 = texture(convolutionSampler, (v_TEXCOORD0 - (_277 * 0.0078125)).xy);
    vec4 _374 = texture(convolutionSampler, _292.zw);
    vec4 _383 = texture(convolutionSampler, _298.xy);
    vec4 _392 = texture(convolutionSampler, _298.zw);
    vec4 _397 = (((((((_340 * _55.horConv_weightDistribution[0].x) + (_348 * _55.horConv_weightDistribution[0].y)) + (_357 * _55.horConv_weightDistribution[0].z)) + (_365 * _55.horConv_weightDistribution[0].w)) + (_374 * _55.horConv_weightDistribution[1].x)) + (_383 * _55.horConv_weightDistribution[1].y)) + (_392 * _55.horConv_weightDistribution[1].z)) * _55.horConv_normalisationFactor;
    float _315 = _397.w;
    int _409 = int(_55.fx9_AlphaTest.x);
    if (!((_409 == 0) || (((_409 - 1) & ((_315 < _55.fx9_AlphaTest.y) ? 1 : ((_315 == _55.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _397;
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
} _55;

layout(binding = 0) uniform sampler2D convolutionSampler;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
in vec4 v_TEXCOORD3;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _277 = dFdy(v_TEXCOORD0);
    vec4 _284 = dFdy(v_TEXCOORD1);
    vec4 _286 = v_TEXCOORD1 - (_284 * 0.0078125);
    vec4 _290 = dFdy(v_TEXCOORD2);
    vec4 _292 = v_TEXCOORD2 - (_290 * 0.0078125);
    vec4 _296 = dFdy(v_TEXCOORD3);
    vec4 _298 = v_TEXCOORD3 - (_296 * 0.0078125);
    vec4 _340 = texture(convolutionSampler, _286.xy);
    vec4 _348 = texture(convolutionSampler, _286.zw);
    vec4 _357 = texture(convolutionSampler, _292.xy);
    vec4 _365 = texture(convolutionSampler, (v_TEXCOORD0 - (_277 * 0.0078125)).xy);
    vec4 _374 = texture(convolutionSampler, _292.zw);
    vec4 _383 = texture(convolutionSampler, _298.xy);
    vec4 _392 = texture(convolutionSampler, _298.zw);
    vec4 _397 = (((((((_340 * _55.verConv_weightDistribution[0].x) + (_348 * _55.verConv_weightDistribution[0].y)) + (_357 * _55.verConv_weightDistribution[0].z)) + (_365 * _55.verConv_weightDistribution[0].w)) + (_374 * _55.verConv_weightDistribution[1].x)) + (_383 * _55.verConv_weightDistribution[1].y)) + (_392 * _55.verConv_weightDistribution[1].z)) * _55.verConv_normalisationFactor;
    float _315 = _397.w;
    int _409 = int(_55.fx9_AlphaTest.x);
    if (!((_409 == 0) || (((_409 - 1) & ((_315 < _55.fx9_AlphaTest.y) ? 1 : ((_315 == _55.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _397;
}

