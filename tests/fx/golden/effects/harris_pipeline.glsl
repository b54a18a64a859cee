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
} _42;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _170 = dFdy(v_TEXCOORD0);
    vec4 _194 = texture(clampSampler0, (v_TEXCOORD0 - (_170 * 0.0078125)).xy);
    float _197 = dot(_194.xyz, vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625));
    int _218 = int(_42.fx9_AlphaTest.x);
    if (!((_218 == 0) || (((_218 - 1) & ((1.0 < _42.fx9_AlphaTest.y) ? 1 : ((1.0 == _42.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_197, _197, _197, 1.0);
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
} _49;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _258 = dFdy(v_TEXCOORD0);
    vec2 _261 = (v_TEXCOORD0 - (_258 * 0.0078125)).xy;
    vec4 _370 = texture(clampSampler0, fma(vec2(-1.0), _49.texelSize, _261));
    float _371 = _370.x;
    vec4 _381 = texture(clampSampler0, fma(vec2(0.0, -1.0), _49.texelSize, _261));
    vec4 _392 = texture(clampSampler0, fma(vec2(1.0, -1.0), _49.texelSize, _261));
    float _393 = _392.x;
    vec4 _403 = texture(clampSampler0, fma(vec2(-1.0, 0.0), _49.texelSize, _261));
    vec4 _414 = texture(clampSampler0, fma(vec2(1.0, 0.0), _49.texelSize, _261));
    vec4 _425 = texture(clampSampler0, fma(vec2(-1.0, 1.0), _49.texelSize, _261));
    float _426 = _425.x;
    vec4 _436 = texture(clampSampler0, fma(vec2(0.0, 1.0), _49.texelSize, _261));
    vec4 _447 = texture(clampSampler0, _261 + _49.texelSize);
    float _448 = _447.x;
    float _334 = (((_393 + _414.x) + _448) - ((_371 + _403.x) + _426)) * 0.16666667163372039794921875;
    float _347 = (((_426 + _436.x) + _448) - ((_371 + _381.x) + _393)) * 0.16666667163372039794921875;
    int _460 = int(_49.fx9_AlphaTest.x);
    if (!((_460 == 0) || (((_460 - 1) & ((1.0 < _49.fx9_AlphaTest.y) ? 1 : ((1.0 == _49.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_334 * _334, _347 * _347, _334 * _347, 1.0);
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
} _54;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _256 = dFdy(v_TEXCOORD0);
    vec4 _263 = dFdy(v_TEXCOORD1);
    vec4 _265 = v_TEXCOORD1 - (_263 * 0.0078125);
    vec4 _269 = dFdy(v_TEXCOORD2);
    vec4 _271 = v_TEXCOORD2 - (_269 * 0.0078125);
    vec4 _319 = texture(clampSampler0, _265.zw);
    vec4 _327 = texture(clampSampler0, _265.xy);
    vec4 _335 = texture(clampSampler0, (v_TEXCOORD0 - (_256 * 0.0078125)).xy);
    vec4 _344 = texture(clampSampler0, _271.xy);
    vec4 _353 = texture(clampSampler0, _271.zw);
    vec4 _358 = (((((_319 * _54.horConv_weightDistribution[0]) + (_327 * _54.horConv_weightDistribution[1])) + (_335 * _54.horConv_weightDistribution[2])) + (_344 * _54.horConv_weightDistribution[3])) + (_353 * _54.horConv_weightDistribution[4])) * _54.horConv_normalisationFactor;
    float _294 = _358.w;
    int _370 = int(_54.fx9_AlphaTest.x);
    if (!((_370 == 0) || (((_370 - 1) & ((_294 < _54.fx9_AlphaTest.y) ? 1 : ((_294 == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _358;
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
} _54;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _256 = dFdy(v_TEXCOORD0);
    vec4 _263 = dFdy(v_TEXCOORD1);
    vec4 _265 = v_TEXCOORD1 - (_263 * 0.0078125);
    vec4 _269 = dFdy(v_TEXCOORD2);
    vec4 _271 = v_TEXCOORD2 - (_269 * 0.0078125);
    vec4 _319 = texture(clampSampler0, _265.zw);
    vec4 _327 = texture(clampSampler0, _265.xy);
    vec4 _335 = texture(clampSampler0, (v_TEXCOORD0 - (_256 * 0.0078125)).xy);
    vec4 _344 = texture(clampSampler0, _271.xy);
    vec4 _353 = texture(clampSampler0, _271.zw);
    vec4 _358 = (((((_319 * _54.verConv_weightDistribution[0]) + (_327 * _54.verConv_weightDistribution[1])) + (_335 * _54.verConv_weightDistribution[2])) + (_344 * _54.verConv_weightDistribution[3])) + (_353 * _54.verConv_weightDistribution[4])) * _54.verConv_normalisationFactor;
    float _294 = _358.w;
    int _370 = int(_54.fx9_AlphaTest.x);
    if (!((_370 == 0) || (((_370 - 1) & ((_294 < _54.fx9_AlphaTest.y) ? 1 : ((_294 == _54.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _358;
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
} _47;

layout(binding = 2) uniform sampler2D linearClampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _225 = dFdy(v_TEXCOORD0);
    vec4 _232 = dFdy(v_TEXCOORD1);
    vec4 _239 = dFdy(v_TEXCOORD2);
    vec4 _281 = texture(linearClampSampler0, (v_TEXCOORD1 - (_232 * 0.0078125)).xy);
    vec4 _287 = texture(linearClampSampler0, (v_TEXCOORD0 - (_225 * 0.0078125)).xy);
    vec4 _296 = texture(linearClampSampler0, (v_TEXCOORD2 - (_239 * 0.0078125)).xy);
    vec4 _300 = (((_281 * (_47.horConv_weightDistribution[0] + _47.horConv_weightDistribution[1])) + (_287 * _47.horConv_weightDistribution[2])) + (_296 * (_47.horConv_weightDistribution[3] + _47.horConv_weightDistribution[4]))) * _47.horConv_normalisationFactor;
    float _265 = _300.w;
    int _314 = int(_47.fx9_AlphaTest.x);
    if (!((_314 == 0) || (((_314 - 1) & ((_265 < _47.fx9_AlphaTest.y) ? 1 : ((_265 == _47.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _300;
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
} _47;

layout(binding = 2) uniform sampler2D linearClampSampler0;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in vec4 v_TEXCOORD2;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _225 = dFdy(v_TEXCOORD0);
    vec4 _232 = dFdy(v_TEXCOORD1);
    vec4 _239 = dFdy(v_TEXCOORD2);
    vec4 _281 = texture(linearClampSampler0, (v_TEXCOORD1 - (_232 * 0.0078125)).xy);
    vec4 _287 = texture(linearClampSampler0, (v_TEXCOORD0 - (_225 * 0.0078125)).xy);
    vec4 _296 = texture(linearClampSampler0, (v_TEXCOORD2 - (_239 * 0.0078125)).xy);
    vec4 _300 = (((_281 * (_47.verConv_weightDistribution[0] + _47.verConv_weightDistribution[1])) + (_287 * _47.verConv_weightDistribution[2])) + (_296 * (_47.verConv_weightDistribution[3] + _47.verConv_weightDistribution[4]))) * _47.verConv_normalisationFactor;
    float _265 = _300.w;
    int _314 = int(_47.fx9_AlphaTest.x);
    if (!((_314 == 0) || (((_314 - 1) & ((_265 < _47.fx9_AlphaTest.y) ? 1 : ((_265 == _47.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _300;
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
} _43;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _191 = dFdy(v_TEXCOORD0);
    vec4 _220 = texture(clampSampler0, (v_TEXCOORD0 - (_191 * 0.0078125)).xy);
    float _237 = _220.x + _220.y;
    float _243 = fma(-(_43.harrisK * _237), _237, fma(_220.x, _220.y, -(_220.z * _220.z)));
    int _261 = int(_43.fx9_AlphaTest.x);
    if (!((_261 == 0) || (((_261 - 1) & ((1.0 < _43.fx9_AlphaTest.y) ? 1 : ((1.0 == _43.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_243, _243, _243, 1.0);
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
} _45;

layout(binding = 0) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _256 = dFdy(v_TEXCOORD0);
    vec2 _259 = (v_TEXCOORD0 - (_256 * 0.0078125)).xy;
    vec4 _289 = texture(clampSampler0, _259);
    float _290 = _289.x;
    bool _426;
    _426 = _290 > _45.cornerThreshold;
    bool _429;
    for (int _425 = -2; _425 <= 2; _426 = _429, _425++)
    {
        _429 = _426;
        bool _432;
        for (int _427 = -2; _427 <= 2; _429 = _432, _427++)
        {
            if (((_427 != 0) || (_425 != 0)) && (false || (float((_427 * _427) + (_425 * _425)) <= 5.0)))
            {
                vec4 _338 = texture(clampSampler0, fma(vec2(float(_427), float(_425)), _45.texelSize, _259));
                float _339 = _338.x;
                _432 = _429 && (!(((_425 < 0) || ((_425 == 0) && (_427 < 0))) ? (_339 >= _290) : (_339 > _290)));
            }
            else
            {
                _432 = _429;
            }
        }
    }
    vec4 _370 = mix(vec4(0.0, 0.0, 0.0, 1.0), vec4(1.0), bvec4(_426));
    float _269 = _370.w;
    int _383 = int(_45.fx9_AlphaTest.x);
    if (!((_383 == 0) || (((_383 - 1) & ((_269 < _45.fx9_AlphaTest.y) ? 1 : ((_269 == _45.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _370;
}

