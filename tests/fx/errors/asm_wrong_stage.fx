// A pixel-shader asm block given to VertexShader: the stage check names both.
technique T
{
    pass P
    {
        VertexShader = asm { ps_2_0 mov oC0, c0 };  // expected-error {{profile 'ps_2_0' compiles a pixel shader, but this state takes a vertex shader}}
    }
}
