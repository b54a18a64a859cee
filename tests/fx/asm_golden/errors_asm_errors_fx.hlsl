// ==== diagnostics
tests/fx/errors/asm_errors.fx:8:13: error: unknown instruction 'mvo'
tests/fx/errors/asm_errors.fx:9:24: error: bad swizzle '.xq' (components are xyzw or rgba)
tests/fx/errors/asm_errors.fx:18:23: error: register 't0' is not available in vs_1_1
tests/fx/errors/asm_errors.fx:19:17: error: register 'r12' is outside vs_1_1's r0..r11
tests/fx/errors/asm_errors.fx:20:22: error: source modifier '_bx2' is not available in vs_1_1
tests/fx/errors/asm_errors.fx:35:13: error: too many arithmetic instructions for ps_1_1 (at most 8)
tests/fx/errors/asm_errors.fx:42:13: error: instruction 'lit' is not available in ps_2_0
tests/fx/errors/asm_errors.fx:43:13: error: 'texld' takes 2 source operands, found 1
tests/fx/errors/asm_errors.fx:44:13: error: result shifts (_x2, _d2, ...) exist only in ps_1_x
tests/fx/errors/asm_errors.fx:49:29: error: expected a shader version (vs_1_0, vs_1_1, vs_2_0, vs_2_x, vs_3_0, ps_1_1..ps_1_4, ps_2_0, ps_2_x, ps_3_0) to start the asm block, found 'ps_4_0'
tests/fx/errors/asm_errors.fx:56:17: error: output register 'o1' is written but not declared (dcl_texcoord0 o1, ...)
tests/fx/errors/asm_errors.fx:58:13: error: unclosed if/rep/loop at the end of the shader
tests/fx/errors/asm_errors.fx:65:13: error: 'else' without a matching 'if'
tests/fx/errors/asm_errors.fx:75:24: error: 'texm3x3tex' writes the last register of its matrix rows: t1 has no rows before it
tests/fx/errors/asm_errors.fx:80:36: error: unknown comparison '_gg' (expected _gt, _lt, _ge, _le, _eq or _ne)
