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
    vec4 _206 = texture(clampSampler0, v_TEXCOORD0.xy);
    float _223 = _206.x + _206.y;
    float _229 = fma(-(_39.harrisK * _223), _223, fma(_206.x, _206.y, -(_206.z * _206.z)));
    int _247 = int(_39.fx9_AlphaTest.x);
    if (!((_247 == 0) || (((_247 - 1) & ((1.0 < _39.fx9_AlphaTest.y) ? 1 : ((1.0 == _39.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_229, _229, _229, 1.0);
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
    vec4 _263 = texture(clampSampler0, v_TEXCOORD0.xy);
    float _264 = _263.x;
    bool _386;
    _386 = _264 > _39.cornerThreshold;
    bool _389;
    for (int _385 = -2; _385 <= 2; _386 = _389, _385++)
    {
        _389 = _386;
        bool _392;
        for (int _387 = -2; _387 <= 2; _389 = _392, _387++)
        {
            if (((_387 != 0) || (_385 != 0)) && (((_387 * _387) + (_385 * _385)) <= 5))
            {
                vec4 _303 = texture(clampSampler0, fma(vec2(float(_387), float(_385)), _39.texelSize, v_TEXCOORD0.xy));
                float _304 = _303.x;
                _392 = _389 && (!(((_385 < 0) || ((_385 == 0) && (_387 < 0))) ? (_304 >= _264) : (_304 > _264)));
            }
            else
            {
                _392 = _389;
            }
        }
    }
    vec4 _335 = mix(vec4(0.0, 0.0, 0.0, 1.0), vec4(1.0), bvec4(_386));
    float _243 = _335.w;
    int _348 = int(_39.fx9_AlphaTest.x);
    if (!((_348 == 0) || (((_348 - 1) & ((_243 < _39.fx9_AlphaTest.y) ? 1 : ((_243 == _39.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _335;
}

