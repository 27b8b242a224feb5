#pragma once
// Compiling assembled GLSL into GL programs.
#include <string>

#include "renderer/gl/objects.h"
#include "renderer/shader/assembler.h"

namespace easel::shader {

// Compiles and links a compute program. On failure throws easel::Error whose message holds
// `name` and the driver log mapped to file(line) by mapLog().
gl::Program compileCompute(const AssembledSource& source, const std::string& name);

}  // namespace easel::shader
