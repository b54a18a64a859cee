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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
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
    int nmsRadius;
    uint nmsCircle;
} _45;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _255 = dFdy(v_TEXCOORD0);
    vec2 _258 = (v_TEXCOORD0 - (_255 * 0.0078125)).xy;
    vec4 _288 = texture(clampSampler0, _258);
    float _289 = _288.x;
    bool _425;
    _425 = _289 > _45.cornerThreshold;
    bool _428;
    for (int _424 = -2; _424 <= 2; _425 = _428, _424++)
    {
        _428 = _425;
        bool _431;
        for (int _426 = -2; _426 <= 2; _428 = _431, _426++)
        {
            if (((_426 != 0) || (_424 != 0)) && (false || (float((_426 * _426) + (_424 * _424)) <= 5.0)))
            {
                vec4 _337 = texture(clampSampler0, fma(vec2(float(_426), float(_424)), _45.texelSize, _258));
                float _338 = _337.x;
                _431 = _428 && (!(((_424 < 0) || ((_424 == 0) && (_426 < 0))) ? (_338 >= _289) : (_338 > _289)));
            }
            else
            {
                _431 = _428;
            }
        }
    }
    vec4 _369 = mix(vec4(0.0, 0.0, 0.0, 1.0), vec4(1.0), bvec4(_425));
    float _268 = _369.w;
    int _382 = int(_45.fx9_AlphaTest.x);
    if (!((_382 == 0) || (((_382 - 1) & ((_268 < _45.fx9_AlphaTest.y) ? 1 : ((_268 == _45.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _369;
}

