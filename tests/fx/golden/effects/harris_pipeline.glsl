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
    vec2 _166 = _107.xy + (vec2(_79.fx9_RenderTargetSize.z, _79.fx9_RenderTargetSize.w * (-0.984375)) * _107.w);
    vec4 _206 = _107;
    _206.x = _166.x;
    _206.y = _166.y;
    gl_Position = _206;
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
} _41;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _171 = dFdy(v_TEXCOORD0);
    vec4 _195 = texture(clampSampler0, (v_TEXCOORD0 - (_171 * 0.0078125)).xy);
    float _198 = dot(_195.xyz, vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625));
    if (!((_41.fx9_AlphaTest.x == 0.0) || (mod(floor((_41.fx9_AlphaTest.x - 1.0) / ((1.0 < _41.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _41.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_198, _198, _198, 1.0);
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
    vec2 _166 = _107.xy + (vec2(_79.fx9_RenderTargetSize.z, _79.fx9_RenderTargetSize.w * (-0.984375)) * _107.w);
    vec4 _206 = _107;
    _206.x = _166.x;
    _206.y = _166.y;
    gl_Position = _206;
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
} _48;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _259 = dFdy(v_TEXCOORD0);
    vec2 _262 = (v_TEXCOORD0 - (_259 * 0.0078125)).xy;
    vec4 _371 = texture(clampSampler0, fma(vec2(-1.0), _48.texelSize, _262));
    float _372 = _371.x;
    vec4 _382 = texture(clampSampler0, fma(vec2(0.0, -1.0), _48.texelSize, _262));
    vec4 _393 = texture(clampSampler0, fma(vec2(1.0, -1.0), _48.texelSize, _262));
    float _394 = _393.x;
    vec4 _404 = texture(clampSampler0, fma(vec2(-1.0, 0.0), _48.texelSize, _262));
    vec4 _415 = texture(clampSampler0, fma(vec2(1.0, 0.0), _48.texelSize, _262));
    vec4 _426 = texture(clampSampler0, fma(vec2(-1.0, 1.0), _48.texelSize, _262));
    float _427 = _426.x;
    vec4 _437 = texture(clampSampler0, fma(vec2(0.0, 1.0), _48.texelSize, _262));
    vec4 _448 = texture(clampSampler0, _262 + _48.texelSize);
    float _449 = _448.x;
    float _335 = (((_394 + _415.x) + _449) - ((_372 + _404.x) + _427)) * 0.16666667163372039794921875;
    float _348 = (((_427 + _437.x) + _449) - ((_372 + _382.x) + _394)) * 0.16666667163372039794921875;
    if (!((_48.fx9_AlphaTest.x == 0.0) || (mod(floor((_48.fx9_AlphaTest.x - 1.0) / ((1.0 < _48.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _48.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_335 * _335, _348 * _348, _335 * _348, 1.0);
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
    vec2 _254 = vec2(_113.horConv_horTexelStride, 0.0);
    vec2 _244 = _165.xy + (vec2(_113.fx9_RenderTargetSize.z, _113.fx9_RenderTargetSize.w * (-0.984375)) * _165.w);
    vec4 _352 = _165;
    _352.x = _244.x;
    _352.y = _244.y;
    gl_Position = _352;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - _254, a_TEXCOORD0 - (_254 * 2.0));
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + _254, a_TEXCOORD0 + (_254 * 2.0));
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
} _53;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _260 = dFdy(v_TEXCOORD0);
    vec4 _267 = dFdy(v_TEXCOORD1);
    vec4 _269 = v_TEXCOORD1 - (_267 * 0.0078125);
    vec4 _273 = dFdy(v_TEXCOORD2);
    vec4 _275 = v_TEXCOORD2 - (_273 * 0.0078125);
    vec4 _323 = texture(clampSampler0, _269.zw);
    vec4 _331 = texture(clampSampler0, _269.xy);
    vec4 _339 = texture(clampSampler0, (v_TEXCOORD0 - (_260 * 0.0078125)).xy);
    vec4 _348 = texture(clampSampler0, _275.xy);
    vec4 _357 = texture(clampSampler0, _275.zw);
    vec4 _362 = (((((_323 * _53.horConv_weightDistribution[0]) + (_331 * _53.horConv_weightDistribution[1])) + (_339 * _53.horConv_weightDistribution[2])) + (_348 * _53.horConv_weightDistribution[3])) + (_357 * _53.horConv_weightDistribution[4])) * _53.horConv_normalisationFactor;
    float _298 = _362.w;
    if (!((_53.fx9_AlphaTest.x == 0.0) || (mod(floor((_53.fx9_AlphaTest.x - 1.0) / ((_298 < _53.fx9_AlphaTest.y) ? 1.0 : ((_298 == _53.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _362;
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
    vec2 _254 = vec2(0.0, _113.verConv_verTexelStride);
    vec2 _244 = _165.xy + (vec2(_113.fx9_RenderTargetSize.z, _113.fx9_RenderTargetSize.w * (-0.984375)) * _165.w);
    vec4 _352 = _165;
    _352.x = _244.x;
    _352.y = _244.y;
    gl_Position = _352;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - _254, a_TEXCOORD0 - (_254 * 2.0));
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + _254, a_TEXCOORD0 + (_254 * 2.0));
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
} _53;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _260 = dFdy(v_TEXCOORD0);
    vec4 _267 = dFdy(v_TEXCOORD1);
    vec4 _269 = v_TEXCOORD1 - (_267 * 0.0078125);
    vec4 _273 = dFdy(v_TEXCOORD2);
    vec4 _275 = v_TEXCOORD2 - (_273 * 0.0078125);
    vec4 _323 = texture(clampSampler0, _269.zw);
    vec4 _331 = texture(clampSampler0, _269.xy);
    vec4 _339 = texture(clampSampler0, (v_TEXCOORD0 - (_260 * 0.0078125)).xy);
    vec4 _348 = texture(clampSampler0, _275.xy);
    vec4 _357 = texture(clampSampler0, _275.zw);
    vec4 _362 = (((((_323 * _53.verConv_weightDistribution[0]) + (_331 * _53.verConv_weightDistribution[1])) + (_339 * _53.verConv_weightDistribution[2])) + (_348 * _53.verConv_weightDistribution[3])) + (_357 * _53.verConv_weightDistribution[4])) * _53.verConv_normalisationFactor;
    float _298 = _362.w;
    if (!((_53.fx9_AlphaTest.x == 0.0) || (mod(floor((_53.fx9_AlphaTest.x - 1.0) / ((_298 < _53.fx9_AlphaTest.y) ? 1.0 : ((_298 == _53.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _362;
}

// ==== technique aLive_HorizontalConvolutionBilinear, pass P0: vertex (vs_3_0 vs_horPairs)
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
} _121;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_TEXCOORD2;

void main()
{
    vec4 _187 = a_POSITION0;
    vec2 _291 = vec2(_121.horConv_horTexelStride, 0.0);
    vec2 _280 = _187.xy + (vec2(_121.fx9_RenderTargetSize.z, _121.fx9_RenderTargetSize.w * (-0.984375)) * _187.w);
    vec4 _417 = _187;
    _417.x = _280.x;
    _417.y = _280.y;
    gl_Position = _417;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - (_291 * (1.0 + (_121.horConv_weightDistribution[0] / (_121.horConv_weightDistribution[0] + _121.horConv_weightDistribution[1])))), 0.0, 1.0);
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + (_291 * (1.0 + (_121.horConv_weightDistribution[4] / (_121.horConv_weightDistribution[3] + _121.horConv_weightDistribution[4])))), 0.0, 1.0);
}

// ==== technique aLive_HorizontalConvolutionBilinear, pass P0: pixel (ps_3_0 ps_pairs)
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
} _46;

layout(binding = 2) uniform sampler2D linearClampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _229 = dFdy(v_TEXCOORD0);
    vec4 _236 = dFdy(v_TEXCOORD1);
    vec4 _243 = dFdy(v_TEXCOORD2);
    vec4 _285 = texture(linearClampSampler0, (v_TEXCOORD1 - (_236 * 0.0078125)).xy);
    vec4 _291 = texture(linearClampSampler0, (v_TEXCOORD0 - (_229 * 0.0078125)).xy);
    vec4 _300 = texture(linearClampSampler0, (v_TEXCOORD2 - (_243 * 0.0078125)).xy);
    vec4 _304 = (((_285 * (_46.horConv_weightDistribution[0] + _46.horConv_weightDistribution[1])) + (_291 * _46.horConv_weightDistribution[2])) + (_300 * (_46.horConv_weightDistribution[3] + _46.horConv_weightDistribution[4]))) * _46.horConv_normalisationFactor;
    float _269 = _304.w;
    if (!((_46.fx9_AlphaTest.x == 0.0) || (mod(floor((_46.fx9_AlphaTest.x - 1.0) / ((_269 < _46.fx9_AlphaTest.y) ? 1.0 : ((_269 == _46.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _304;
}

// ==== technique aLive_VerticalConvolutionBilinear, pass P0: vertex (vs_3_0 vs_verPairs)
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
} _121;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_TEXCOORD2;

void main()
{
    vec4 _187 = a_POSITION0;
    vec2 _291 = vec2(0.0, _121.verConv_verTexelStride);
    vec2 _280 = _187.xy + (vec2(_121.fx9_RenderTargetSize.z, _121.fx9_RenderTargetSize.w * (-0.984375)) * _187.w);
    vec4 _417 = _187;
    _417.x = _280.x;
    _417.y = _280.y;
    gl_Position = _417;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_TEXCOORD0 - (_291 * (1.0 + (_121.verConv_weightDistribution[0] / (_121.verConv_weightDistribution[0] + _121.verConv_weightDistribution[1])))), 0.0, 1.0);
    v_TEXCOORD2 = vec4(a_TEXCOORD0 + (_291 * (1.0 + (_121.verConv_weightDistribution[4] / (_121.verConv_weightDistribution[3] + _121.verConv_weightDistribution[4])))), 0.0, 1.0);
}

// ==== technique aLive_VerticalConvolutionBilinear, pass P0: pixel (ps_3_0 ps_pairs)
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
} _46;

layout(binding = 2) uniform sampler2D linearClampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _229 = dFdy(v_TEXCOORD0);
    vec4 _236 = dFdy(v_TEXCOORD1);
    vec4 _243 = dFdy(v_TEXCOORD2);
    vec4 _285 = texture(linearClampSampler0, (v_TEXCOORD1 - (_236 * 0.0078125)).xy);
    vec4 _291 = texture(linearClampSampler0, (v_TEXCOORD0 - (_229 * 0.0078125)).xy);
    vec4 _300 = texture(linearClampSampler0, (v_TEXCOORD2 - (_243 * 0.0078125)).xy);
    vec4 _304 = (((_285 * (_46.verConv_weightDistribution[0] + _46.verConv_weightDistribution[1])) + (_291 * _46.verConv_weightDistribution[2])) + (_300 * (_46.verConv_weightDistribution[3] + _46.verConv_weightDistribution[4]))) * _46.verConv_normalisationFactor;
    float _269 = _304.w;
    if (!((_46.fx9_AlphaTest.x == 0.0) || (mod(floor((_46.fx9_AlphaTest.x - 1.0) / ((_269 < _46.fx9_AlphaTest.y) ? 1.0 : ((_269 == _46.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _304;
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
    vec2 _166 = _107.xy + (vec2(_79.fx9_RenderTargetSize.z, _79.fx9_RenderTargetSize.w * (-0.984375)) * _107.w);
    vec4 _206 = _107;
    _206.x = _166.x;
    _206.y = _166.y;
    gl_Position = _206;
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
} _42;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _192 = dFdy(v_TEXCOORD0);
    vec4 _221 = texture(clampSampler0, (v_TEXCOORD0 - (_192 * 0.0078125)).xy);
    float _238 = _221.x + _221.y;
    float _244 = fma(-(_42.harrisK * _238), _238, fma(_221.x, _221.y, -(_221.z * _221.z)));
    if (!((_42.fx9_AlphaTest.x == 0.0) || (mod(floor((_42.fx9_AlphaTest.x - 1.0) / ((1.0 < _42.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _42.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_244, _244, _244, 1.0);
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
    vec2 _166 = _107.xy + (vec2(_79.fx9_RenderTargetSize.z, _79.fx9_RenderTargetSize.w * (-0.984375)) * _107.w);
    vec4 _206 = _107;
    _206.x = _166.x;
    _206.y = _166.y;
    gl_Position = _206;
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
} _44;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _258 = dFdy(v_TEXCOORD0);
    vec2 _261 = (v_TEXCOORD0 - (_258 * 0.0078125)).xy;
    vec4 _291 = texture(clampSampler0, _261);
    float _292 = _291.x;
    bool _428;
    _428 = _292 > _44.cornerThreshold;
    bool _431;
    for (int _427 = -2; _427 <= 2; _428 = _431, _427++)
    {
        _431 = _428;
        bool _434;
        for (int _429 = -2; _429 <= 2; _431 = _434, _429++)
        {
            if (((_429 != 0) || (_427 != 0)) && (false || (float((_429 * _429) + (_427 * _427)) <= 5.0)))
            {
                vec4 _340 = texture(clampSampler0, fma(vec2(float(_429), float(_427)), _44.texelSize, _261));
                float _341 = _340.x;
                _434 = _431 && (!(((_427 < 0) || ((_427 == 0) && (_429 < 0))) ? (_341 >= _292) : (_341 > _292)));
            }
            else
            {
                _434 = _431;
            }
        }
    }
    vec4 _372 = mix(vec4(0.0, 0.0, 0.0, 1.0), vec4(1.0), bvec4(_428));
    float _271 = _372.w;
    if (!((_44.fx9_AlphaTest.x == 0.0) || (mod(floor((_44.fx9_AlphaTest.x - 1.0) / ((_271 < _44.fx9_AlphaTest.y) ? 1.0 : ((_271 == _44.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _372;
}

