// ==== technique aLive_WarpAndBlend, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float viewPosition;
    int disparityCount;
    float blendTolerance;
    uint useLeft;
    uint useRight;
    int holeSearch;
} _76;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _166 = _104.xy + (vec2(_76.fx9_RenderTargetSize.z, _76.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _206 = _104;
    _206.x = _166.x;
    _206.y = _166.y;
    gl_Position = _206;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_WarpAndBlend, pass P0: pixel (ps_3_0 ps_warpAndBlend)
#version 450

vec4 _921;

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float viewPosition;
    int disparityCount;
    float blendTolerance;
    uint useLeft;
    uint useRight;
    int holeSearch;
} _53;

layout(binding = 2) uniform sampler2D leftColour;
layout(binding = 4) uniform sampler2D leftDepth;
layout(binding = 3) uniform sampler2D rightColour;
layout(binding = 5) uniform sampler2D rightDepth;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _407 = dFdy(v_TEXCOORD0);
    vec2 _446 = fma((v_TEXCOORD0 - (_407 * 0.0078125)).xy, _53._imageSize, vec2(-0.5));
    vec4 _918;
    do
    {
        int _535 = _53.disparityCount - 1;
        bool _916;
        vec4 _919;
        int _915 = _535;
        for (;;)
        {
            if (_915 >= 0)
            {
                float _544 = float(_915);
                vec2 _547 = _446 + vec2(_53.viewPosition * _544, 0.0);
                float _551 = floor(_547.x + 0.5);
                if ((_551 < 0.0) || (_551 > (_53._imageSize.x - 1.0)))
                {
                    int _640 = _915 - 1;
                    _915 = _640;
                    continue;
                }
                vec4 _582 = textureLod(leftDepth, (vec2(_551, _547.y) + vec2(0.5)) * _53.texelSize, 0.0);
                float _583 = _582.x;
                if (((_583 >= 0.0) && (abs(fma(-_53.viewPosition, _583, _551) - _446.x) <= 0.5)) && (abs(_583 - float(_915)) <= 1.0))
                {
                    _919 = vec4(textureLod(leftColour, (vec2(fma(_53.viewPosition, _583, _446.x), _446.y) + vec2(0.5)) * _53.texelSize, 0.0).xyz, _583);
                    _916 = true;
                    break;
                }
                int _640 = _915 - 1;
                _915 = _640;
                continue;
            }
            else
            {
                _919 = _921;
                _916 = false;
                break;
            }
        }
        if (_916)
        {
            _918 = _919;
            break;
        }
        _918 = vec4(0.0, 0.0, 0.0, -1.0);
        break;
    } while(false);
    vec4 _458 = mix(vec4(0.0, 0.0, 0.0, -1.0), _918, bvec4(_53.useLeft != 0u));
    float _464 = _53.viewPosition - 1.0;
    vec4 _925;
    do
    {
        int _694 = _53.disparityCount - 1;
        bool _923;
        vec4 _926;
        int _922 = _694;
        for (;;)
        {
            if (_922 >= 0)
            {
                float _703 = float(_922);
                vec2 _706 = _446 + vec2(_464 * _703, 0.0);
                float _710 = floor(_706.x + 0.5);
                if ((_710 < 0.0) || (_710 > (_53._imageSize.x - 1.0)))
                {
                    int _799 = _922 - 1;
                    _922 = _799;
                    continue;
                }
                vec4 _741 = textureLod(rightDepth, (vec2(_710, _706.y) + vec2(0.5)) * _53.texelSize, 0.0);
                float _742 = _741.x;
                if (((_742 >= 0.0) && (abs(fma(1.0 - _53.viewPosition, _742, _710) - _446.x) <= 0.5)) && (abs(_742 - float(_922)) <= 1.0))
                {
                    _926 = vec4(textureLod(rightColour, (vec2(fma(_464, _742, _446.x), _446.y) + vec2(0.5)) * _53.texelSize, 0.0).xyz, _742);
                    _923 = true;
                    break;
                }
                int _799 = _922 - 1;
                _922 = _799;
                continue;
            }
            else
            {
                _926 = _921;
                _923 = false;
                break;
            }
        }
        if (_923)
        {
            _925 = _926;
            break;
        }
        _925 = vec4(0.0, 0.0, 0.0, -1.0);
        break;
    } while(false);
    vec4 _470 = mix(vec4(0.0, 0.0, 0.0, -1.0), _925, bvec4(_53.useRight != 0u));
    vec4 _931;
    if (((_458.w >= 0.0) && (_470.w >= 0.0)) && (abs(_458.w - _470.w) <= _53.blendTolerance))
    {
        _931 = vec4(mix(_458.xyz, _470.xyz, vec3(_53.viewPosition)), max(_458.w, _470.w));
    }
    else
    {
        _931 = mix(_470, _458, bvec4(_458.w >= _470.w));
    }
    if (!((_53.fx9_AlphaTest.x == 0.0) || (mod(floor((_53.fx9_AlphaTest.x - 1.0) / ((_931.w < _53.fx9_AlphaTest.y) ? 1.0 : ((_931.w == _53.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _931;
}

// ==== technique aLive_FillViewHoles, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float viewPosition;
    int disparityCount;
    float blendTolerance;
    uint useLeft;
    uint useRight;
    int holeSearch;
} _76;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _166 = _104.xy + (vec2(_76.fx9_RenderTargetSize.z, _76.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _206 = _104;
    _206.x = _166.x;
    _206.y = _166.y;
    gl_Position = _206;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_FillViewHoles, pass P0: pixel (ps_3_0 ps_fillViewHoles)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float viewPosition;
    int disparityCount;
    float blendTolerance;
    uint useLeft;
    uint useRight;
    int holeSearch;
} _43;

layout(binding = 6) uniform sampler2D warpedSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _318 = dFdy(v_TEXCOORD0);
    vec2 _321 = (v_TEXCOORD0 - (_318 * 0.0078125)).xy;
    vec2 _353 = fma(_321, _43._imageSize, vec2(-0.5));
    vec4 _357 = texture(warpedSampler, _321);
    vec4 _585;
    if (_357.w < 0.0)
    {
        vec4 _583;
        vec4 _584;
        _584 = vec4(0.0, 0.0, 0.0, -1.0);
        _583 = vec4(0.0, 0.0, 0.0, -1.0);
        vec4 _590;
        vec4 _591;
        for (int _582 = 1; (_582 <= _43.holeSearch) && ((_583.w < 0.0) || (_584.w < 0.0)); _584 = _591, _583 = _590, _582++)
        {
            if ((_583.w < 0.0) && ((_353.x - float(_582)) >= 0.0))
            {
                _590 = textureLod(warpedSampler, ((_353 - vec2(float(_582), 0.0)) + vec2(0.5)) * _43.texelSize, 0.0);
            }
            else
            {
                _590 = _583;
            }
            if ((_584.w < 0.0) && ((_353.x + float(_582)) <= (_43._imageSize.x - 1.0)))
            {
                _591 = textureLod(warpedSampler, ((_353 + vec2(float(_582), 0.0)) + vec2(0.5)) * _43.texelSize, 0.0);
            }
            else
            {
                _591 = _584;
            }
        }
        _585 = mix(mix(mix(_584, _583, bvec4(_583.w <= _584.w)), _583, bvec4(_584.w < 0.0)), _584, bvec4(_583.w < 0.0));
    }
    else
    {
        _585 = _357;
    }
    if (!((_43.fx9_AlphaTest.x == 0.0) || (mod(floor((_43.fx9_AlphaTest.x - 1.0) / ((1.0 < _43.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _43.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_585.xyz, 1.0);
}

