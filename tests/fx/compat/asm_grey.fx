// The thesis's grey conversion (effects/grey.fx) in ps_1_1 assembly, as a 2003 effect would
// write it: no vertex shader (pre-transformed quad), the image on texture stage 0, the weights
// in a def constant. fx9 run renders it byte-identical to the HLSL effect (tests/cli).
texture inputImage;

technique GreyAsm
{
    pass P0
    {
        CullMode = NONE;
        ZEnable = FALSE;
        Texture[0] = <inputImage>;
        MinFilter[0] = POINT;
        MagFilter[0] = POINT;
        AddressU[0] = CLAMP;
        AddressV[0] = CLAMP;
        PixelShader = asm
        {
            ps_1_1
            def c0, 0.299, 0.587, 0.114, 1.0
            tex t0
            dp3 r0.rgb, t0, c0    ; Y = 0.299 R + 0.587 G + 0.114 B
            +mov r0.a, c0.a
        };
    }
}
