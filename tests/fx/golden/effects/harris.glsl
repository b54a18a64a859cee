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
} _40;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _186 = dFdy(v_TEXCOORD0);
    vec4 _215 = texture(clampSampler0, (v_TEXCOORD0 - (_186 * 0.0078125)).xy);
    float _232 = _215.x + _215.y;
    float _238 = fma(-(_40.harrisK * _232), _232, fma(_215.x, _215.y, -(_215.z * _215.z)));
    int _256 = int(_40.fx9_AlphaTest.x);
    if (!((_256 == 0) || (((_256 - 1) & ((1.0 < _40.fx9_AlphaTest.y) ? 1 : ((1.0 == _40.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_238, _238, _238, 1.0);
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
} _42;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _250 = dFdy(v_TEXCOORD0);
    vec2 _253 = (v_TEXCOORD0 - (_250 * 0.0078125)).xy;
    vec4 _283 = texture(clampSampler0, _253);
    float _284 = _283.x;
    bool _420;
    _420 = _284 > _42.cornerThreshold;
    bool _423;
    for (int _419 = -2; _419 <= 2; _420 = _423, _419++)
    {
        _423 = _420;
        bool _426;
        for (int _421 = -2; _421 <= 2; _423 = _426, _421++)
        {
            if (((_421 != 0) || (_419 != 0)) && (false || (float((_421 * _421) + (_419 * _419)) <= 5.0)))
            {
                vec4 _332 = texture(clampSampler0, fma(vec2(float(_421), float(_419)), _42.texelSize, _253));
                float _333 = _332.x;
                _426 = _423 && (!(((_419 < 0) || ((_419 == 0) && (_421 < 0))) ? (_333 >= _284) : (_333 > _284)));
            }
            else
            {
                _426 = _423;
            }
        }
    }
    vec4 _364 = mix(vec4(0.0, 0.0, 0.0, 1.0), vec4(1.0), bvec4(_420));
    float _263 = _364.w;
    int _377 = int(_42.fx9_AlphaTest.x);
    if (!((_377 == 0) || (((_377 - 1) & ((_263 < _42.fx9_AlphaTest.y) ? 1 : ((_263 == _42.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _364;
}

