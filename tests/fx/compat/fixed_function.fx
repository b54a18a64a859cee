// Passes with no shaders, or only one, as D3D9-era engines, FX Composer 1.x and SDK samples
// wrote them: transform and lighting from pass states, texture stages, fog, texture-coordinate
// generation, a vertex shader with the fixed-function pixel stage, and a pass with neither.
float4x4 World : WORLD;
float4x4 View : VIEW;
float4x4 Projection : PROJECTION;
float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float4 LightDirection = { 0.5, -1.0, 0.5, 0.0 };
float4 LightColor = { 1.0, 0.95, 0.8, 1.0 };
float4 MaterialColor = { 0.8, 0.8, 0.8, 1.0 };
float3 LampPosition = { 0, 4, -3 };
texture BaseTexture;
texture DetailTexture;
textureCUBE Environment;

technique FixedFunctionLit
{
    pass P0
    {
        WorldTransform[0] = <World>;
        ViewTransform = <View>;
        ProjectionTransform = <Projection>;
        Lighting = true;
        SpecularEnable = true;
        Ambient = 0x00404040;
        LightEnable[0] = true;
        LightType[0] = Directional;
        LightDirection[0] = <LightDirection>;
        LightDiffuse[0] = <LightColor>;
        LightSpecular[0] = { 1, 1, 1, 1 };
        LightEnable[1] = true;
        LightType[1] = Point;
        LightPosition[1] = <LampPosition>;
        LightDiffuse[1] = { 0.5, 0.4, 0.2, 1 };
        LightRange[1] = 20;
        LightAttenuation0[1] = 1;
        LightAttenuation1[1] = 0.1;
        MaterialDiffuse = <MaterialColor>;
        MaterialAmbient = <MaterialColor>;
        MaterialSpecular = { 0.5, 0.5, 0.5, 1 };
        MaterialPower = 32;
        Texture[0] = <BaseTexture>;
        ColorOp[0] = Modulate;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;
        AlphaOp[0] = SelectArg1;
        AlphaArg1[0] = Diffuse;
        Texture[1] = <DetailTexture>;
        ColorOp[1] = AddSigned;
        ColorArg1[1] = Texture;
        ColorArg2[1] = Current;
        ColorOp[2] = Disable;
        FogEnable = true;
        FogVertexMode = Linear;
        FogStart = 10;
        FogEnd = 100;
        FogColor = 0x00808080;
    }
}

technique EnvironmentMapped
{
    pass P0
    {
        WorldTransform[0] = <World>;
        ViewTransform = <View>;
        ProjectionTransform = <Projection>;
        Lighting = false;
        Texture[0] = <Environment>;
        TexCoordIndex[0] = CameraSpaceReflectionVector;
        ColorOp[0] = SelectArg1;
        ColorArg1[0] = Texture;
        TextureFactor = 0x80FFFFFF;
        AlphaOp[0] = SelectArg1;
        AlphaArg1[0] = TFactor;
        AlphaBlendEnable = true;
        SrcBlend = SrcAlpha;
        DestBlend = InvSrcAlpha;
    }
}

struct VOut { float4 pos : POSITION; float4 diffuse : COLOR0; float2 uv : TEXCOORD0; };
VOut TransformVS(float4 p : POSITION, float2 uv : TEXCOORD0)
{
    VOut o;
    o.pos = mul(p, WorldViewProj);
    o.diffuse = MaterialColor;
    o.uv = uv;
    return o;
}

technique VertexShaderOnly
{
    pass P0
    {
        VertexShader = compile vs_2_0 TransformVS();
        Texture[0] = <BaseTexture>;
        ColorOp[0] = Modulate2x;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;
    }
    pass NullPixelShader
    {
        VertexShader = compile vs_2_0 TransformVS();
        PixelShader = NULL;
    }
}

technique FlexibleVertexFormats
{
    pass Untransformed
    {
        FVF = XYZ | Normal | Diffuse | Tex1;   // object-space vertices: transform and lighting
        Lighting = False;
        Texture[0] = <BaseTexture>;
        ColorOp[0] = Modulate;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Current;
        ColorOp[1] = Disable;
        AlphaOp[1] = Disable;
    }
    pass PreTransformed
    {
        FVF = XYZRHW | DIFFUSE | TEX1;          // screen pixels
        TextureFactor = -1;                    // opaque white
        ColorOp[0] = SelectArg1;
        ColorArg1[0] = TFactor;
        AlphaOp[0] = SelectArg1;
        AlphaArg1[0] = Diffuse;
    }
}

technique NoShadersAtAll
{
    pass P0
    {
        ZEnable = false;
        CullMode = None;
    }
}
