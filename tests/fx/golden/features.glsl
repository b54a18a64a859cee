// ==== technique Skinned, pass Base: vertex (vs_2_0 vsSkin)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    layout(row_major) mat4 WorldViewProj;
    mat4x3 Bones[4];
    vec3 LightDir;
    int NumBones;
    uint UseTint;
    vec4 Tint;
    float SharedTime;
    vec4 Accumulator;
} _84;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec4 a_BLENDWEIGHT0;
layout(location = 2) in vec4 a_BLENDINDICES0;
layout(location = 3) in vec3 a_NORMAL0;
layout(location = 4) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
out vec4 v_COLOR0;

mat4x3 spvWorkaroundRowMajor(mat4x3 wrap) { return wrap; }
mat4 spvWorkaroundRowMajor(mat4 wrap) { return wrap; }

void main()
{
    vec4 _438 = a_BLENDWEIGHT0;
    vec4 _439 = a_BLENDINDICES0;
    vec3 _457;
    _457 = vec3(0.0);
    for (int _456 = 0; _456 < 2; )
    {
        _457 += ((spvWorkaroundRowMajor(_84.Bones[int(_439[_456])]) * a_POSITION0) * _438[_456]);
        _456++;
        continue;
    }
    vec4 _360 = spvWorkaroundRowMajor(_84.WorldViewProj) * vec4(_457, 1.0);
    vec2 _319 = _360.xy + (vec2(_84.fx9_RenderTargetSize.z, _84.fx9_RenderTargetSize.w * (-0.984375)) * _360.w);
    vec4 _451 = _360;
    _451.x = _319.x;
    _451.y = _319.y;
    gl_Position = _451;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(a_NORMAL0, 1.0);
    v_COLOR0 = clamp(mix(vec4(1.0), _84.Tint, bvec4(_84.UseTint != 0u)), vec4(0.0), vec4(1.0));
}

// ==== technique Skinned, pass Base: pixel (ps_3_0 psLit)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    layout(row_major) mat4 WorldViewProj;
    mat4x3 Bones[4];
    vec3 LightDir;
    int NumBones;
    uint UseTint;
    vec4 Tint;
    float SharedTime;
    vec4 Accumulator;
} _45;

layout(binding = 1) uniform samplerCube envSampler;
layout(binding = 3) uniform sampler1D rampSampler;
layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
centroid in vec4 v_COLOR0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _233 = dFdy(v_TEXCOORD0);
    vec4 _240 = dFdy(v_TEXCOORD1);
    vec3 _243 = (v_TEXCOORD1 - (_240 * 0.0078125)).xyz;
    vec4 _247 = dFdy(v_COLOR0);
    vec4 _278 = texture(envSampler, _243);
    vec4 _282 = texture(rampSampler, clamp(dot(normalize(_243), _45.LightDir), 0.0, 1.0));
    vec4 _287 = texture(diffuseSampler, (v_TEXCOORD0 - (_233 * 0.0078125)).xy);
    vec4 _290 = _287 * (v_COLOR0 - (_247 * 0.0078125));
    float _300 = _290.w;
    if (!((_45.fx9_AlphaTest.x == 0.0) || (mod(floor((_45.fx9_AlphaTest.x - 1.0) / ((_300 < _45.fx9_AlphaTest.y) ? 1.0 : ((_300 == _45.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(((_290.xyz * _282.xyz) * 1.5) + (_278.xyz * 0.100000001490116119384765625), _300);
}

// ==== technique Deferred, pass Gbuffer: vertex (vs_3_0 vsQuad)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    layout(row_major) mat4 WorldViewProj;
    mat4x3 Bones[4];
    vec3 LightDir;
    int NumBones;
    uint UseTint;
    vec4 Tint;
    float SharedTime;
    vec4 Accumulator;
} _81;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _109 = a_POSITION0;
    vec2 _183 = _109.xy + (vec2(_81.fx9_RenderTargetSize.z, _81.fx9_RenderTargetSize.w * (-0.984375)) * _109.w);
    vec4 _223 = _109;
    _223.x = _183.x;
    _223.y = _183.y;
    gl_Position = _223;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique Deferred, pass Gbuffer: pixel (ps_3_0 psMrt)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    layout(row_major) mat4 WorldViewProj;
    mat4x3 Bones[4];
    vec3 LightDir;
    int NumBones;
    uint UseTint;
    vec4 Tint;
    float SharedTime;
    vec4 fx9_uniform_Accumulator;
} _49;

layout(binding = 2) uniform sampler3D volumeSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;
layout(location = 1) out vec4 fx9_Color1;
vec4 Accumulator;

void main()
{
    Accumulator = _49.fx9_uniform_Accumulator;
    vec4 _262 = dFdy(v_TEXCOORD0);
    vec4 _264 = v_TEXCOORD0 - (_262 * 0.0078125);
    Accumulator += vec4(_264.xy, 0.0, 0.0);
    vec4 _310 = texture(volumeSampler, vec3(_264.xy, 1.0));
    if (!((_49.fx9_AlphaTest.x == 0.0) || (mod(floor((_49.fx9_AlphaTest.x - 1.0) / ((1.0 < _49.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _49.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_310.xyz * 1.5, 1.0);
    fx9_Color1 = vec4(vec4(gl_FragCoord.xy - vec2(0.5), 0.0, 1.0).xy * vec2(0.001953125), gl_FrontFacing ? 1.0 : (-1.0), Accumulator.x);
    gl_FragDepth = _49.WorldViewProj[0].x * 0.5;
}

// ==== technique PostProcess, pass NoVertexShader: vertex (generated fx9_entry)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    layout(row_major) mat4 WorldViewProj;
    mat4x3 Bones[4];
    vec3 LightDir;
    int NumBones;
    uint UseTint;
    vec4 Tint;
    float SharedTime;
    vec4 Accumulator;
} _48;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec4 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    float _134 = (a_POSITION0.w != 0.0) ? (1.0 / a_POSITION0.w) : 1.0;
    v_TEXCOORD0 = a_TEXCOORD0;
    gl_Position = vec4(vec2(fma((a_POSITION0.x + 0.5) * 2.0, _48.fx9_RenderTargetSize.z, -1.0), fma((a_POSITION0.y + 0.4921875) * (-2.0), _48.fx9_RenderTargetSize.w, 1.0)) * _134, a_POSITION0.z * _134, _134);
}

// ==== technique PostProcess, pass NoVertexShader: pixel (ps_2_0 psPost)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    layout(row_major) mat4 WorldViewProj;
    mat4x3 Bones[4];
    vec3 LightDir;
    int NumBones;
    uint UseTint;
    vec4 Tint;
    float SharedTime;
    vec4 Accumulator;
} _40;

layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _155 = dFdy(v_TEXCOORD0);
    vec4 _174 = texture(diffuseSampler, (v_TEXCOORD0 - (_155 * 0.0078125)).xy);
    vec4 _177 = _174 * _40.Tint;
    float _164 = _177.w;
    if (!((_40.fx9_AlphaTest.x == 0.0) || (mod(floor((_40.fx9_AlphaTest.x - 1.0) / ((_164 < _40.fx9_AlphaTest.y) ? 1.0 : ((_164 == _40.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _177;
}

// ==== technique PostProcess, pass NoVertexShaderAtAll: vertex (generated fx9_entry)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    layout(row_major) mat4 WorldViewProj;
    mat4x3 Bones[4];
    vec3 LightDir;
    int NumBones;
    uint UseTint;
    vec4 Tint;
    float SharedTime;
    vec4 Accumulator;
} _48;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec4 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    float _134 = (a_POSITION0.w != 0.0) ? (1.0 / a_POSITION0.w) : 1.0;
    v_TEXCOORD0 = a_TEXCOORD0;
    gl_Position = vec4(vec2(fma((a_POSITION0.x + 0.5) * 2.0, _48.fx9_RenderTargetSize.z, -1.0), fma((a_POSITION0.y + 0.4921875) * (-2.0), _48.fx9_RenderTargetSize.w, 1.0)) * _134, a_POSITION0.z * _134, _134);
}

// ==== technique PostProcess, pass NoVertexShaderAtAll: pixel (ps_2_0 psPost)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    layout(row_major) mat4 WorldViewProj;
    mat4x3 Bones[4];
    vec3 LightDir;
    int NumBones;
    uint UseTint;
    vec4 Tint;
    float SharedTime;
    vec4 Accumulator;
} _40;

layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _155 = dFdy(v_TEXCOORD0);
    vec4 _174 = texture(diffuseSampler, (v_TEXCOORD0 - (_155 * 0.0078125)).xy);
    vec4 _177 = _174 * _40.Tint;
    float _164 = _177.w;
    if (!((_40.fx9_AlphaTest.x == 0.0) || (mod(floor((_40.fx9_AlphaTest.x - 1.0) / ((_164 < _40.fx9_AlphaTest.y) ? 1.0 : ((_164 == _40.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _177;
}

// ==== technique Direct3D10Spelling, pass P0: vertex (vs_4_0 vsQuad)
#version 450

layout(binding = 0, std140) uniform fx9_VSGlobals
{
    vec4 fx9_RenderTargetSize;
    layout(row_major) mat4 WorldViewProj;
    mat4x3 Bones[4];
    vec3 LightDir;
    int NumBones;
    uint UseTint;
    vec4 Tint;
    float SharedTime;
    vec4 Accumulator;
} _81;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec4 v_TEXCOORD0;

void main()
{
    vec4 _109 = a_POSITION0;
    vec2 _183 = _109.xy + (vec2(_81.fx9_RenderTargetSize.z, _81.fx9_RenderTargetSize.w * (-0.984375)) * _109.w);
    vec4 _223 = _109;
    _223.x = _183.x;
    _223.y = _183.y;
    gl_Position = _223;
    v_TEXCOORD0 = vec4(a_TEXCOORD0, 0.0, 1.0);
}

// ==== technique Direct3D10Spelling, pass P0: pixel (ps_4_0 psPost)
#version 450

layout(binding = 1, std140) uniform fx9_PSGlobals
{
    vec4 fx9_AlphaTest;
    layout(row_major) mat4 WorldViewProj;
    mat4x3 Bones[4];
    vec3 LightDir;
    int NumBones;
    uint UseTint;
    vec4 Tint;
    float SharedTime;
    vec4 Accumulator;
} _40;

layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _155 = dFdy(v_TEXCOORD0);
    vec4 _174 = texture(diffuseSampler, (v_TEXCOORD0 - (_155 * 0.0078125)).xy);
    vec4 _177 = _174 * _40.Tint;
    float _164 = _177.w;
    if (!((_40.fx9_AlphaTest.x == 0.0) || (mod(floor((_40.fx9_AlphaTest.x - 1.0) / ((_164 < _40.fx9_AlphaTest.y) ? 1.0 : ((_164 == _40.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _177;
}

