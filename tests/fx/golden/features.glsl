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
    vec4 _436 = a_BLENDWEIGHT0;
    vec4 _437 = a_BLENDINDICES0;
    vec3 _455;
    _455 = vec3(0.0);
    for (int _454 = 0; _454 < 2; )
    {
        _455 += ((spvWorkaroundRowMajor(_84.Bones[int(_437[_454])]) * a_POSITION0) * _436[_454]);
        _454++;
        continue;
    }
    vec4 _358 = spvWorkaroundRowMajor(_84.WorldViewProj) * vec4(_455, 1.0);
    vec2 _317 = _358.xy + (vec2(_84.fx9_RenderTargetSize.z, _84.fx9_RenderTargetSize.w * (-0.984375)) * _358.w);
    vec4 _449 = _358;
    _449.x = _317.x;
    _449.y = _317.y;
    gl_Position = _449;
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
} _46;

layout(binding = 1) uniform samplerCube envSampler;
layout(binding = 3) uniform sampler1D rampSampler;
layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
centroid in vec4 v_COLOR0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _230 = dFdy(v_TEXCOORD0);
    vec4 _237 = dFdy(v_TEXCOORD1);
    vec3 _240 = (v_TEXCOORD1 - (_237 * 0.0078125)).xyz;
    vec4 _244 = dFdy(v_COLOR0);
    vec4 _275 = texture(envSampler, _240);
    vec4 _279 = texture(rampSampler, clamp(dot(normalize(_240), _46.LightDir), 0.0, 1.0));
    vec4 _284 = texture(diffuseSampler, (v_TEXCOORD0 - (_230 * 0.0078125)).xy);
    vec4 _287 = _284 * (v_COLOR0 - (_244 * 0.0078125));
    float _297 = _287.w;
    int _313 = int(_46.fx9_AlphaTest.x);
    if (!((_313 == 0) || (((_313 - 1) & ((_297 < _46.fx9_AlphaTest.y) ? 1 : ((_297 == _46.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(((_287.xyz * _279.xyz) * 1.5) + (_275.xyz * 0.100000001490116119384765625), _297);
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
    vec2 _181 = _109.xy + (vec2(_81.fx9_RenderTargetSize.z, _81.fx9_RenderTargetSize.w * (-0.984375)) * _109.w);
    vec4 _221 = _109;
    _221.x = _181.x;
    _221.y = _181.y;
    gl_Position = _221;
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
    vec4 _259 = dFdy(v_TEXCOORD0);
    vec4 _261 = v_TEXCOORD0 - (_259 * 0.0078125);
    Accumulator += vec4(_261.xy, 0.0, 0.0);
    vec4 _307 = texture(volumeSampler, vec3(_261.xy, 1.0));
    int _350 = int(_49.fx9_AlphaTest.x);
    if (!((_350 == 0) || (((_350 - 1) & ((1.0 < _49.fx9_AlphaTest.y) ? 1 : ((1.0 == _49.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_307.xyz * 1.5, 1.0);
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
    float _132 = (a_POSITION0.w != 0.0) ? (1.0 / a_POSITION0.w) : 1.0;
    v_TEXCOORD0 = a_TEXCOORD0;
    gl_Position = vec4(vec2(fma((a_POSITION0.x + 0.5) * 2.0, _48.fx9_RenderTargetSize.z, -1.0), fma((a_POSITION0.y + 0.4921875) * (-2.0), _48.fx9_RenderTargetSize.w, 1.0)) * _132, a_POSITION0.z * _132, _132);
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
} _41;

layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _154 = dFdy(v_TEXCOORD0);
    vec4 _173 = texture(diffuseSampler, (v_TEXCOORD0 - (_154 * 0.0078125)).xy);
    vec4 _176 = _173 * _41.Tint;
    float _163 = _176.w;
    int _188 = int(_41.fx9_AlphaTest.x);
    if (!((_188 == 0) || (((_188 - 1) & ((_163 < _41.fx9_AlphaTest.y) ? 1 : ((_163 == _41.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _176;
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
    float _132 = (a_POSITION0.w != 0.0) ? (1.0 / a_POSITION0.w) : 1.0;
    v_TEXCOORD0 = a_TEXCOORD0;
    gl_Position = vec4(vec2(fma((a_POSITION0.x + 0.5) * 2.0, _48.fx9_RenderTargetSize.z, -1.0), fma((a_POSITION0.y + 0.4921875) * (-2.0), _48.fx9_RenderTargetSize.w, 1.0)) * _132, a_POSITION0.z * _132, _132);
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
} _41;

layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _154 = dFdy(v_TEXCOORD0);
    vec4 _173 = texture(diffuseSampler, (v_TEXCOORD0 - (_154 * 0.0078125)).xy);
    vec4 _176 = _173 * _41.Tint;
    float _163 = _176.w;
    int _188 = int(_41.fx9_AlphaTest.x);
    if (!((_188 == 0) || (((_188 - 1) & ((_163 < _41.fx9_AlphaTest.y) ? 1 : ((_163 == _41.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _176;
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
    vec2 _181 = _109.xy + (vec2(_81.fx9_RenderTargetSize.z, _81.fx9_RenderTargetSize.w * (-0.984375)) * _109.w);
    vec4 _221 = _109;
    _221.x = _181.x;
    _221.y = _181.y;
    gl_Position = _221;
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
} _41;

layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _154 = dFdy(v_TEXCOORD0);
    vec4 _173 = texture(diffuseSampler, (v_TEXCOORD0 - (_154 * 0.0078125)).xy);
    vec4 _176 = _173 * _41.Tint;
    float _163 = _176.w;
    int _188 = int(_41.fx9_AlphaTest.x);
    if (!((_188 == 0) || (((_188 - 1) & ((_163 < _41.fx9_AlphaTest.y) ? 1 : ((_163 == _41.fx9_AlphaTest.y) ? 2 : 4))) != 0)))
    {
        discard;
    }
    fx9_Color0 = _176;
}

