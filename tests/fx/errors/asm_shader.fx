technique T
{
    pass P
    {
        PixelShader = asm { ps_2_0 mov oC0, c0 }; // expected-error {{asm shader blocks are not supported}}
    }
}
