// ==== technique aLive_Cornerness, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float harrisK;
    float cornerThreshold;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _161 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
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
} _39;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _186 = dFdy(v_TEXCOORD0);
    vec4 _215 = texture(clampSampler0, (v_TEXCOORD0 - (_186 * 0.0078125)).xy);
    float _232 = _215.x + _215.y;
    float _238 = fma(-(_39.harrisK * _232), _232, fma(_215.x, _215.y, -(_215.z * _215.z)));
    int _256 = int(_39.fx9_AlphaTest.x);
    if (!((_256 == 0) || (((_256 - 1) & ((1.0 < _39.fx9_AlphaTest.y) ? 1 : ((1.0 == _39.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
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
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _161 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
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
} _39;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _239 = dFdy(v_TEXCOORD0);
    vec2 _242 = (v_TEXCOORD0 - (_239 * 0.0078125)).xy;
    vec4 _272 = texture(clampSampler0, _242);
    float _273 = _272.x;
    bool _395;
    _395 = _273 > _39.cornerThreshold;
    bool _398;
    for (int _394 = -2; _394 <= 2; _395 = _398, _394++)
    {
        _398 = _395;
        bool _401;
        for (int _396 = -2; _396 <= 2; _398 = _401, _396++)
        {
            if (((_396 != 0) || (_394 != 0)) && (((_396 * _396) + (_394 * _394)) <= 5))
            {
                vec4 _312 = texture(clampSampler0, fma(vec2(float(_396), float(_394)), _39.texelSize, _242));
                float _313 = _312.x;
                _401 = _398 && (!(((_394 < 0) || ((_394 == 0) && (_396 < 0))) ? (_313 >= _273) : (_313 > _273)));
            }
            else
            {
                _401 = _398;
            }
        }
    }
    vec4 _344 = mix(vec4(0.0, 0.0, 0.0, 1.0), vec4(1.0), bvec4(_395));
    float _252 = _344.w;
    int _357 = int(_39.fx9_AlphaTest.x);
    if (!((_357 == 0) || (((_357 - 1) & ((_252 < _39.fx9_AlphaTest.y) ? 1 : ((_252 == _39.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _344;
}

