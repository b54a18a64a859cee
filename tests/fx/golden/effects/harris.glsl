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
    vec2 _162 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _202 = _104;
    _202.x = _162.x;
    _202.y = _162.y;
    gl_Position = _202;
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
    vec4 _207 = texture(clampSampler0, v_TEXCOORD0.xy);
    float _224 = _207.x + _207.y;
    float _230 = fma(-(_39.harrisK * _224), _224, fma(_207.x, _207.y, -(_207.z * _207.z)));
    int _248 = int(_39.fx9_AlphaTest.x);
    if (!((_248 == 0) || (((_248 - 1) & ((1.0 < _39.fx9_AlphaTest.y) ? 1 : ((1.0 == _39.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_230, _230, _230, 1.0);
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
    vec2 _162 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _202 = _104;
    _202.x = _162.x;
    _202.y = _162.y;
    gl_Position = _202;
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

layout(binding = 2) uniform sampler2D responseSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _264 = texture(responseSampler, v_TEXCOORD0.xy);
    float _265 = _264.x;
    bool _387;
    _387 = _265 > _39.cornerThreshold;
    bool _390;
    for (int _386 = -2; _386 <= 2; _387 = _390, _386++)
    {
        _390 = _387;
        bool _393;
        for (int _388 = -2; _388 <= 2; _390 = _393, _388++)
        {
            if (((_388 != 0) || (_386 != 0)) && (((_388 * _388) + (_386 * _386)) <= 5))
            {
                vec4 _304 = texture(responseSampler, fma(vec2(float(_388), float(_386)), _39.texelSize, v_TEXCOORD0.xy));
                float _305 = _304.x;
                _393 = _390 && (!(((_386 < 0) || ((_386 == 0) && (_388 < 0))) ? (_305 >= _265) : (_305 > _265)));
            }
            else
            {
                _393 = _390;
            }
        }
    }
    vec4 _336 = mix(vec4(0.0, 0.0, 0.0, 1.0), vec4(1.0), bvec4(_387));
    float _244 = _336.w;
    int _349 = int(_39.fx9_AlphaTest.x);
    if (!((_349 == 0) || (((_349 - 1) & ((_244 < _39.fx9_AlphaTest.y) ? 1 : ((_244 == _39.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _336;
}

