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
    vec4 _254 = dFdy(v_TEXCOORD0);
    vec2 _257 = (v_TEXCOORD0 - (_254 * 0.0078125)).xy;
    vec4 _366 = texture(clampSampler0, fma(vec2(-1.0), _45.texelSize, _257));
    float _367 = _366.x;
    vec4 _377 = texture(clampSampler0, fma(vec2(0.0, -1.0), _45.texelSize, _257));
    vec4 _388 = texture(clampSampler0, fma(vec2(1.0, -1.0), _45.texelSize, _257));
    float _389 = _388.x;
    vec4 _399 = texture(clampSampler0, fma(vec2(-1.0, 0.0), _45.texelSize, _257));
    vec4 _410 = texture(clampSampler0, fma(vec2(1.0, 0.0), _45.texelSize, _257));
    vec4 _421 = texture(clampSampler0, fma(vec2(-1.0, 1.0), _45.texelSize, _257));
    float _422 = _421.x;
    vec4 _432 = texture(clampSampler0, fma(vec2(0.0, 1.0), _45.texelSize, _257));
    vec4 _443 = texture(clampSampler0, _257 + _45.texelSize);
    float _444 = _443.x;
    float _330 = (((_389 + _410.x) + _444) - ((_367 + _399.x) + _422)) * 0.16666667163372039794921875;
    float _343 = (((_422 + _432.x) + _444) - ((_367 + _377.x) + _389)) * 0.16666667163372039794921875;
    int _456 = int(_45.fx9_AlphaTest.x);
    if (!((_456 == 0) || (((_456 - 1) & ((1.0 < _45.fx9_AlphaTest.y) ? 1 : ((1.0 == _45.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_330 * _330, _343 * _343, _330 * _343, 1.0);
}

