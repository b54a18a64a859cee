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
} _43;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _255 = dFdy(v_TEXCOORD0);
    vec2 _258 = (v_TEXCOORD0 - (_255 * 0.0078125)).xy;
    vec4 _367 = texture(clampSampler0, fma(vec2(-1.0), _43.texelSize, _258));
    float _368 = _367.x;
    vec4 _378 = texture(clampSampler0, fma(vec2(0.0, -1.0), _43.texelSize, _258));
    vec4 _389 = texture(clampSampler0, fma(vec2(1.0, -1.0), _43.texelSize, _258));
    float _390 = _389.x;
    vec4 _400 = texture(clampSampler0, fma(vec2(-1.0, 0.0), _43.texelSize, _258));
    vec4 _411 = texture(clampSampler0, fma(vec2(1.0, 0.0), _43.texelSize, _258));
    vec4 _422 = texture(clampSampler0, fma(vec2(-1.0, 1.0), _43.texelSize, _258));
    float _423 = _422.x;
    vec4 _433 = texture(clampSampler0, fma(vec2(0.0, 1.0), _43.texelSize, _258));
    vec4 _444 = texture(clampSampler0, _258 + _43.texelSize);
    float _445 = _444.x;
    float _331 = (((_390 + _411.x) + _445) - ((_368 + _400.x) + _423)) * 0.16666667163372039794921875;
    float _344 = (((_423 + _433.x) + _445) - ((_368 + _378.x) + _390)) * 0.16666667163372039794921875;
    if (!((_43.fx9_AlphaTest.x == 0.0) || (mod(floor((_43.fx9_AlphaTest.x - 1.0) / ((1.0 < _43.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _43.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_331 * _331, _344 * _344, _331 * _344, 1.0);
}

