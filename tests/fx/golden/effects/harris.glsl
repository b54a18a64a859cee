// ==== technique aLive_Cornerness, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float harrisK;
    float cornerThreshold;
    int nmsRadius;
    uint nmsCircle;
} _76;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _161 = _104.xy + (vec2(_76.fx9_RenderTargetSize.z, _76.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _201 = _104;
    _201.x = _161.x;
    _201.y = _161.y;
    gl_Position = _201;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_Cornerness, pass P0: pixel (ps_3_0 ps_cornerness)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float harrisK;
    float cornerThreshold;
    int nmsRadius;
    uint nmsCircle;
} _39;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _187 = dFdy(v_TEXCOORD0);
    vec4 _216 = texture(clampSampler0, (v_TEXCOORD0 - (_187 * 0.0078125)).xy);
    float _233 = _216.x + _216.y;
    float _239 = fma(-(_39.harrisK * _233), _233, fma(_216.x, _216.y, -(_216.z * _216.z)));
    if (!((_39.fx9_AlphaTest.x == 0.0) || (mod(floor((_39.fx9_AlphaTest.x - 1.0) / ((1.0 < _39.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _39.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_239, _239, _239, 1.0);
}

// ==== technique aLive_CornerSelection, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float harrisK;
    float cornerThreshold;
    int nmsRadius;
    uint nmsCircle;
} _76;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _161 = _104.xy + (vec2(_76.fx9_RenderTargetSize.z, _76.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _201 = _104;
    _201.x = _161.x;
    _201.y = _161.y;
    gl_Position = _201;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_CornerSelection, pass P0: pixel (ps_3_0 ps_nonMaximalSuppression)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float harrisK;
    float cornerThreshold;
    int nmsRadius;
    uint nmsCircle;
} _41;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _253 = dFdy(v_TEXCOORD0);
    vec2 _256 = (v_TEXCOORD0 - (_253 * 0.0078125)).xy;
    vec4 _286 = texture(clampSampler0, _256);
    float _287 = _286.x;
    bool _423;
    _423 = _287 > _41.cornerThreshold;
    bool _426;
    for (int _422 = -2; _422 <= 2; _423 = _426, _422++)
    {
        _426 = _423;
        bool _429;
        for (int _424 = -2; _424 <= 2; _426 = _429, _424++)
        {
            if (((_424 != 0) || (_422 != 0)) && (false || (float((_424 * _424) + (_422 * _422)) <= 5.0)))
            {
                vec4 _335 = texture(clampSampler0, fma(vec2(float(_424), float(_422)), _41.texelSize, _256));
                float _336 = _335.x;
                _429 = _426 && (!(((_422 < 0) || ((_422 == 0) && (_424 < 0))) ? (_336 >= _287) : (_336 > _287)));
            }
            else
            {
                _429 = _426;
            }
        }
    }
    vec4 _367 = mix(vec4(0.0, 0.0, 0.0, 1.0), vec4(1.0), bvec4(_423));
    float _266 = _367.w;
    if (!((_41.fx9_AlphaTest.x == 0.0) || (mod(floor((_41.fx9_AlphaTest.x - 1.0) / ((_266 < _41.fx9_AlphaTest.y) ? 1.0 : ((_266 == _41.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _367;
}

