// D3D9 assembly as DirectX SDK samples and 2003-2005 engines wrote it: shader variables holding
// asm blocks, constants bound with VertexShaderConstant* pass states, texture stages bound with
// Texture[n] and Sampler[n], ';' and '//' comments, both version spellings.
float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float4x4 World : WORLD;
float4 LightDir = { 0.0, 0.7071, -0.7071, 0.0 };
float4 Ambient = { 0.2, 0.2, 0.2, 1.0 };
float Shininess = 16;
texture DiffuseMap;
texture NormalMap;
textureCUBE EnvMap;
sampler DiffuseSampler = sampler_state { Texture = <DiffuseMap>; MinFilter = Linear; MagFilter = Linear; MipFilter = Linear; };

VertexShader DiffuseVS = asm
{
    vs_1_1
    dcl_position v0
    dcl_normal v3
    dcl_texcoord0 v7
    ; transform the position (rows c0..c3 hold the matrix's columns)
    m4x4 oPos, v0, c0
    ; N.L lighting in world space, clamped; it's the classic SDK sample
    m3x3 r0.xyz, v3, c4
    dp3 r1.x, r0, r0
    rsq r1.x, r1.x
    mul r0.xyz, r0, r1.x
    dp3 r1, r0, -c8
    max r1, r1, c9.x
    add oD0, r1, c10
    mov oT0.xy, v7
};

PixelShader DiffusePS = asm
{
    ps.1.1
    tex t0
    mul r0, t0, v0      // modulate by the lit colour
};

PixelShader DetailPS = asm
{
    ps_1_4
    def c0, 0.5, 0.5, 0.5, 1.0
    texld r0, t0
    texcrd r1.rgb, t0
    mul r0.rgb, r0, c0
    +mov r0.a, c0.a
    phase
    texld r2, r0
    mad_sat r0, r2, v0, r0
};

VertexShader FlowVS = asm
{
    vs_2_0
    defi i0, 3, 0, 0, 0
    defb b0, true
    dcl_position v0
    dcl_texcoord0 v1
    mov r0, v0
    rep i0
        add r0.x, r0.x, c11.x
    endrep
    if b0
        m4x4 oPos, r0, c0
    else
        mov oPos, v0
    endif
    mova a0.x, c11.y
    mov oT0, c[a0.x + 12]
    mov oT1, v1
};

PixelShader Ps20 = asm
{
    ps_2_0
    def c1, 2.0, -1.0, 0.0, 1.0
    dcl t0.xy
    dcl t1.xyz
    dcl_2d s0
    dcl_2d s1
    dcl_cube s2
    texld r0, t0, s0
    texld r1, t0, s1
    mad r1.xyz, r1, c1.x, c1.y
    nrm r2.xyz, r1
    dp3 r3, r2, t1
    texld r4, r2, s2
    cmp r3, r3, r3, c1.z
    mad r0, r0, r3, r4
    mov oC0, r0
};

PixelShader Ps30 = asm
{
    ps_3_0
    def c0, 0.0, 0.5, 1.0, 2.0
    dcl_texcoord0 v0.xy
    dcl_color0 v1
    dcl vFace
    dcl_2d s0
    texld r0, v0, s0
    setp_lt p0.x, vFace, c0.x
    (p0.x) mov r0.rgb, c0.y
    mul oC0, r0, v1
};

technique SdkDiffuse
{
    pass P0
    {
        VertexShaderConstant4[0] = <WorldViewProj>;
        VertexShaderConstant3[4] = <World>;
        VertexShaderConstant1[8] = <LightDir>;
        VertexShaderConstant1[9] = { 0.0, 0.0, 0.0, 0.0 };
        VertexShaderConstant1[10] = <Ambient>;
        Sampler[0] = (DiffuseSampler);
        VertexShader = (DiffuseVS);
        PixelShader = (DiffusePS);
    }
    pass P1
    {
        Texture[0] = <DiffuseMap>;
        Texture[1] = <NormalMap>;
        AlphaBlendEnable = true;
        SrcBlend = DestColor;
        DestBlend = Zero;
        VertexShader = (DiffuseVS);
        PixelShader = (DetailPS);
    }
}

technique Sm2
{
    pass P0
    {
        VertexShaderConstant4[0] = <WorldViewProj>;
        VertexShaderConstantF[11] = { 0.1, 1.0, 0.0, 0.0 };
        Texture[0] = <DiffuseMap>;
        Texture[1] = <NormalMap>;
        Texture[2] = <EnvMap>;
        VertexShader = (FlowVS);
        PixelShader = (Ps20);
    }
    pass P1
    {
        VertexShader = compile vs_3_0 PassThrough();
        PixelShader = (Ps30);
    }
}

struct VOut { float4 pos : POSITION; float2 uv : TEXCOORD0; float4 color : COLOR0; };
VOut PassThrough(float4 p : POSITION, float2 uv : TEXCOORD0) { VOut o; o.pos = p; o.uv = uv; o.color = 1; return o; }

technique InlineAsm
{
    pass P0
    {
        VertexShader = asm { vs_1_1 dcl_position v0 mov oPos, v0 };
        PixelShader = asm { ps_1_3 def c0, 1, 0.5, 0.25, 1 mov r0, c0 };
    }
}
