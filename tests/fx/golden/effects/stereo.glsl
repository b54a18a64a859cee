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
} _54;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _244 = dFdy(v_TEXCOORD0);
    vec2 _247 = (v_TEXCOORD0 - (_244 * 0.0078125)).xy;
    vec2 _303 = fma(_247, _54._imageSize, vec2(-0.5));
    float _282 = 0.5 * (dot(textureLod(clampSampler0, (_303 + vec2(1.5, 0.5)) * _54.texelSize, 0.0).xyz, vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625)) - dot(textureLod(clampSampler0, (_303 + vec2(-0.5, 0.5)) * _54.texelSize, 0.0).xyz, vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625)));
    vec4 _286 = texture(clampSampler0, _247);
    if (!((_54.fx9_AlphaTest.x == 0.0) || (mod(floor((_54.fx9_AlphaTest.x - 1.0) / ((_282 < _54.fx9_AlphaTest.y) ? 1.0 : ((_282 == _54.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_286.xyz, _282);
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
} _51;

layout(binding = 2) uniform sampler2D leftSampler;
layout(binding = 3) uniform sampler2D rightSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _329 = dFdy(v_TEXCOORD0);
    vec2 _391 = fma((v_TEXCOORD0 - (_329 * 0.0078125)).xy, _51._imageSize, vec2(-0.5));
    float _977;
    do
    {
        vec2 _408 = _391 - vec2(_51.disparityBase, 0.0);
        if (_51.disparityBase >= _51.disparityCount)
        {
            _977 = 1000000.0;
            break;
        }
        if (_408.x < 0.0)
        {
            _977 = fma(_51.colourTruncation, 1.0 - _51.gradientWeight, _51.gradientTruncation * _51.gradientWeight);
            break;
        }
        vec4 _465 = abs(textureLod(leftSampler, (_391 + vec2(0.5)) * _51.texelSize, 0.0) - textureLod(rightSampler, (_408 + vec2(0.5)) * _51.texelSize, 0.0));
        _977 = fma(1.0 - _51.gradientWeight, min(dot(_465.xyz, vec3(1.0)) * 0.3333333432674407958984375, _51.colourTruncation), _51.gradientWeight * min(_465.w, _51.gradientTruncation));
        break;
    } while(false);
    float _367 = _51.disparityBase + 1.0;
    float _978;
    do
    {
        vec2 _538 = _391 - vec2(_367, 0.0);
        if (_367 >= _51.disparityCount)
        {
            _978 = 1000000.0;
            break;
        }
        if (_538.x < 0.0)
        {
            _978 = fma(_51.colourTruncation, 1.0 - _51.gradientWeight, _51.gradientTruncation * _51.gradientWeight);
            break;
        }
        vec4 _595 = abs(textureLod(leftSampler, (_391 + vec2(0.5)) * _51.texelSize, 0.0) - textureLod(rightSampler, (_538 + vec2(0.5)) * _51.texelSize, 0.0));
        _978 = fma(1.0 - _51.gradientWeight, min(dot(_595.xyz, vec3(1.0)) * 0.3333333432674407958984375, _51.colourTruncation), _51.gradientWeight * min(_595.w, _51.gradientTruncation));
        break;
    } while(false);
    float _372 = _51.disparityBase + 2.0;
    float _979;
    do
    {
        vec2 _668 = _391 - vec2(_372, 0.0);
        if (_372 >= _51.disparityCount)
        {
            _979 = 1000000.0;
            break;
        }
        if (_668.x < 0.0)
        {
            _979 = fma(_51.colourTruncation, 1.0 - _51.gradientWeight, _51.gradientTruncation * _51.gradientWeight);
            break;
        }
        vec4 _725 = abs(textureLod(leftSampler, (_391 + vec2(0.5)) * _51.texelSize, 0.0) - textureLod(rightSampler, (_668 + vec2(0.5)) * _51.texelSize, 0.0));
        _979 = fma(1.0 - _51.gradientWeight, min(dot(_725.xyz, vec3(1.0)) * 0.3333333432674407958984375, _51.colourTruncation), _51.gradientWeight * min(_725.w, _51.gradientTruncation));
        break;
    } while(false);
    float _377 = _51.disparityBase + 3.0;
    float _980;
    do
    {
        vec2 _798 = _391 - vec2(_377, 0.0);
        if (_377 >= _51.disparityCount)
        {
            _980 = 1000000.0;
            break;
        }
        if (_798.x < 0.0)
        {
            _980 = fma(_51.colourTruncation, 1.0 - _51.gradientWeight, _51.gradientTruncation * _51.gradientWeight);
            break;
        }
        vec4 _855 = abs(textureLod(leftSampler, (_391 + vec2(0.5)) * _51.texelSize, 0.0) - textureLod(rightSampler, (_798 + vec2(0.5)) * _51.texelSize, 0.0));
        _980 = fma(1.0 - _51.gradientWeight, min(dot(_855.xyz, vec3(1.0)) * 0.3333333432674407958984375, _51.colourTruncation), _51.gradientWeight * min(_855.w, _51.gradientTruncation));
        break;
    } while(false);
    if (!((_51.fx9_AlphaTest.x == 0.0) || (mod(floor((_51.fx9_AlphaTest.x - 1.0) / ((_980 < _51.fx9_AlphaTest.y) ? 1.0 : ((_980 == _51.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_977, _978, _979, _980);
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
} _51;

layout(binding = 4) uniform sampler2D costSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _255 = dFdy(v_TEXCOORD0);
    vec2 _349 = fma((v_TEXCOORD0 - (_255 * 0.0078125)).xy, _51._imageSize, vec2(-0.5));
    int _293 = -_51.aggregationRadius;
    vec4 _428;
    _428 = vec4(0.0);
    for (int _427 = _293; _427 <= _51.aggregationRadius; )
    {
        _428 += textureLod(costSampler, ((_349 + (vec2(1.0, 0.0) * float(_427))) + vec2(0.5)) * _51.texelSize, 0.0);
        _427++;
        continue;
    }
    vec4 _340 = _428 / vec4(float((2 * _51.aggregationRadius) + 1));
    float _266 = _340.w;
    if (!((_51.fx9_AlphaTest.x == 0.0) || (mod(floor((_51.fx9_AlphaTest.x - 1.0) / ((_266 < _51.fx9_AlphaTest.y) ? 1.0 : ((_266 == _51.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _340;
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
} _51;

layout(binding = 4) uniform sampler2D costSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _255 = dFdy(v_TEXCOORD0);
    vec2 _349 = fma((v_TEXCOORD0 - (_255 * 0.0078125)).xy, _51._imageSize, vec2(-0.5));
    int _293 = -_51.aggregationRadius;
    vec4 _428;
    _428 = vec4(0.0);
    for (int _427 = _293; _427 <= _51.aggregationRadius; )
    {
        _428 += textureLod(costSampler, ((_349 + (vec2(0.0, 1.0) * float(_427))) + vec2(0.5)) * _51.texelSize, 0.0);
        _427++;
        continue;
    }
    vec4 _340 = _428 / vec4(float((2 * _51.aggregationRadius) + 1));
    float _266 = _340.w;
    if (!((_51.fx9_AlphaTest.x == 0.0) || (mod(floor((_51.fx9_AlphaTest.x - 1.0) / ((_266 < _51.fx9_AlphaTest.y) ? 1.0 : ((_266 == _51.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _340;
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
} _43;

layout(binding = 5) uniform sampler2D previousSampler;
layout(binding = 6) uniform sampler2D winnerSampler;
layout(binding = 4) uniform sampler2D costSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _250 = dFdy(v_TEXCOORD0);
    vec2 _253 = (v_TEXCOORD0 - (_250 * 0.0078125)).xy;
    vec4 _282 = texture(previousSampler, _253);
    float _284 = (_43.disparityBase < 0.5) ? (-1.0) : _282.w;
    vec4 _287 = texture(winnerSampler, _253);
    vec4 _271 = texture(costSampler, _253);
    vec4 _420 = mix(_287, vec4(1000000.0, -1.0, -1.0, -1.0), bvec4(_43.disparityBase < 0.5));
    vec4 _414;
    if ((_420.y == (_43.disparityBase - 1.0)) && (_420.w < 0.0))
    {
        vec4 _408 = _420;
        _408.w = _271.x;
        _414 = _408;
    }
    else
    {
        _414 = _420;
    }
    vec4 _413;
    _413 = _414;
    float _328;
    vec4 _417;
    int _412 = 0;
    float _415 = _284;
    for (; _412 < 4; _415 = _328, _413 = _417, _412++)
    {
        _328 = _271[_412];
        if (_328 < _413.x)
        {
            _417 = vec4(_328, _43.disparityBase + float(_412), _415, (_412 < 3) ? _271[min((_412 + 1), 3)] : (-1.0));
        }
        else
        {
            _417 = _413;
        }
    }
    if (!((_43.fx9_AlphaTest.x == 0.0) || (mod(floor((_43.fx9_AlphaTest.x - 1.0) / ((_413.w < _43.fx9_AlphaTest.y) ? 1.0 : ((_413.w == _43.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _413;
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
    vec4 _377 = dFdy(v_TEXCOORD0);
    vec2 _380 = (v_TEXCOORD0 - (_377 * 0.0078125)).xy;
    vec2 _477 = fma(_380, _63._imageSize, vec2(-0.5));
    float _886;
    do
    {
        vec2 _489 = _477 + vec2(_63.disparityBase, 0.0);
        if (_489.x > (_63._imageSize.x - 1.0))
        {
            _886 = 1000000.0;
            break;
        }
        _886 = textureLod(costSampler, (_489 + vec2(0.5)) * _63.texelSize, 0.0).x;
        break;
    } while(false);
    float _887;
    do
    {
        vec2 _545 = _477 + vec2(_63.disparityBase + 1.0, 0.0);
        if (_545.x > (_63._imageSize.x - 1.0))
        {
            _887 = 1000000.0;
            break;
        }
        _887 = textureLod(costSampler, (_545 + vec2(0.5)) * _63.texelSize, 0.0).y;
        break;
    } while(false);
    float _888;
    do
    {
        vec2 _601 = _477 + vec2(_63.disparityBase + 2.0, 0.0);
        if (_601.x > (_63._imageSize.x - 1.0))
        {
            _888 = 1000000.0;
            break;
        }
        _888 = textureLod(costSampler, (_601 + vec2(0.5)) * _63.texelSize, 0.0).z;
        break;
    } while(false);
    float _889;
    do
    {
        vec2 _657 = _477 + vec2(_63.disparityBase + 3.0, 0.0);
        if (_657.x > (_63._imageSize.x - 1.0))
        {
            _889 = 1000000.0;
            break;
        }
        _889 = textureLod(costSampler, (_657 + vec2(0.5)) * _63.texelSize, 0.0).w;
        break;
    } while(false);
    float _890;
    do
    {
        vec2 _713 = _477 + vec2(_63.disparityBase - 1.0, 0.0);
        if (_713.x > (_63._imageSize.x - 1.0))
        {
            _890 = 1000000.0;
            break;
        }
        _890 = textureLod(previousSampler, (_713 + vec2(0.5)) * _63.texelSize, 0.0).w;
        break;
    } while(false);
    float _459 = (_63.disparityBase < 0.5) ? (-1.0) : _890;
    vec4 _463 = texture(winnerSampler, _380);
    vec4 _420 = vec4(_886, _887, _888, _889);
    vec4 _900 = mix(_463, vec4(1000000.0, -1.0, -1.0, -1.0), bvec4(_63.disparityBase < 0.5));
    vec4 _894;
    if ((_900.y == (_63.disparityBase - 1.0)) && (_900.w < 0.0))
    {
        vec4 _879 = _900;
        _879.w = _420.x;
        _894 = _879;
    }
    else
    {
        _894 = _900;
    }
    vec4 _893;
    _893 = _894;
    float _791;
    vec4 _897;
    int _892 = 0;
    float _895 = _459;
    for (; _892 < 4; _895 = _791, _893 = _897, _892++)
    {
        _791 = _420[_892];
        if (_791 < _893.x)
        {
            _897 = vec4(_791, _63.disparityBase + float(_892), _895, (_892 < 3) ? _420[min((_892 + 1), 3)] : (-1.0));
        }
        else
        {
            _897 = _893;
        }
    }
    if (!((_63.fx9_AlphaTest.x == 0.0) || (mod(floor((_63.fx9_AlphaTest.x - 1.0) / ((_893.w < _63.fx9_AlphaTest.y) ? 1.0 : ((_893.w == _63.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _893;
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
} _37;

layout(binding = 6) uniform sampler2D winnerSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _210 = dFdy(v_TEXCOORD0);
    vec4 _236 = texture(winnerSampler, (v_TEXCOORD0 - (_210 * 0.0078125)).xy);
    float _238 = _236.y;
    float _348;
    if ((((_236.z >= 0.0) && (_236.w >= 0.0)) && (_236.z < 1000000.0)) && (_236.w < 1000000.0))
    {
        float _263 = fma(-2.0, _236.x, _236.z) + _236.w;
        float _349;
        if (_263 > 0.0)
        {
            _349 = _238 + clamp((0.5 * (_236.z - _236.w)) / _263, -0.5, 0.5);
        }
        else
        {
            _349 = _238;
        }
        _348 = _349;
    }
    else
    {
        _348 = _238;
    }
    if (!((_37.fx9_AlphaTest.x == 0.0) || (mod(floor((_37.fx9_AlphaTest.x - 1.0) / ((1.0 < _37.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _37.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_348, _236.x, 0.0, 1.0);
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
} _46;

layout(binding = 7) uniform sampler2D leftDisparitySampler;
layout(binding = 8) uniform sampler2D rightDisparitySampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _242 = dFdy(v_TEXCOORD0);
    vec2 _245 = (v_TEXCOORD0 - (_242 * 0.0078125)).xy;
    vec2 _330 = fma(_245, _46._imageSize, vec2(-0.5));
    vec4 _275 = texture(leftDisparitySampler, _245);
    float _276 = _275.x;
    float _282 = floor((_330.x - _276) + 0.5);
    bool _288 = _282 >= 0.0;
    if (!((_46.fx9_AlphaTest.x == 0.0) || (mod(floor((_46.fx9_AlphaTest.x - 1.0) / ((1.0 < _46.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _46.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4((_288 && (abs(_276 - (_288 ? textureLod(rightDisparitySampler, (vec2(_282, _330.y) + vec2(0.5)) * _46.texelSize, 0.0).x : (-1.0))) <= _46.consistency)) ? _276 : (-1.0), 0.0, 0.0, 1.0);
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
} _46;

layout(binding = 8) uniform sampler2D rightDisparitySampler;
layout(binding = 7) uniform sampler2D leftDisparitySampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _245 = dFdy(v_TEXCOORD0);
    vec2 _248 = (v_TEXCOORD0 - (_245 * 0.0078125)).xy;
    vec2 _336 = fma(_248, _46._imageSize, vec2(-0.5));
    vec4 _278 = texture(rightDisparitySampler, _248);
    float _279 = _278.x;
    float _285 = floor((_336.x + _279) + 0.5);
    bool _294 = _285 <= (_46._imageSize.x - 1.0);
    if (!((_46.fx9_AlphaTest.x == 0.0) || (mod(floor((_46.fx9_AlphaTest.x - 1.0) / ((1.0 < _46.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _46.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4((_294 && (abs(_279 - (_294 ? textureLod(leftDisparitySampler, (vec2(_285, _336.y) + vec2(0.5)) * _46.texelSize, 0.0).x : (-1.0))) <= _46.consistency)) ? _279 : (-1.0), 0.0, 0.0, 1.0);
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
} _46;

layout(binding = 7) uniform sampler2D leftDisparitySampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _313 = dFdy(v_TEXCOORD0);
    vec2 _316 = (v_TEXCOORD0 - (_313 * 0.0078125)).xy;
    vec2 _471 = fma(_316, _46._imageSize, vec2(-0.5));
    vec4 _348 = texture(leftDisparitySampler, _316);
    float _349 = _348.x;
    float _566;
    if (_349 < 0.0)
    {
        float _564;
        float _565;
        _565 = -1.0;
        _564 = -1.0;
        float _571;
        float _572;
        for (int _563 = 1; (_563 <= _46.holeSearch) && ((_564 < 0.0) || (_565 < 0.0)); _565 = _572, _564 = _571, _563++)
        {
            if ((_564 < 0.0) && ((_471.x - float(_563)) >= 0.0))
            {
                _571 = textureLod(leftDisparitySampler, ((_471 - vec2(float(_563), 0.0)) + vec2(0.5)) * _46.texelSize, 0.0).x;
            }
            else
            {
                _571 = _564;
            }
            if ((_565 < 0.0) && ((_471.x + float(_563)) <= (_46._imageSize.x - 1.0)))
            {
                _572 = textureLod(leftDisparitySampler, ((_471 + vec2(float(_563), 0.0)) + vec2(0.5)) * _46.texelSize, 0.0).x;
            }
            else
            {
                _572 = _565;
            }
        }
        _566 = max((_564 < 0.0) ? _565 : ((_565 < 0.0) ? _564 : min(_564, _565)), 0.0);
    }
    else
    {
        _566 = _349;
    }
    if (!((_46.fx9_AlphaTest.x == 0.0) || (mod(floor((_46.fx9_AlphaTest.x - 1.0) / ((1.0 < _46.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _46.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_566, 0.0, 0.0, 1.0);
}

