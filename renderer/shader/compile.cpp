// Compute program compilation: the driver's log comes back mapped to file(line).
#include "renderer/shader/compile.h"

#include <algorithm>

#include "data/error.h"
#include "renderer/gl/context.h"

namespace easel::shader {
namespace {

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

}  // namespace

gl::Program compileCompute(const AssembledSource& source, const std::string& name) {
  if (gl::currentContext() == nullptr) {
    throw Error("compute program '" + name + "': no current GL context");
  }
  const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  if (shader == 0) throw Error("compute program '" + name + "': glCreateShader failed");
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = mapLog(shaderLog(shader), source);
    glDeleteShader(shader);
    throw Error("compute program '" + name + "' failed to compile:\n" + log);
  }
  gl::Program program(glCreateProgram());
  glAttachShader(program.id(), shader);
  glLinkProgram(program.id());
  glDetachShader(program.id(), shader);
  glDeleteShader(shader);
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    throw Error("compute program '" + name + "' failed to link:\n" +
                mapLog(programLog(program.id()), source));
  }
  glObjectLabel(GL_PROGRAM, program.id(), -1, name.c_str());
  return program;
}

gl::Program buildCompute(const std::string& entryFile,
                         const std::map<std::string, std::string>& defines) {
  const AssembledSource source = assemble(entryFile, defines, directoryLoader(defaultShaderDir()));
  return compileCompute(source, entryFile);
}

}  // namespace easel::shader
