// ==== technique aLive_PrepareView, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _169 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _209 = _104;
    _209.x = _169.x;
    _209.y = _169.y;
    gl_Position = _209;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_PrepareView, pass P0: pixel (ps_3_0 ps_prepareView)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _55;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _243 = dFdy(v_TEXCOORD0);
    vec2 _246 = (v_TEXCOORD0 - (_243 * 0.0078125)).xy;
    vec2 _302 = fma(_246, _55._imageSize, vec2(-0.5));
    float _281 = 0.5 * (dot(textureLod(clampSampler0, (_302 + vec2(1.5, 0.5)) * _55.texelSize, 0.0).xyz, vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625)) - dot(textureLod(clampSampler0, (_302 + vec2(-0.5, 0.5)) * _55.texelSize, 0.0).xyz, vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625)));
    vec4 _285 = texture(clampSampler0, _246);
    int _390 = int(_55.fx9_AlphaTest.x);
    if (!((_390 == 0) || (((_390 - 1) & ((_281 < _55.fx9_AlphaTest.y) ? 1 : ((_281 == _55.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_285.xyz, _281);
}

// ==== technique aLive_MatchingCost, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _169 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _209 = _104;
    _209.x = _169.x;
    _209.y = _169.y;
    gl_Position = _209;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_MatchingCost, pass P0: pixel (ps_3_0 ps_matchingCost)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _52;

layout(binding = 2) uniform sampler2D leftSampler;
layout(binding = 3) uniform sampler2D rightSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _328 = dFdy(v_TEXCOORD0);
    vec2 _390 = fma((v_TEXCOORD0 - (_328 * 0.0078125)).xy, _52._imageSize, vec2(-0.5));
    float _975;
    do
    {
        vec2 _407 = _390 - vec2(_52.disparityBase, 0.0);
        if (_52.disparityBase >= _52.disparityCount)
        {
            _975 = 1000000.0;
            break;
        }
        if (_407.x < 0.0)
        {
            _975 = fma(_52.colourTruncation, 1.0 - _52.gradientWeight, _52.gradientTruncation * _52.gradientWeight);
            break;
        }
        vec4 _464 = abs(textureLod(leftSampler, (_390 + vec2(0.5)) * _52.texelSize, 0.0) - textureLod(rightSampler, (_407 + vec2(0.5)) * _52.texelSize, 0.0));
        _975 = fma(1.0 - _52.gradientWeight, min(dot(_464.xyz, vec3(1.0)) * 0.3333333432674407958984375, _52.colourTruncation), _52.gradientWeight * min(_464.w, _52.gradientTruncation));
        break;
    } while(false);
    float _366 = _52.disparityBase + 1.0;
    float _976;
    do
    {
        vec2 _537 = _390 - vec2(_366, 0.0);
        if (_366 >= _52.disparityCount)
        {
            _976 = 1000000.0;
            break;
        }
        if (_537.x < 0.0)
        {
            _976 = fma(_52.colourTruncation, 1.0 - _52.gradientWeight, _52.gradientTruncation * _52.gradientWeight);
            break;
        }
        vec4 _594 = abs(textureLod(leftSampler, (_390 + vec2(0.5)) * _52.texelSize, 0.0) - textureLod(rightSampler, (_537 + vec2(0.5)) * _52.texelSize, 0.0));
        _976 = fma(1.0 - _52.gradientWeight, min(dot(_594.xyz, vec3(1.0)) * 0.3333333432674407958984375, _52.colourTruncation), _52.gradientWeight * min(_594.w, _52.gradientTruncation));
        break;
    } while(false);
    float _371 = _52.disparityBase + 2.0;
    float _977;
    do
    {
        vec2 _667 = _390 - vec2(_371, 0.0);
        if (_371 >= _52.disparityCount)
        {
            _977 = 1000000.0;
            break;
        }
        if (_667.x < 0.0)
        {
            _977 = fma(_52.colourTruncation, 1.0 - _52.gradientWeight, _52.gradientTruncation * _52.gradientWeight);
            break;
        }
        vec4 _724 = abs(textureLod(leftSampler, (_390 + vec2(0.5)) * _52.texelSize, 0.0) - textureLod(rightSampler, (_667 + vec2(0.5)) * _52.texelSize, 0.0));
        _977 = fma(1.0 - _52.gradientWeight, min(dot(_724.xyz, vec3(1.0)) * 0.3333333432674407958984375, _52.colourTruncation), _52.gradientWeight * min(_724.w, _52.gradientTruncation));
        break;
    } while(false);
    float _376 = _52.disparityBase + 3.0;
    float _978;
    do
    {
        vec2 _797 = _390 - vec2(_376, 0.0);
        if (_376 >= _52.disparityCount)
        {
            _978 = 1000000.0;
            break;
        }
        if (_797.x < 0.0)
        {
            _978 = fma(_52.colourTruncation, 1.0 - _52.gradientWeight, _52.gradientTruncation * _52.gradientWeight);
            break;
        }
        vec4 _854 = abs(textureLod(leftSampler, (_390 + vec2(0.5)) * _52.texelSize, 0.0) - textureLod(rightSampler, (_797 + vec2(0.5)) * _52.texelSize, 0.0));
        _978 = fma(1.0 - _52.gradientWeight, min(dot(_854.xyz, vec3(1.0)) * 0.3333333432674407958984375, _52.colourTruncation), _52.gradientWeight * min(_854.w, _52.gradientTruncation));
        break;
    } while(false);
    int _921 = int(_52.fx9_AlphaTest.x);
    if (!((_921 == 0) || (((_921 - 1) & ((_978 < _52.fx9_AlphaTest.y) ? 1 : ((_978 == _52.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_975, _976, _977, _978);
}

// ==== technique aLive_AggregateH, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _169 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _209 = _104;
    _209.x = _169.x;
    _209.y = _169.y;
    gl_Position = _209;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_AggregateH, pass P0: pixel (ps_3_0 ps_aggregateH)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _52;

layout(binding = 4) uniform sampler2D costSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _253 = dFdy(v_TEXCOORD0);
    vec2 _347 = fma((v_TEXCOORD0 - (_253 * 0.0078125)).xy, _52._imageSize, vec2(-0.5));
    int _291 = -_52.aggregationRadius;
    vec4 _425;
    _425 = vec4(0.0);
    for (int _424 = _291; _424 <= _52.aggregationRadius; )
    {
        _425 += textureLod(costSampler, ((_347 + (vec2(1.0, 0.0) * float(_424))) + vec2(0.5)) * _52.texelSize, 0.0);
        _424++;
        continue;
    }
    vec4 _338 = _425 / vec4(float((2 * _52.aggregationRadius) + 1));
    float _264 = _338.w;
    int _375 = int(_52.fx9_AlphaTest.x);
    if (!((_375 == 0) || (((_375 - 1) & ((_264 < _52.fx9_AlphaTest.y) ? 1 : ((_264 == _52.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _338;
}

// ==== technique aLive_AggregateV, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _169 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _209 = _104;
    _209.x = _169.x;
    _209.y = _169.y;
    gl_Position = _209;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_AggregateV, pass P0: pixel (ps_3_0 ps_aggregateV)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _52;

layout(binding = 4) uniform sampler2D costSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _253 = dFdy(v_TEXCOORD0);
    vec2 _347 = fma((v_TEXCOORD0 - (_253 * 0.0078125)).xy, _52._imageSize, vec2(-0.5));
    int _291 = -_52.aggregationRadius;
    vec4 _425;
    _425 = vec4(0.0);
    for (int _424 = _291; _424 <= _52.aggregationRadius; )
    {
        _425 += textureLod(costSampler, ((_347 + (vec2(0.0, 1.0) * float(_424))) + vec2(0.5)) * _52.texelSize, 0.0);
        _424++;
        continue;
    }
    vec4 _338 = _425 / vec4(float((2 * _52.aggregationRadius) + 1));
    float _264 = _338.w;
    int _375 = int(_52.fx9_AlphaTest.x);
    if (!((_375 == 0) || (((_375 - 1) & ((_264 < _52.fx9_AlphaTest.y) ? 1 : ((_264 == _52.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _338;
}

// ==== technique aLive_WinnerLeft, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _169 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _209 = _104;
    _209.x = _169.x;
    _209.y = _169.y;
    gl_Position = _209;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_WinnerLeft, pass P0: pixel (ps_3_0 ps_winnerLeft)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _44;

layout(binding = 5) uniform sampler2D previousSampler;
layout(binding = 6) uniform sampler2D winnerSampler;
layout(binding = 4) uniform sampler2D costSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _248 = dFdy(v_TEXCOORD0);
    vec2 _251 = (v_TEXCOORD0 - (_248 * 0.0078125)).xy;
    vec4 _280 = texture(previousSampler, _251);
    float _282 = (_44.disparityBase < 0.5) ? (-1.0) : _280.w;
    vec4 _285 = texture(winnerSampler, _251);
    vec4 _269 = texture(costSampler, _251);
    vec4 _417 = mix(_285, vec4(1000000.0, -1.0, -1.0, -1.0), bvec4(_44.disparityBase < 0.5));
    vec4 _411;
    if ((_417.y == (_44.disparityBase - 1.0)) && (_417.w < 0.0))
    {
        vec4 _405 = _417;
        _405.w = _269.x;
        _411 = _405;
    }
    else
    {
        _411 = _417;
    }
    vec4 _410;
    _410 = _411;
    float _326;
    vec4 _414;
    int _409 = 0;
    float _412 = _282;
    for (; _409 < 4; _412 = _326, _410 = _414, _409++)
    {
        _326 = _269[_409];
        if (_326 < _410.x)
        {
            _414 = vec4(_326, _44.disparityBase + float(_409), _412, (_409 < 3) ? _269[min((_409 + 1), 3)] : (-1.0));
        }
        else
        {
            _414 = _410;
        }
    }
    int _366 = int(_44.fx9_AlphaTest.x);
    if (!((_366 == 0) || (((_366 - 1) & ((_410.w < _44.fx9_AlphaTest.y) ? 1 : ((_410.w == _44.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _410;
}

// ==== technique aLive_WinnerRight, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _169 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _209 = _104;
    _209.x = _169.x;
    _209.y = _169.y;
    gl_Position = _209;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_WinnerRight, pass P0: pixel (ps_3_0 ps_winnerRight)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _63;

layout(binding = 4) uniform sampler2D costSampler;
layout(binding = 5) uniform sampler2D previousSampler;
layout(binding = 6) uniform sampler2D winnerSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _375 = dFdy(v_TEXCOORD0);
    vec2 _378 = (v_TEXCOORD0 - (_375 * 0.0078125)).xy;
    vec2 _475 = fma(_378, _63._imageSize, vec2(-0.5));
    float _883;
    do
    {
        vec2 _487 = _475 + vec2(_63.disparityBase, 0.0);
        if (_487.x > (_63._imageSize.x - 1.0))
        {
            _883 = 1000000.0;
            break;
        }
        _883 = textureLod(costSampler, (_487 + vec2(0.5)) * _63.texelSize, 0.0).x;
        break;
    } while(false);
    float _884;
    do
    {
        vec2 _543 = _475 + vec2(_63.disparityBase + 1.0, 0.0);
        if (_543.x > (_63._imageSize.x - 1.0))
        {
            _884 = 1000000.0;
            break;
        }
        _884 = textureLod(costSampler, (_543 + vec2(0.5)) * _63.texelSize, 0.0).y;
        break;
    } while(false);
    float _885;
    do
    {
        vec2 _599 = _475 + vec2(_63.disparityBase + 2.0, 0.0);
        if (_599.x > (_63._imageSize.x - 1.0))
        {
            _885 = 1000000.0;
            break;
        }
        _885 = textureLod(costSampler, (_599 + vec2(0.5)) * _63.texelSize, 0.0).z;
        break;
    } while(false);
    float _886;
    do
    {
        vec2 _655 = _475 + vec2(_63.disparityBase + 3.0, 0.0);
        if (_655.x > (_63._imageSize.x - 1.0))
        {
            _886 = 1000000.0;
            break;
        }
        _886 = textureLod(costSampler, (_655 + vec2(0.5)) * _63.texelSize, 0.0).w;
        break;
    } while(false);
    float _887;
    do
    {
        vec2 _711 = _475 + vec2(_63.disparityBase - 1.0, 0.0);
        if (_711.x > (_63._imageSize.x - 1.0))
        {
            _887 = 1000000.0;
            break;
        }
        _887 = textureLod(previousSampler, (_711 + vec2(0.5)) * _63.texelSize, 0.0).w;
        break;
    } while(false);
    float _457 = (_63.disparityBase < 0.5) ? (-1.0) : _887;
    vec4 _461 = texture(winnerSampler, _378);
    vec4 _418 = vec4(_883, _884, _885, _886);
    vec4 _897 = mix(_461, vec4(1000000.0, -1.0, -1.0, -1.0), bvec4(_63.disparityBase < 0.5));
    vec4 _891;
    if ((_897.y == (_63.disparityBase - 1.0)) && (_897.w < 0.0))
    {
        vec4 _876 = _897;
        _876.w = _418.x;
        _891 = _876;
    }
    else
    {
        _891 = _897;
    }
    vec4 _890;
    _890 = _891;
    float _789;
    vec4 _894;
    int _889 = 0;
    float _892 = _457;
    for (; _889 < 4; _892 = _789, _890 = _894, _889++)
    {
        _789 = _418[_889];
        if (_789 < _890.x)
        {
            _894 = vec4(_789, _63.disparityBase + float(_889), _892, (_889 < 3) ? _418[min((_889 + 1), 3)] : (-1.0));
        }
        else
        {
            _894 = _890;
        }
    }
    int _828 = int(_63.fx9_AlphaTest.x);
    if (!((_828 == 0) || (((_828 - 1) & ((_890.w < _63.fx9_AlphaTest.y) ? 1 : ((_890.w == _63.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _890;
}

// ==== technique aLive_Refine, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _169 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _209 = _104;
    _209.x = _169.x;
    _209.y = _169.y;
    gl_Position = _209;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_Refine, pass P0: pixel (ps_3_0 ps_refine)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _38;

layout(binding = 6) uniform sampler2D winnerSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _211 = dFdy(v_TEXCOORD0);
    vec4 _237 = texture(winnerSampler, (v_TEXCOORD0 - (_211 * 0.0078125)).xy);
    float _239 = _237.y;
    float _348;
    if ((((_237.z >= 0.0) && (_237.w >= 0.0)) && (_237.z < 1000000.0)) && (_237.w < 1000000.0))
    {
        float _264 = fma(-2.0, _237.x, _237.z) + _237.w;
        float _349;
        if (_264 > 0.0)
        {
            _349 = _239 + clamp((0.5 * (_237.z - _237.w)) / _264, -0.5, 0.5);
        }
        else
        {
            _349 = _239;
        }
        _348 = _349;
    }
    else
    {
        _348 = _239;
    }
    int _298 = int(_38.fx9_AlphaTest.x);
    if (!((_298 == 0) || (((_298 - 1) & ((1.0 < _38.fx9_AlphaTest.y) ? 1 : ((1.0 == _38.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_348, _237.x, 0.0, 1.0);
}

// ==== technique aLive_ConsistencyCheck, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _169 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _209 = _104;
    _209.x = _169.x;
    _209.y = _169.y;
    gl_Position = _209;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_ConsistencyCheck, pass P0: pixel (ps_3_0 ps_consistencyCheck)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _47;

layout(binding = 7) uniform sampler2D leftDisparitySampler;
layout(binding = 8) uniform sampler2D rightDisparitySampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _241 = dFdy(v_TEXCOORD0);
    vec2 _244 = (v_TEXCOORD0 - (_241 * 0.0078125)).xy;
    vec2 _329 = fma(_244, _47._imageSize, vec2(-0.5));
    vec4 _274 = texture(leftDisparitySampler, _244);
    float _275 = _274.x;
    float _281 = floor((_329.x - _275) + 0.5);
    bool _287 = _281 >= 0.0;
    int _356 = int(_47.fx9_AlphaTest.x);
    if (!((_356 == 0) || (((_356 - 1) & ((1.0 < _47.fx9_AlphaTest.y) ? 1 : ((1.0 == _47.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4((_287 && (abs(_275 - (_287 ? textureLod(rightDisparitySampler, (vec2(_281, _329.y) + vec2(0.5)) * _47.texelSize, 0.0).x : (-1.0))) <= _47.consistency)) ? _275 : (-1.0), 0.0, 0.0, 1.0);
}

// ==== technique aLive_ConsistencyCheckRight, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _169 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _209 = _104;
    _209.x = _169.x;
    _209.y = _169.y;
    gl_Position = _209;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_ConsistencyCheckRight, pass P0: pixel (ps_3_0 ps_consistencyCheckRight)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _47;

layout(binding = 8) uniform sampler2D rightDisparitySampler;
layout(binding = 7) uniform sampler2D leftDisparitySampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _244 = dFdy(v_TEXCOORD0);
    vec2 _247 = (v_TEXCOORD0 - (_244 * 0.0078125)).xy;
    vec2 _335 = fma(_247, _47._imageSize, vec2(-0.5));
    vec4 _277 = texture(rightDisparitySampler, _247);
    float _278 = _277.x;
    float _284 = floor((_335.x + _278) + 0.5);
    bool _293 = _284 <= (_47._imageSize.x - 1.0);
    int _362 = int(_47.fx9_AlphaTest.x);
    if (!((_362 == 0) || (((_362 - 1) & ((1.0 < _47.fx9_AlphaTest.y) ? 1 : ((1.0 == _47.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4((_293 && (abs(_278 - (_293 ? textureLod(leftDisparitySampler, (vec2(_284, _335.y) + vec2(0.5)) * _47.texelSize, 0.0).x : (-1.0))) <= _47.consistency)) ? _278 : (-1.0), 0.0, 0.0, 1.0);
}

// ==== technique aLive_FillHoles, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _169 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _209 = _104;
    _209.x = _169.x;
    _209.y = _169.y;
    gl_Position = _209;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_FillHoles, pass P0: pixel (ps_3_0 ps_fillHoles)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float disparityBase;
    float disparityCount;
    float colourTruncation;
    float gradientTruncation;
    float gradientWeight;
    int aggregationRadius;
    float consistency;
    int holeSearch;
} _47;

layout(binding = 7) uniform sampler2D leftDisparitySampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _311 = dFdy(v_TEXCOORD0);
    vec2 _314 = (v_TEXCOORD0 - (_311 * 0.0078125)).xy;
    vec2 _469 = fma(_314, _47._imageSize, vec2(-0.5));
    vec4 _346 = texture(leftDisparitySampler, _314);
    float _347 = _346.x;
    float _563;
    if (_347 < 0.0)
    {
        float _561;
        float _562;
        _562 = -1.0;
        _561 = -1.0;
        float _568;
        float _569;
        for (int _560 = 1; (_560 <= _47.holeSearch) && ((_561 < 0.0) || (_562 < 0.0)); _562 = _569, _561 = _568, _560++)
        {
            if ((_561 < 0.0) && ((_469.x - float(_560)) >= 0.0))
            {
                _568 = textureLod(leftDisparitySampler, ((_469 - vec2(float(_560), 0.0)) + vec2(0.5)) * _47.texelSize, 0.0).x;
            }
            else
            {
                _568 = _561;
            }
            if ((_562 < 0.0) && ((_469.x + float(_560)) <= (_47._imageSize.x - 1.0)))
            {
                _569 = textureLod(leftDisparitySampler, ((_469 + vec2(float(_560), 0.0)) + vec2(0.5)) * _47.texelSize, 0.0).x;
            }
            else
            {
                _569 = _562;
            }
        }
        _563 = max((_561 < 0.0) ? _562 : ((_562 < 0.0) ? _561 : min(_561, _562)), 0.0);
    }
    else
    {
        _563 = _347;
    }
    int _513 = int(_47.fx9_AlphaTest.x);
    if (!((_513 == 0) || (((_513 - 1) & ((1.0 < _47.fx9_AlphaTest.y) ? 1 : ((1.0 == _47.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_563, 0.0, 0.0, 1.0);
}

