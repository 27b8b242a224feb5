#pragma once
// Compiling assembled GLSL into GL programs. Needs a current context (gl/context.h).
//
//   auto ctx = easel::gl::createHeadlessContext();
//   auto src = easel::shader::assemble("raycast.comp.glsl", {{"EASEL_TRICUBIC", "1"}},
//                                      easel::shader::directoryLoader(
//                                          easel::shader::defaultShaderDir()));
//   easel::gl::Program p = easel::shader::compileCompute(src, "raycast");
#include <map>
#include <string>

#include "renderer/gl/objects.h"
#include "renderer/shader/assembler.h"

namespace easel::shader {

// Compiles and links a compute program. On failure throws easel::Error whose message holds
// `name` and the driver log mapped to file(line) by mapLog().
gl::Program compileCompute(const AssembledSource& source, const std::string& name);

// Compiles and links a vertex + fragment program, errors as compileCompute's.
gl::Program compileGraphics(const AssembledSource& vertex, const AssembledSource& fragment,
                            const std::string& name);

// assemble() from defaultShaderDir() + compileCompute(), named after the entry file.
gl::Program buildCompute(const std::string& entryFile,
                         const std::map<std::string, std::string>& defines = {});

}  // namespace easel::shader
