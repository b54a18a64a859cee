// ==== diagnostics
tests/fx/errors/asm_wrong_stage.fx:6:24: error: profile 'ps_2_0' compiles a pixel shader, but this state takes a vertex shader
