// The per-process caches of loading, besides the stage cache (translator.cpp): each can be
// dropped, and clear_translation_cache() drops them all, so that a "cold" load is cold.
#pragma once

namespace fx {

// Parses of the HLSL generated for asm blocks (asm_shader.cpp).
void clear_generated_parse_cache();
// Compiled effects and shaders decompiled to effect source (bytecode/binary.cpp).
void clear_decompile_cache();

}  // namespace fx
