// ==== technique Example, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _161 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _201 = _104;
    _201.x = _161.x;
    _201.y = _161.y;
    gl_Position = _201;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique Example, pass P0: pixel (ps_3_0 ps_std)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
} _36;

layout(binding = 0) uniform sampler2D inputSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _151 = dFdy(v_TEXCOORD0);
    vec4 _175 = texture(inputSampler, (v_TEXCOORD0 - (_151 * 0.0078125)).xy);
    float _162 = _175.w;
    if (!((_36.fx9_AlphaTest.x == 0.0) || (mod(floor((_36.fx9_AlphaTest.x - 1.0) / ((_162 < _36.fx9_AlphaTest.y) ? 1.0 : ((_162 == _36.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _175;
}

// ==== technique Example_Backup, pass P0: vertex (vs_1_1 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _161 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _201 = _104;
    _201.x = _161.x;
    _201.y = _161.y;
    gl_Position = _201;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique Example_Backup, pass P0: pixel (ps_1_3 ps_std)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
} _36;

layout(binding = 0) uniform sampler2D inputSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _151 = dFdy(v_TEXCOORD0);
    vec4 _175 = texture(inputSampler, (v_TEXCOORD0 - (_151 * 0.0078125)).xy);
    float _162 = _175.w;
    if (!((_36.fx9_AlphaTest.x == 0.0) || (mod(floor((_36.fx9_AlphaTest.x - 1.0) / ((_162 < _36.fx9_AlphaTest.y) ? 1.0 : ((_162 == _36.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _175;
}

// ==== technique GreyConversion, pass P0: vertex (vs_3_0 vs_std)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
} _75;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _104 = a_POSITION0;
    vec2 _161 = _104.xy + (vec2(_75.fx9_RenderTargetSize.z, _75.fx9_RenderTargetSize.w * (-0.984375)) * _104.w);
    vec4 _201 = _104;
    _201.x = _161.x;
    _201.y = _161.y;
    gl_Position = _201;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique GreyConversion, pass P0: pixel (ps_3_0 ps_greyConversion)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
} _36;

layout(binding = 1) uniform sampler2D clampSampler0;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _166 = dFdy(v_TEXCOORD0);
    vec4 _190 = texture(clampSampler0, (v_TEXCOORD0 - (_166 * 0.0078125)).xy);
    float _193 = dot(_190.xyz, vec3(0.2989999949932098388671875, 0.58700001239776611328125, 0.114000000059604644775390625));
    if (!((_36.fx9_AlphaTest.x == 0.0) || (mod(floor((_36.fx9_AlphaTest.x - 1.0) / ((1.0 < _36.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _36.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_193, _193, _193, 1.0);
}

