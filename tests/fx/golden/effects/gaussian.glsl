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
    vec2 _252 = vec2(_113.horConv_horTexelStride, 0.0);
    vec2 _242 = _165.xy + (vec2(_113.fx9_RenderTargetSize.z, _113.fx9_RenderTargetSize.w * (-0.984375)) * _165.w);
    vec4 _350 = _165;
    _350.x = _242.x;
    _350.y = _242.y;
    gl_Position = _350;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - _252, a_TEXCOORD0 - (_252 * 2.0));
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + _252, a_TEXCOORD0 + (_252 * 2.0));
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
    vec4 _254 = dFdy(v_TEXCOORD0);
    vec4 _261 = dFdy(v_TEXCOORD1);
    vec4 _263 = v_TEXCOORD1 - (_261 * 0.0078125);
    vec4 _267 = dFdy(v_TEXCOORD2);
    vec4 _269 = v_TEXCOORD2 - (_267 * 0.0078125);
    vec4 _317 = texture(clampSampler0, _263.zw);
    vec4 _325 = texture(clampSampler0, _263.xy);
    vec4 _333 = texture(clampSampler0, (v_TEXCOORD0 - (_254 * 0.0078125)).xy);
    vec4 _342 = texture(clampSampler0, _269.xy);
    vec4 _351 = texture(clampSampler0, _269.zw);
    vec4 _356 = (((((_317 * _54.horConv_weightDistribution[0]) + (_325 * _54.horConv_weightDistribution[1])) + (_333 * _54.horConv_weightDistribution[2])) + (_342 * _54.horConv_weightDistribution[3])) + (_351 * _54.horConv_weightDistribution[4])) * _54.horConv_normalisationFactor;
    float _292 = _356.w;
    int _368 = int(_54.fx9_AlphaTest.x);
    if (!((_368 == 0) || (((_368 - 1) & ((_292 < _54.fx9_AlphaTest.y) ? 1 : ((_292 == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _356;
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
    vec2 _252 = vec2(0.0, _113.verConv_verTexelStride);
    vec2 _242 = _165.xy + (vec2(_113.fx9_RenderTargetSize.z, _113.fx9_RenderTargetSize.w * (-0.984375)) * _165.w);
    vec4 _350 = _165;
    _350.x = _242.x;
    _350.y = _242.y;
    gl_Position = _350;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - _252, a_TEXCOORD0 - (_252 * 2.0));
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + _252, a_TEXCOORD0 + (_252 * 2.0));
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
    vec4 _254 = dFdy(v_TEXCOORD0);
    vec4 _261 = dFdy(v_TEXCOORD1);
    vec4 _263 = v_TEXCOORD1 - (_261 * 0.0078125);
    vec4 _267 = dFdy(v_TEXCOORD2);
    vec4 _269 = v_TEXCOORD2 - (_267 * 0.0078125);
    vec4 _317 = texture(clampSampler0, _263.zw);
    vec4 _325 = texture(clampSampler0, _263.xy);
    vec4 _333 = texture(clampSampler0, (v_TEXCOORD0 - (_254 * 0.0078125)).xy);
    vec4 _342 = texture(clampSampler0, _269.xy);
    vec4 _351 = texture(clampSampler0, _269.zw);
    vec4 _356 = (((((_317 * _54.verConv_weightDistribution[0]) + (_325 * _54.verConv_weightDistribution[1])) + (_333 * _54.verConv_weightDistribution[2])) + (_342 * _54.verConv_weightDistribution[3])) + (_351 * _54.verConv_weightDistribution[4])) * _54.verConv_normalisationFactor;
    float _292 = _356.w;
    int _368 = int(_54.fx9_AlphaTest.x);
    if (!((_368 == 0) || (((_368 - 1) & ((_292 < _54.fx9_AlphaTest.y) ? 1 : ((_292 == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _356;
}

