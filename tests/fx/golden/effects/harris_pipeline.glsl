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
    vec4 _184 = texture(clampSampler0, v_TEXCOORD0.xy);
    float _187 = dot(_184.xyz, vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625));
    int _208 = int(_42.fx9_AlphaTest.x);
    if (!((_208 == 0) || (((_208 - 1) & ((1.0 < _42.fx9_AlphaTest.y) ? 1 : ((1.0 == _42.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_187, _187, _187, 1.0);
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
    vec4 _360 = texture(clampSampler0, fma(vec2(-1.0), _49.texelSize, v_TEXCOORD0.xy));
    float _361 = _360.x;
    vec4 _371 = texture(clampSampler0, fma(vec2(0.0, -1.0), _49.texelSize, v_TEXCOORD0.xy));
    vec4 _382 = texture(clampSampler0, fma(vec2(1.0, -1.0), _49.texelSize, v_TEXCOORD0.xy));
    float _383 = _382.x;
    vec4 _393 = texture(clampSampler0, fma(vec2(-1.0, 0.0), _49.texelSize, v_TEXCOORD0.xy));
    vec4 _404 = texture(clampSampler0, fma(vec2(1.0, 0.0), _49.texelSize, v_TEXCOORD0.xy));
    vec4 _415 = texture(clampSampler0, fma(vec2(-1.0, 1.0), _49.texelSize, v_TEXCOORD0.xy));
    float _416 = _415.x;
    vec4 _426 = texture(clampSampler0, fma(vec2(0.0, 1.0), _49.texelSize, v_TEXCOORD0.xy));
    vec4 _437 = texture(clampSampler0, v_TEXCOORD0.xy + _49.texelSize);
    float _438 = _437.x;
    float _324 = (((_383 + _404.x) + _438) - ((_361 + _393.x) + _416)) * 0.16666667163372039794921875;
    float _337 = (((_416 + _426.x) + _438) - ((_361 + _371.x) + _383)) * 0.16666667163372039794921875;
    int _450 = int(_49.fx9_AlphaTest.x);
    if (!((_450 == 0) || (((_450 - 1) & ((1.0 < _49.fx9_AlphaTest.y) ? 1 : ((1.0 == _49.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_324 * _324, _337 * _337, _324 * _337, 1.0);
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
    vec4 _293 = texture(clampSampler0, v_TEXCOORD1.zw);
    vec4 _301 = texture(clampSampler0, v_TEXCOORD1.xy);
    vec4 _309 = texture(clampSampler0, v_TEXCOORD0.xy);
    vec4 _318 = texture(clampSampler0, v_TEXCOORD2.xy);
    vec4 _327 = texture(clampSampler0, v_TEXCOORD2.zw);
    vec4 _332 = (((((_293 * _54.horConv_weightDistribution[0]) + (_301 * _54.horConv_weightDistribution[1])) + (_309 * _54.horConv_weightDistribution[2])) + (_318 * _54.horConv_weightDistribution[3])) + (_327 * _54.horConv_weightDistribution[4])) * _54.horConv_normalisationFactor;
    float _268 = _332.w;
    int _344 = int(_54.fx9_AlphaTest.x);
    if (!((_344 == 0) || (((_344 - 1) & ((_268 < _54.fx9_AlphaTest.y) ? 1 : ((_268 == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _332;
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
    vec4 _293 = texture(clampSampler0, v_TEXCOORD1.zw);
    vec4 _301 = texture(clampSampler0, v_TEXCOORD1.xy);
    vec4 _309 = texture(clampSampler0, v_TEXCOORD0.xy);
    vec4 _318 = texture(clampSampler0, v_TEXCOORD2.xy);
    vec4 _327 = texture(clampSampler0, v_TEXCOORD2.zw);
    vec4 _332 = (((((_293 * _54.verConv_weightDistribution[0]) + (_301 * _54.verConv_weightDistribution[1])) + (_309 * _54.verConv_weightDistribution[2])) + (_318 * _54.verConv_weightDistribution[3])) + (_327 * _54.verConv_weightDistribution[4])) * _54.verConv_normalisationFactor;
    float _268 = _332.w;
    int _344 = int(_54.fx9_AlphaTest.x);
    if (!((_344 == 0) || (((_344 - 1) & ((_268 < _54.fx9_AlphaTest.y) ? 1 : ((_268 == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _332;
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
    vec4 _210 = texture(clampSampler0, v_TEXCOORD0.xy);
    float _227 = _210.x + _210.y;
    float _233 = fma(-(_43.harrisK * _227), _227, fma(_210.x, _210.y, -(_210.z * _210.z)));
    int _251 = int(_43.fx9_AlphaTest.x);
    if (!((_251 == 0) || (((_251 - 1) & ((1.0 < _43.fx9_AlphaTest.y) ? 1 : ((1.0 == _43.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_233, _233, _233, 1.0);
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
    vec4 _268 = texture(clampSampler0, v_TEXCOORD0.xy);
    float _269 = _268.x;
    bool _391;
    _391 = _269 > _43.cornerThreshold;
    bool _394;
    for (int _390 = -2; _390 <= 2; _391 = _394, _390++)
    {
        _394 = _391;
        bool _397;
        for (int _392 = -2; _392 <= 2; _394 = _397, _392++)
        {
            if (((_392 != 0) || (_390 != 0)) && (((_392 * _392) + (_390 * _390)) <= 5))
            {
                vec4 _308 = texture(clampSampler0, fma(vec2(float(_392), float(_390)), _43.texelSize, v_TEXCOORD0.xy));
                float _309 = _308.x;
                _397 = _394 && (!(((_390 < 0) || ((_390 == 0) && (_392 < 0))) ? (_309 >= _269) : (_309 > _269)));
            }
            else
            {
                _397 = _394;
            }
        }
    }
    vec4 _340 = mix(vec4(0.0, 0.0, 0.0, 1.0), vec4(1.0), bvec4(_391));
    float _248 = _340.w;
    int _353 = int(_43.fx9_AlphaTest.x);
    if (!((_353 == 0) || (((_353 - 1) & ((_248 < _43.fx9_AlphaTest.y) ? 1 : ((_248 == _43.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _340;
}

