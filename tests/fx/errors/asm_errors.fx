// Malformed D3D9 assembly: each error at the instruction or operand, as fxc reports them.
technique T
{
    pass Unknown
    {
        PixelShader = asm {
            ps_2_0
            mvo r0, c0      // expected-error {{unknown instruction 'mvo'}}
            mov r0, c0.xq   // expected-error {{bad swizzle '.xq'}}
            mov oC0, r0
        };
    }
    pass Registers
    {
        VertexShader = asm {
            vs_1_1
            dcl_position v0
            mov oPos, t0    // expected-error {{register 't0' is not available in vs_1_1}}
            mov r12, v0     // expected-error {{register 'r12' is outside vs_1_1's r0..r11}}
            mov oT0, v0_bx2 // expected-error {{source modifier '_bx2' is not available in vs_1_1}}
        };
    }
    pass TooLong
    {
        PixelShader = asm {
            ps_1_1
            mov r0, c0
            add r0, r0, c0
            add r0, r0, c0
            add r0, r0, c0
            add r0, r0, c0
            add r0, r0, c0
            add r0, r0, c0
            add r0, r0, c0
            add r0, r0, c0  // expected-error {{too many arithmetic instructions for ps_1_1 (at most 8)}}
        };
    }
    pass Profile
    {
        PixelShader = asm {
            ps_2_0
            lit r0, c0      // expected-error {{instruction 'lit' is not available in ps_2_0}}
            texld r0, t0    // expected-error {{'texld' takes 2 source operands, found 1}}
            mov_x2 oC0, r0  // expected-error {{result shifts (_x2, _d2, ...) exist only in ps_1_x}}
        };
    }
    pass Version
    {
        PixelShader = asm { ps_4_0 mov oC0, c0 };  // expected-error {{expected a shader version}}
    }
    pass Blocks
    {
        VertexShader = asm {
            vs_3_0
            dcl_position v0
            mov o1, v0      // expected-error {{output register 'o1' is written but not declared}}
            if_gt v0.x, v0.y  // expected-error@+1 {{unclosed if/rep/loop at the end of the shader}}
            mov r0, v0
        };
    }
    pass Structure
    {
        PixelShader = asm {
            ps_3_0
            else            // expected-error {{'else' without a matching 'if'}}
            mov oC0, c0
        };
        VertexShader = asm { vs_1_1 dcl_position v0 m4x4 oPos, v0, c0 };
    }
    pass TextureAddress
    {
        PixelShader = asm {
            ps_1_1
            tex t0
            texm3x3tex t1, t0   // expected-error {{'texm3x3tex' writes the last register of its matrix rows: t1 has no rows before it}}
        };
    }
    pass Comparison
    {
        PixelShader = asm { ps_3_0 setp_gg p0, c0, c1 };  // expected-error {{unknown comparison '_gg'}}
    }
}
