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

vec4 _917;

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
} _54;

layout(binding = 2) uniform sampler2D leftColour;
layout(binding = 4) uniform sampler2D leftDepth;
layout(binding = 3) uniform sampler2D rightColour;
layout(binding = 5) uniform sampler2D rightDepth;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _404 = dFdy(v_TEXCOORD0);
    vec2 _443 = fma((v_TEXCOORD0 - (_404 * 0.0078125)).xy, _54._imageSize, vec2(-0.5));
    vec4 _914;
    do
    {
        int _532 = _54.disparityCount - 1;
        bool _912;
        vec4 _915;
        int _911 = _532;
        for (;;)
        {
            if (_911 >= 0)
            {
                float _541 = float(_911);
                vec2 _544 = _443 + vec2(_54.viewPosition * _541, 0.0);
                float _548 = floor(_544.x + 0.5);
                if ((_548 < 0.0) || (_548 > (_54._imageSize.x - 1.0)))
                {
                    int _637 = _911 - 1;
                    _911 = _637;
                    continue;
                }
                vec4 _579 = textureLod(leftDepth, (vec2(_548, _544.y) + vec2(0.5)) * _54.texelSize, 0.0);
                float _580 = _579.x;
                if (((_580 >= 0.0) && (abs(fma(-_54.viewPosition, _580, _548) - _443.x) <= 0.5)) && (abs(_580 - float(_911)) <= 1.0))
                {
                    _915 = vec4(textureLod(leftColour, (vec2(fma(_54.viewPosition, _580, _443.x), _443.y) + vec2(0.5)) * _54.texelSize, 0.0).xyz, _580);
                    _912 = true;
                    break;
                }
                int _637 = _911 - 1;
                _911 = _637;
                continue;
            }
            else
            {
                _915 = _917;
                _912 = false;
                break;
            }
        }
        if (_912)
        {
            _914 = _915;
            break;
        }
        _914 = vec4(0.0, 0.0, 0.0, -1.0);
        break;
    } while(false);
    vec4 _455 = mix(vec4(0.0, 0.0, 0.0, -1.0), _914, bvec4(_54.useLeft != 0u));
    float _461 = _54.viewPosition - 1.0;
    vec4 _921;
    do
    {
        int _691 = _54.disparityCount - 1;
        bool _919;
        vec4 _922;
        int _918 = _691;
        for (;;)
        {
            if (_918 >= 0)
            {
                float _700 = float(_918);
                vec2 _703 = _443 + vec2(_461 * _700, 0.0);
                float _707 = floor(_703.x + 0.5);
                if ((_707 < 0.0) || (_707 > (_54._imageSize.x - 1.0)))
                {
                    int _796 = _918 - 1;
                    _918 = _796;
                    continue;
                }
                vec4 _738 = textureLod(rightDepth, (vec2(_707, _703.y) + vec2(0.5)) * _54.texelSize, 0.0);
                float _739 = _738.x;
                if (((_739 >= 0.0) && (abs(fma(1.0 - _54.viewPosition, _739, _707) - _443.x) <= 0.5)) && (abs(_739 - float(_918)) <= 1.0))
                {
                    _922 = vec4(textureLod(rightColour, (vec2(fma(_461, _739, _443.x), _443.y) + vec2(0.5)) * _54.texelSize, 0.0).xyz, _739);
                    _919 = true;
                    break;
                }
                int _796 = _918 - 1;
                _918 = _796;
                continue;
            }
            else
            {
                _922 = _917;
                _919 = false;
                break;
            }
        }
        if (_919)
        {
            _921 = _922;
            break;
        }
        _921 = vec4(0.0, 0.0, 0.0, -1.0);
        break;
    } while(false);
    vec4 _467 = mix(vec4(0.0, 0.0, 0.0, -1.0), _921, bvec4(_54.useRight != 0u));
    vec4 _927;
    if (((_455.w >= 0.0) && (_467.w >= 0.0)) && (abs(_455.w - _467.w) <= _54.blendTolerance))
    {
        _927 = vec4(mix(_455.xyz, _467.xyz, vec3(_54.viewPosition)), max(_455.w, _467.w));
    }
    else
    {
        _927 = mix(_467, _455, bvec4(_455.w >= _467.w));
    }
    int _844 = int(_54.fx9_AlphaTest.x);
    if (!((_844 == 0) || (((_844 - 1) & ((_927.w < _54.fx9_AlphaTest.y) ? 1 : ((_927.w == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _927;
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
} _44;

layout(binding = 6) uniform sampler2D warpedSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _316 = dFdy(v_TEXCOORD0);
    vec2 _319 = (v_TEXCOORD0 - (_316 * 0.0078125)).xy;
    vec2 _351 = fma(_319, _44._imageSize, vec2(-0.5));
    vec4 _355 = texture(warpedSampler, _319);
    vec4 _582;
    if (_355.w < 0.0)
    {
        vec4 _580;
        vec4 _581;
        _581 = vec4(0.0, 0.0, 0.0, -1.0);
        _580 = vec4(0.0, 0.0, 0.0, -1.0);
        vec4 _587;
        vec4 _588;
        for (int _579 = 1; (_579 <= _44.holeSearch) && ((_580.w < 0.0) || (_581.w < 0.0)); _581 = _588, _580 = _587, _579++)
        {
            if ((_580.w < 0.0) && ((_351.x - float(_579)) >= 0.0))
            {
                _587 = textureLod(warpedSampler, ((_351 - vec2(float(_579), 0.0)) + vec2(0.5)) * _44.texelSize, 0.0);
            }
            else
            {
                _587 = _580;
            }
            if ((_581.w < 0.0) && ((_351.x + float(_579)) <= (_44._imageSize.x - 1.0)))
            {
                _588 = textureLod(warpedSampler, ((_351 + vec2(float(_579), 0.0)) + vec2(0.5)) * _44.texelSize, 0.0);
            }
            else
            {
                _588 = _581;
            }
        }
        _582 = mix(mix(mix(_581, _580, bvec4(_580.w <= _581.w)), _580, bvec4(_581.w < 0.0)), _581, bvec4(_580.w < 0.0));
    }
    else
    {
        _582 = _355;
    }
    int _527 = int(_44.fx9_AlphaTest.x);
    if (!((_527 == 0) || (((_527 - 1) & ((1.0 < _44.fx9_AlphaTest.y) ? 1 : ((1.0 == _44.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_582.xyz, 1.0);
}

