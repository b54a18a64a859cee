// ==== technique aLive_PrewittProducts, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _162 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _202 = _104;
    _202.x = _162.x;
    _202.y = _162.y;
    gl_Position = _202;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_PrewittProducts, pass P0: pixel (ps_3_0 ps_prewittProducts)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
} _45;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _357 = texture(clampSampler0, fma(vec2(-1.0), _45.texelSize, v_TEXCOORD0.xy));
    float _358 = _357.x;
    vec4 _368 = texture(clampSampler0, fma(vec2(0.0, -1.0), _45.texelSize, v_TEXCOORD0.xy));
    vec4 _379 = texture(clampSampler0, fma(vec2(1.0, -1.0), _45.texelSize, v_TEXCOORD0.xy));
    float _380 = _379.x;
    vec4 _390 = texture(clampSampler0, fma(vec2(-1.0, 0.0), _45.texelSize, v_TEXCOORD0.xy));
    vec4 _401 = texture(clampSampler0, fma(vec2(1.0, 0.0), _45.texelSize, v_TEXCOORD0.xy));
    vec4 _412 = texture(clampSampler0, fma(vec2(-1.0, 1.0), _45.texelSize, v_TEXCOORD0.xy));
    float _413 = _412.x;
    vec4 _423 = texture(clampSampler0, fma(vec2(0.0, 1.0), _45.texelSize, v_TEXCOORD0.xy));
    vec4 _434 = texture(clampSampler0, v_TEXCOORD0.xy + _45.texelSize);
    float _435 = _434.x;
    float _321 = (((_380 + _401.x) + _435) - ((_358 + _390.x) + _413)) * 0.16666667163372039794921875;
    float _334 = (((_413 + _423.x) + _435) - ((_358 + _368.x) + _380)) * 0.16666667163372039794921875;
    int _447 = int(_45.fx9_AlphaTest.x);
    if (!((_447 == 0) || (((_447 - 1) & ((1.0 < _45.fx9_AlphaTest.y) ? 1 : ((1.0 == _45.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_321 * _321, _334 * _334, _321 * _334, 1.0);
}

