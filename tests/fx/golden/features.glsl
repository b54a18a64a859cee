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
    vec4 _231 = dFdy(v_TEXCOORD0);
    vec4 _238 = dFdy(v_TEXCOORD1);
    vec3 _241 = (v_TEXCOORD1 - (_238 * 0.0078125)).xyz;
    vec4 _245 = dFdy(v_COLOR0);
    vec4 _276 = texture(envSampler, _241);
    vec4 _280 = texture(rampSampler, clamp(dot(normalize(_241), _45.LightDir), 0.0, 1.0));
    vec4 _285 = texture(diffuseSampler, (v_TEXCOORD0 - (_231 * 0.0078125)).xy);
    vec4 _288 = _285 * (v_COLOR0 - (_245 * 0.0078125));
    float _298 = _288.w;
    if (!((_45.fx9_AlphaTest.x == 0.0) || (mod(floor((_45.fx9_AlphaTest.x - 1.0) / ((_298 < _45.fx9_AlphaTest.y) ? 1.0 : ((_298 == _45.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(((_288.xyz * _280.xyz) * 1.5) + (_276.xyz * 0.100000001490116119384765625), _298);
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
    vec4 _260 = dFdy(v_TEXCOORD0);
    vec4 _262 = v_TEXCOORD0 - (_260 * 0.0078125);
    Accumulator += vec4(_262.xy, 0.0, 0.0);
    vec4 _308 = texture(volumeSampler, vec3(_262.xy, 1.0));
    if (!((_49.fx9_AlphaTest.x == 0.0) || (mod(floor((_49.fx9_AlphaTest.x - 1.0) / ((1.0 < _49.fx9_AlphaTest.y) ? 1.0 : ((1.0 == _49.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = vec4(_308.xyz * 1.5, 1.0);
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
} _40;

layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _153 = dFdy(v_TEXCOORD0);
    vec4 _172 = texture(diffuseSampler, (v_TEXCOORD0 - (_153 * 0.0078125)).xy);
    vec4 _175 = _172 * _40.Tint;
    float _162 = _175.w;
    if (!((_40.fx9_AlphaTest.x == 0.0) || (mod(floor((_40.fx9_AlphaTest.x - 1.0) / ((_162 < _40.fx9_AlphaTest.y) ? 1.0 : ((_162 == _40.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _175;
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
} _40;

layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _153 = dFdy(v_TEXCOORD0);
    vec4 _172 = texture(diffuseSampler, (v_TEXCOORD0 - (_153 * 0.0078125)).xy);
    vec4 _175 = _172 * _40.Tint;
    float _162 = _175.w;
    if (!((_40.fx9_AlphaTest.x == 0.0) || (mod(floor((_40.fx9_AlphaTest.x - 1.0) / ((_162 < _40.fx9_AlphaTest.y) ? 1.0 : ((_162 == _40.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _175;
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
} _40;

layout(binding = 0) uniform sampler2D diffuseSampler;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 fx9_Color0;

void main()
{
    vec4 _153 = dFdy(v_TEXCOORD0);
    vec4 _172 = texture(diffuseSampler, (v_TEXCOORD0 - (_153 * 0.0078125)).xy);
    vec4 _175 = _172 * _40.Tint;
    float _162 = _175.w;
    if (!((_40.fx9_AlphaTest.x == 0.0) || (mod(floor((_40.fx9_AlphaTest.x - 1.0) / ((_162 < _40.fx9_AlphaTest.y) ? 1.0 : ((_162 == _40.fx9_AlphaTest.y) ? 2.0 : 4.0))), 2.0) >= 1.0)))
    {
        discard;
    }
    fx9_Color0 = _175;
}

