// ==== technique aLive_GreyConversion, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _79;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _107 = a_POSITION0;
    vec2 _165 = _107.xy + (vec2(_79.fx9_RenderTargetSize.z, _79.fx9_RenderTargetSize.w * (-0.984375)) * _107.w);
    vec4 _205 = _107;
    _205.x = _165.x;
    _205.y = _165.y;
    gl_Position = _205;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_GreyConversion, pass P0: pixel (ps_3_0 ps_greyConversion)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _42;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _169 = dFdy(v_TEXCOORD0);
    vec4 _193 = texture(clampSampler0, (v_TEXCOORD0 - (_169 * 0.0078125)).xy);
    float _196 = dot(_193.xyz, vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625));
    int _217 = int(_42.fx9_AlphaTest.x);
    if (!((_217 == 0) || (((_217 - 1) & ((1.0 < _42.fx9_AlphaTest.y) ? 1 : ((1.0 == _42.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_196, _196, _196, 1.0);
}

// ==== technique aLive_PrewittProducts, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _79;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _107 = a_POSITION0;
    vec2 _165 = _107.xy + (vec2(_79.fx9_RenderTargetSize.z, _79.fx9_RenderTargetSize.w * (-0.984375)) * _107.w);
    vec4 _205 = _107;
    _205.x = _165.x;
    _205.y = _165.y;
    gl_Position = _205;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_PrewittProducts, pass P0: pixel (ps_3_0 ps_prewittProducts)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _49;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _257 = dFdy(v_TEXCOORD0);
    vec2 _260 = (v_TEXCOORD0 - (_257 * 0.0078125)).xy;
    vec4 _369 = texture(clampSampler0, fma(vec2(-1.0), _49.texelSize, _260));
    float _370 = _369.x;
    vec4 _380 = texture(clampSampler0, fma(vec2(0.0, -1.0), _49.texelSize, _260));
    vec4 _391 = texture(clampSampler0, fma(vec2(1.0, -1.0), _49.texelSize, _260));
    float _392 = _391.x;
    vec4 _402 = texture(clampSampler0, fma(vec2(-1.0, 0.0), _49.texelSize, _260));
    vec4 _413 = texture(clampSampler0, fma(vec2(1.0, 0.0), _49.texelSize, _260));
    vec4 _424 = texture(clampSampler0, fma(vec2(-1.0, 1.0), _49.texelSize, _260));
    float _425 = _424.x;
    vec4 _435 = texture(clampSampler0, fma(vec2(0.0, 1.0), _49.texelSize, _260));
    vec4 _446 = texture(clampSampler0, _260 + _49.texelSize);
    float _447 = _446.x;
    float _333 = (((_392 + _413.x) + _447) - ((_370 + _402.x) + _425)) * 0.16666667163372039794921875;
    float _346 = (((_425 + _435.x) + _447) - ((_370 + _380.x) + _392)) * 0.16666667163372039794921875;
    int _459 = int(_49.fx9_AlphaTest.x);
    if (!((_459 == 0) || (((_459 - 1) & ((1.0 < _49.fx9_AlphaTest.y) ? 1 : ((1.0 == _49.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_333 * _333, _346 * _346, _333 * _346, 1.0);
}

// ==== technique aLive_HorizontalConvolution, pass P0: vertex (vs_3_0 vs_horConvolution)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _113;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_TEXCOORD2;

void main()
{
    vec4 _165 = a_POSITION0;
    vec2 _253 = vec2(_113.horConv_horTexelStride, 0.0);
    vec2 _243 = _165.xy + (vec2(_113.fx9_RenderTargetSize.z, _113.fx9_RenderTargetSize.w * (-0.984375)) * _165.w);
    vec4 _351 = _165;
    _351.x = _243.x;
    _351.y = _243.y;
    gl_Position = _351;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - _253, a_TEXCOORD0 - (_253 * 2.0));
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + _253, a_TEXCOORD0 + (_253 * 2.0));
}

// ==== technique aLive_HorizontalConvolution, pass P0: pixel (ps_3_0 ps_horConvolution)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _54;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _255 = dFdy(v_TEXCOORD0);
    vec4 _262 = dFdy(v_TEXCOORD1);
    vec4 _264 = v_TEXCOORD1 - (_262 * 0.0078125);
    vec4 _268 = dFdy(v_TEXCOORD2);
    vec4 _270 = v_TEXCOORD2 - (_268 * 0.0078125);
    vec4 _318 = texture(clampSampler0, _264.zw);
    vec4 _326 = texture(clampSampler0, _264.xy);
    vec4 _334 = texture(clampSampler0, (v_TEXCOORD0 - (_255 * 0.0078125)).xy);
    vec4 _343 = texture(clampSampler0, _270.xy);
    vec4 _352 = texture(clampSampler0, _270.zw);
    vec4 _357 = (((((_318 * _54.horConv_weightDistribution[0]) + (_326 * _54.horConv_weightDistribution[1])) + (_334 * _54.horConv_weightDistribution[2])) + (_343 * _54.horConv_weightDistribution[3])) + (_352 * _54.horConv_weightDistribution[4])) * _54.horConv_normalisationFactor;
    float _293 = _357.w;
    int _369 = int(_54.fx9_AlphaTest.x);
    if (!((_369 == 0) || (((_369 - 1) & ((_293 < _54.fx9_AlphaTest.y) ? 1 : ((_293 == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _357;
}

// ==== technique aLive_VerticalConvolution, pass P0: vertex (vs_3_0 vs_verConvolution)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _113;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_TEXCOORD2;

void main()
{
    vec4 _165 = a_POSITION0;
    vec2 _253 = vec2(0.0, _113.verConv_verTexelStride);
    vec2 _243 = _165.xy + (vec2(_113.fx9_RenderTargetSize.z, _113.fx9_RenderTargetSize.w * (-0.984375)) * _165.w);
    vec4 _351 = _165;
    _351.x = _243.x;
    _351.y = _243.y;
    gl_Position = _351;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - _253, a_TEXCOORD0 - (_253 * 2.0));
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + _253, a_TEXCOORD0 + (_253 * 2.0));
}

// ==== technique aLive_VerticalConvolution, pass P0: pixel (ps_3_0 ps_verConvolution)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _54;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _255 = dFdy(v_TEXCOORD0);
    vec4 _262 = dFdy(v_TEXCOORD1);
    vec4 _264 = v_TEXCOORD1 - (_262 * 0.0078125);
    vec4 _268 = dFdy(v_TEXCOORD2);
    vec4 _270 = v_TEXCOORD2 - (_268 * 0.0078125);
    vec4 _318 = texture(clampSampler0, _264.zw);
    vec4 _326 = texture(clampSampler0, _264.xy);
    vec4 _334 = texture(clampSampler0, (v_TEXCOORD0 - (_255 * 0.0078125)).xy);
    vec4 _343 = texture(clampSampler0, _270.xy);
    vec4 _352 = texture(clampSampler0, _270.zw);
    vec4 _357 = (((((_318 * _54.verConv_weightDistribution[0]) + (_326 * _54.verConv_weightDistribution[1])) + (_334 * _54.verConv_weightDistribution[2])) + (_343 * _54.verConv_weightDistribution[3])) + (_352 * _54.verConv_weightDistribution[4])) * _54.verConv_normalisationFactor;
    float _293 = _357.w;
    int _369 = int(_54.fx9_AlphaTest.x);
    if (!((_369 == 0) || (((_369 - 1) & ((_293 < _54.fx9_AlphaTest.y) ? 1 : ((_293 == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _357;
}

// ==== technique aLive_Cornerness, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _79;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _107 = a_POSITION0;
    vec2 _165 = _107.xy + (vec2(_79.fx9_RenderTargetSize.z, _79.fx9_RenderTargetSize.w * (-0.984375)) * _107.w);
    vec4 _205 = _107;
    _205.x = _165.x;
    _205.y = _165.y;
    gl_Position = _205;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_Cornerness, pass P0: pixel (ps_3_0 ps_cornerness)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _43;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _190 = dFdy(v_TEXCOORD0);
    vec4 _219 = texture(clampSampler0, (v_TEXCOORD0 - (_190 * 0.0078125)).xy);
    float _236 = _219.x + _219.y;
    float _242 = fma(-(_43.harrisK * _236), _236, fma(_219.x, _219.y, -(_219.z * _219.z)));
    int _260 = int(_43.fx9_AlphaTest.x);
    if (!((_260 == 0) || (((_260 - 1) & ((1.0 < _43.fx9_AlphaTest.y) ? 1 : ((1.0 == _43.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_242, _242, _242, 1.0);
}

// ==== technique aLive_CornerSelection, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _79;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _107 = a_POSITION0;
    vec2 _165 = _107.xy + (vec2(_79.fx9_RenderTargetSize.z, _79.fx9_RenderTargetSize.w * (-0.984375)) * _107.w);
    vec4 _205 = _107;
    _205.x = _165.x;
    _205.y = _165.y;
    gl_Position = _205;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique aLive_CornerSelection, pass P0: pixel (ps_3_0 ps_nonMaximalSuppression)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    float horConv_weightDistribution[5];
    float verConv_weightDistribution[5];
    float horConv_normalisationFactor;
    float verConv_normalisationFactor;
    float horConv_horTexelStride;
    float verConv_verTexelStride;
    float harrisK;
    float cornerThreshold;
} _43;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _244 = dFdy(v_TEXCOORD0);
    vec2 _247 = (v_TEXCOORD0 - (_244 * 0.0078125)).xy;
    vec4 _277 = texture(clampSampler0, _247);
    float _278 = _277.x;
    bool _400;
    _400 = _278 > _43.cornerThreshold;
    bool _403;
    for (int _399 = -2; _399 <= 2; _400 = _403, _399++)
    {
        _403 = _400;
        bool _406;
        for (int _401 = -2; _401 <= 2; _403 = _406, _401++)
        {
            if (((_401 != 0) || (_399 != 0)) && (((_401 * _401) + (_399 * _399)) <= 5))
            {
                vec4 _317 = texture(clampSampler0, fma(vec2(float(_401), float(_399)), _43.texelSize, _247));
                float _318 = _317.x;
                _406 = _403 && (!(((_399 < 0) || ((_399 == 0) && (_401 < 0))) ? (_318 >= _278) : (_318 > _278)));
            }
            else
            {
                _406 = _403;
            }
        }
    }
    vec4 _349 = mix(vec4(0.0, 0.0, 0.0, 1.0), vec4(1.0), bvec4(_400));
    float _257 = _349.w;
    int _362 = int(_43.fx9_AlphaTest.x);
    if (!((_362 == 0) || (((_362 - 1) & ((_257 < _43.fx9_AlphaTest.y) ? 1 : ((_257 == _43.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _349;
}

