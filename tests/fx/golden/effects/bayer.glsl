// ==== technique aLive_BayerBilinear, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    int bayerPattern;
    float rawScale;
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

// ==== technique aLive_BayerBilinear, pass P0: pixel (ps_3_0 ps_demosaic)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    int bayerPattern;
    float rawScale;
} _56;

layout(binding = 2) uniform sampler2D rawSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _543 = dFdy(v_TEXCOORD0);
    vec2 _576 = floor((v_TEXCOORD0 - (_543 * 0.0078125)).xy * _56._imageSize);
    vec2 _599 = fract((_576 + vec2(float((_56.bayerPattern == 1) || (_56.bayerPattern == 2)), float((_56.bayerPattern == 1) || (_56.bayerPattern == 3)))) * 0.5) * 2.0;
    vec2 _1315 = _56._imageSize - vec2(1.0);
    vec4 _1335 = texture(rawSampler, ((_1315 - abs(_1315 - abs(_576))) + vec2(0.5)) / _56._imageSize);
    float _1339 = _1335.x * _56.rawScale;
    vec2 _1347 = _56._imageSize - vec2(1.0);
    vec4 _1367 = texture(rawSampler, ((_1347 - abs(_1347 - abs(_576 + vec2(-1.0, 0.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1379 = _56._imageSize - vec2(1.0);
    vec4 _1399 = texture(rawSampler, ((_1379 - abs(_1379 - abs(_576 + vec2(1.0, 0.0)))) + vec2(0.5)) / _56._imageSize);
    float _1251 = fma(_1367.x, _56.rawScale, _1399.x * _56.rawScale);
    vec2 _1411 = _56._imageSize - vec2(1.0);
    vec4 _1431 = texture(rawSampler, ((_1411 - abs(_1411 - abs(_576 + vec2(0.0, -1.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1443 = _56._imageSize - vec2(1.0);
    vec4 _1463 = texture(rawSampler, ((_1443 - abs(_1443 - abs(_576 + vec2(0.0, 1.0)))) + vec2(0.5)) / _56._imageSize);
    float _1258 = fma(_1431.x, _56.rawScale, _1463.x * _56.rawScale) * 0.5;
    vec2 _1475 = _56._imageSize - vec2(1.0);
    vec4 _1495 = texture(rawSampler, ((_1475 - abs(_1475 - abs(_576 + vec2(-1.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1507 = _56._imageSize - vec2(1.0);
    vec4 _1527 = texture(rawSampler, ((_1507 - abs(_1507 - abs(_576 + vec2(1.0, -1.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1539 = _56._imageSize - vec2(1.0);
    vec4 _1559 = texture(rawSampler, ((_1539 - abs(_1539 - abs(_576 + vec2(-1.0, 1.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1571 = _56._imageSize - vec2(1.0);
    vec4 _1591 = texture(rawSampler, ((_1571 - abs(_1571 - abs(_576 + vec2(1.0)))) + vec2(0.5)) / _56._imageSize);
    vec3 _1673;
    if (_599.x == _599.y)
    {
        vec3 _1284 = vec3(_1339, fma(_1251, 0.5, _1258) * 0.5, fma(_1591.x, _56.rawScale, fma(_1559.x, _56.rawScale, fma(_1495.x, _56.rawScale, _1527.x * _56.rawScale))) * 0.25);
        _1673 = mix(_1284.zyx, _1284, bvec3(_599.x == 0.0));
    }
    else
    {
        vec3 _1297 = vec3(_1251 * 0.5, _1339, _1258);
        _1673 = mix(_1297.zyx, _1297, bvec3(_599.y == 0.0));
    }
    if (!((_56.fx9_AlphaTest.x == 0.0) || (mod(floor((_56.fx9_AlphaTest.x - 1.0) / ((1.0 < _56.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _56.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_1673, 1.0);
}

// ==== technique aLive_BayerMalvar, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    int bayerPattern;
    float rawScale;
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

// ==== technique aLive_BayerMalvar, pass P0: pixel (ps_3_0 ps_demosaic)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    int bayerPattern;
    float rawScale;
} _56;

layout(binding = 2) uniform sampler2D rawSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _544 = dFdy(v_TEXCOORD0);
    vec2 _577 = floor((v_TEXCOORD0 - (_544 * 0.0078125)).xy * _56._imageSize);
    vec2 _600 = fract((_577 + vec2(float((_56.bayerPattern == 1) || (_56.bayerPattern == 2)), float((_56.bayerPattern == 1) || (_56.bayerPattern == 3)))) * 0.5) * 2.0;
    vec2 _800 = _56._imageSize - vec2(1.0);
    vec4 _820 = texture(rawSampler, ((_800 - abs(_800 - abs(_577))) + vec2(0.5)) / _56._imageSize);
    float _824 = _820.x * _56.rawScale;
    vec2 _832 = _56._imageSize - vec2(1.0);
    vec2 _864 = _56._imageSize - vec2(1.0);
    float _681 = fma(texture(rawSampler, ((_832 - abs(_832 - abs(_577 + vec2(-1.0, 0.0)))) + vec2(0.5)) / _56._imageSize).x, _56.rawScale, texture(rawSampler, ((_864 - abs(_864 - abs(_577 + vec2(1.0, 0.0)))) + vec2(0.5)) / _56._imageSize).x * _56.rawScale);
    vec2 _896 = _56._imageSize - vec2(1.0);
    vec2 _928 = _56._imageSize - vec2(1.0);
    float _686 = fma(texture(rawSampler, ((_896 - abs(_896 - abs(_577 + vec2(0.0, -1.0)))) + vec2(0.5)) / _56._imageSize).x, _56.rawScale, texture(rawSampler, ((_928 - abs(_928 - abs(_577 + vec2(0.0, 1.0)))) + vec2(0.5)) / _56._imageSize).x * _56.rawScale);
    vec2 _960 = _56._imageSize - vec2(1.0);
    vec4 _980 = texture(rawSampler, ((_960 - abs(_960 - abs(_577 + vec2(-2.0, 0.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _992 = _56._imageSize - vec2(1.0);
    vec4 _1012 = texture(rawSampler, ((_992 - abs(_992 - abs(_577 + vec2(2.0, 0.0)))) + vec2(0.5)) / _56._imageSize);
    float _691 = fma(_980.x, _56.rawScale, _1012.x * _56.rawScale);
    vec2 _1024 = _56._imageSize - vec2(1.0);
    vec4 _1044 = texture(rawSampler, ((_1024 - abs(_1024 - abs(_577 + vec2(0.0, -2.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1056 = _56._imageSize - vec2(1.0);
    vec4 _1076 = texture(rawSampler, ((_1056 - abs(_1056 - abs(_577 + vec2(0.0, 2.0)))) + vec2(0.5)) / _56._imageSize);
    float _696 = fma(_1044.x, _56.rawScale, _1076.x * _56.rawScale);
    vec2 _1088 = _56._imageSize - vec2(1.0);
    vec2 _1120 = _56._imageSize - vec2(1.0);
    vec2 _1152 = _56._imageSize - vec2(1.0);
    vec2 _1184 = _56._imageSize - vec2(1.0);
    float _707 = fma(texture(rawSampler, ((_1184 - abs(_1184 - abs(_577 + vec2(1.0)))) + vec2(0.5)) / _56._imageSize).x, _56.rawScale, fma(texture(rawSampler, ((_1152 - abs(_1152 - abs(_577 + vec2(-1.0, 1.0)))) + vec2(0.5)) / _56._imageSize).x, _56.rawScale, fma(texture(rawSampler, ((_1088 - abs(_1088 - abs(_577 + vec2(-1.0)))) + vec2(0.5)) / _56._imageSize).x, _56.rawScale, texture(rawSampler, ((_1120 - abs(_1120 - abs(_577 + vec2(1.0, -1.0)))) + vec2(0.5)) / _56._imageSize).x * _56.rawScale)));
    vec3 _1674;
    if (_600.x == _600.y)
    {
        vec3 _766 = vec3(_824, (fma(4.0, _824, 2.0 * (_681 + _686)) - (_691 + _696)) * 0.125, fma(-1.5, _691 + _696, fma(6.0, _824, 2.0 * _707)) * 0.125);
        _1674 = mix(_766.zyx, _766, bvec3(_600.x == 0.0));
    }
    else
    {
        vec3 _779 = vec3(fma(0.5, _696, (fma(5.0, _824, 4.0 * _681) - _691) - _707) * 0.125, _824, fma(0.5, _691, (fma(5.0, _824, 4.0 * _686) - _696) - _707) * 0.125);
        _1674 = mix(_779.zyx, _779, bvec3(_600.y == 0.0));
    }
    if (!((_56.fx9_AlphaTest.x == 0.0) || (mod(floor((_56.fx9_AlphaTest.x - 1.0) / ((1.0 < _56.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _56.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(clamp(_1674, vec3(0.0), vec3(1.0)), 1.0);
}

// ==== technique aLive_BayerBilinearGrey, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    int bayerPattern;
    float rawScale;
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

// ==== technique aLive_BayerBilinearGrey, pass P0: pixel (ps_3_0 ps_demosaic)
#version 450

vec3 _1673;

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    int bayerPattern;
    float rawScale;
} _56;

layout(binding = 2) uniform sampler2D rawSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _544 = dFdy(v_TEXCOORD0);
    vec2 _577 = floor((v_TEXCOORD0 - (_544 * 0.0078125)).xy * _56._imageSize);
    vec2 _600 = fract((_577 + vec2(float((_56.bayerPattern == 1) || (_56.bayerPattern == 2)), float((_56.bayerPattern == 1) || (_56.bayerPattern == 3)))) * 0.5) * 2.0;
    vec2 _1316 = _56._imageSize - vec2(1.0);
    vec4 _1336 = texture(rawSampler, ((_1316 - abs(_1316 - abs(_577))) + vec2(0.5)) / _56._imageSize);
    float _1340 = _1336.x * _56.rawScale;
    vec2 _1348 = _56._imageSize - vec2(1.0);
    vec4 _1368 = texture(rawSampler, ((_1348 - abs(_1348 - abs(_577 + vec2(-1.0, 0.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1380 = _56._imageSize - vec2(1.0);
    vec4 _1400 = texture(rawSampler, ((_1380 - abs(_1380 - abs(_577 + vec2(1.0, 0.0)))) + vec2(0.5)) / _56._imageSize);
    float _1252 = fma(_1368.x, _56.rawScale, _1400.x * _56.rawScale);
    vec2 _1412 = _56._imageSize - vec2(1.0);
    vec4 _1432 = texture(rawSampler, ((_1412 - abs(_1412 - abs(_577 + vec2(0.0, -1.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1444 = _56._imageSize - vec2(1.0);
    vec4 _1464 = texture(rawSampler, ((_1444 - abs(_1444 - abs(_577 + vec2(0.0, 1.0)))) + vec2(0.5)) / _56._imageSize);
    float _1259 = fma(_1432.x, _56.rawScale, _1464.x * _56.rawScale) * 0.5;
    vec2 _1476 = _56._imageSize - vec2(1.0);
    vec4 _1496 = texture(rawSampler, ((_1476 - abs(_1476 - abs(_577 + vec2(-1.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1508 = _56._imageSize - vec2(1.0);
    vec4 _1528 = texture(rawSampler, ((_1508 - abs(_1508 - abs(_577 + vec2(1.0, -1.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1540 = _56._imageSize - vec2(1.0);
    vec4 _1560 = texture(rawSampler, ((_1540 - abs(_1540 - abs(_577 + vec2(-1.0, 1.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1572 = _56._imageSize - vec2(1.0);
    vec4 _1592 = texture(rawSampler, ((_1572 - abs(_1572 - abs(_577 + vec2(1.0)))) + vec2(0.5)) / _56._imageSize);
    vec3 _1674;
    if (_600.x == _600.y)
    {
        vec3 _1285 = vec3(_1340, fma(_1252, 0.5, _1259) * 0.5, fma(_1592.x, _56.rawScale, fma(_1560.x, _56.rawScale, fma(_1496.x, _56.rawScale, _1528.x * _56.rawScale))) * 0.25);
        _1674 = mix(_1285.zyx, _1285, bvec3(_600.x == 0.0));
    }
    else
    {
        vec3 _1298 = vec3(_1252 * 0.5, _1340, _1259);
        _1674 = mix(_1298.zyx, _1298, bvec3(_600.y == 0.0));
    }
    float _611 = dot(vec3(_1674.x, _1674.y, _1674.z), vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625));
    if (!((_56.fx9_AlphaTest.x == 0.0) || (mod(floor((_56.fx9_AlphaTest.x - 1.0) / ((1.0 < _56.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _56.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_611, _611, _611, 1.0);
}

// ==== technique aLive_BayerMalvarGrey, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    vec2 _imageSize;
    vec2 texelSize;
    int bayerPattern;
    float rawScale;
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

// ==== technique aLive_BayerMalvarGrey, pass P0: pixel (ps_3_0 ps_demosaic)
#version 450

vec3 _1672;

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    vec2 _imageSize;
    vec2 texelSize;
    int bayerPattern;
    float rawScale;
} _56;

layout(binding = 2) uniform sampler2D rawSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _543 = dFdy(v_TEXCOORD0);
    vec2 _576 = floor((v_TEXCOORD0 - (_543 * 0.0078125)).xy * _56._imageSize);
    vec2 _599 = fract((_576 + vec2(float((_56.bayerPattern == 1) || (_56.bayerPattern == 2)), float((_56.bayerPattern == 1) || (_56.bayerPattern == 3)))) * 0.5) * 2.0;
    vec2 _799 = _56._imageSize - vec2(1.0);
    vec4 _819 = texture(rawSampler, ((_799 - abs(_799 - abs(_576))) + vec2(0.5)) / _56._imageSize);
    float _823 = _819.x * _56.rawScale;
    vec2 _831 = _56._imageSize - vec2(1.0);
    vec2 _863 = _56._imageSize - vec2(1.0);
    float _680 = fma(texture(rawSampler, ((_831 - abs(_831 - abs(_576 + vec2(-1.0, 0.0)))) + vec2(0.5)) / _56._imageSize).x, _56.rawScale, texture(rawSampler, ((_863 - abs(_863 - abs(_576 + vec2(1.0, 0.0)))) + vec2(0.5)) / _56._imageSize).x * _56.rawScale);
    vec2 _895 = _56._imageSize - vec2(1.0);
    vec2 _927 = _56._imageSize - vec2(1.0);
    float _685 = fma(texture(rawSampler, ((_895 - abs(_895 - abs(_576 + vec2(0.0, -1.0)))) + vec2(0.5)) / _56._imageSize).x, _56.rawScale, texture(rawSampler, ((_927 - abs(_927 - abs(_576 + vec2(0.0, 1.0)))) + vec2(0.5)) / _56._imageSize).x * _56.rawScale);
    vec2 _959 = _56._imageSize - vec2(1.0);
    vec4 _979 = texture(rawSampler, ((_959 - abs(_959 - abs(_576 + vec2(-2.0, 0.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _991 = _56._imageSize - vec2(1.0);
    vec4 _1011 = texture(rawSampler, ((_991 - abs(_991 - abs(_576 + vec2(2.0, 0.0)))) + vec2(0.5)) / _56._imageSize);
    float _690 = fma(_979.x, _56.rawScale, _1011.x * _56.rawScale);
    vec2 _1023 = _56._imageSize - vec2(1.0);
    vec4 _1043 = texture(rawSampler, ((_1023 - abs(_1023 - abs(_576 + vec2(0.0, -2.0)))) + vec2(0.5)) / _56._imageSize);
    vec2 _1055 = _56._imageSize - vec2(1.0);
    vec4 _1075 = texture(rawSampler, ((_1055 - abs(_1055 - abs(_576 + vec2(0.0, 2.0)))) + vec2(0.5)) / _56._imageSize);
    float _695 = fma(_1043.x, _56.rawScale, _1075.x * _56.rawScale);
    vec2 _1087 = _56._imageSize - vec2(1.0);
    vec2 _1119 = _56._imageSize - vec2(1.0);
    vec2 _1151 = _56._imageSize - vec2(1.0);
    vec2 _1183 = _56._imageSize - vec2(1.0);
    float _706 = fma(texture(rawSampler, ((_1183 - abs(_1183 - abs(_576 + vec2(1.0)))) + vec2(0.5)) / _56._imageSize).x, _56.rawScale, fma(texture(rawSampler, ((_1151 - abs(_1151 - abs(_576 + vec2(-1.0, 1.0)))) + vec2(0.5)) / _56._imageSize).x, _56.rawScale, fma(texture(rawSampler, ((_1087 - abs(_1087 - abs(_576 + vec2(-1.0)))) + vec2(0.5)) / _56._imageSize).x, _56.rawScale, texture(rawSampler, ((_1119 - abs(_1119 - abs(_576 + vec2(1.0, -1.0)))) + vec2(0.5)) / _56._imageSize).x * _56.rawScale)));
    vec3 _1673;
    if (_599.x == _599.y)
    {
        vec3 _765 = vec3(_823, (fma(4.0, _823, 2.0 * (_680 + _685)) - (_690 + _695)) * 0.125, fma(-1.5, _690 + _695, fma(6.0, _823, 2.0 * _706)) * 0.125);
        _1673 = mix(_765.zyx, _765, bvec3(_599.x == 0.0));
    }
    else
    {
        vec3 _778 = vec3(fma(0.5, _695, (fma(5.0, _823, 4.0 * _680) - _690) - _706) * 0.125, _823, fma(0.5, _690, (fma(5.0, _823, 4.0 * _685) - _695) - _706) * 0.125);
        _1673 = mix(_778.zyx, _778, bvec3(_599.y == 0.0));
    }
    float _610 = dot(clamp(_1673, vec3(0.0), vec3(1.0)).xyz, vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625));
    if (!((_56.fx9_AlphaTest.x == 0.0) || (mod(floor((_56.fx9_AlphaTest.x - 1.0) / ((1.0 < _56.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _56.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_610, _610, _610, 1.0);
}

