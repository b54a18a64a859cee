// Compiles and links generated GLSL with glslang's GLSL front end, so a golden file or a
// translation result can never hold GLSL that a GL 4.50 driver would reject.
#pragma once

#include <string>

namespace fx9_test {

// Returns "" when the vertex and fragment shaders compile and link; else the compiler log.
std::string check_glsl_program(const std::string& vertex, const std::string& fragment);

}  // namespace fx9_test
