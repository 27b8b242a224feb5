// Compute program compilation: the driver's log comes back mapped to file(line).
#include "renderer/shader/compile.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include "data/error.h"
#include "renderer/gl/context.h"
#include "renderer/shader/program_cache.h"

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

// One compiled stage; throws with `kind` and the mapped log.
GLuint compileStage(GLenum stage, const AssembledSource& source, const std::string& kind,
                    const std::string& name) {
  if (gl::currentContext() == nullptr) throw Error(kind + " '" + name + "': no current GL context");
  const GLuint shader = glCreateShader(stage);
  if (shader == 0) throw Error(kind + " '" + name + "': glCreateShader failed");
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = mapLog(shaderLog(shader), source);
    glDeleteShader(shader);
    throw Error(kind + " '" + name + "' failed to compile:\n" + log);
  }
  return shader;
}

gl::Program link(const std::vector<GLuint>& shaders, const AssembledSource& logSource,
                 const std::string& kind, const std::string& name) {
  gl::Program program(glCreateProgram());
  for (GLuint s : shaders) glAttachShader(program.id(), s);
  glLinkProgram(program.id());
  for (GLuint s : shaders) {
    glDetachShader(program.id(), s);
    glDeleteShader(s);
  }
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE)
    throw Error(kind + " '" + name + "' failed to link:\n" +
                mapLog(programLog(program.id()), logSource));
  glObjectLabel(GL_PROGRAM, program.id(), -1, name.c_str());
  return program;
}

}  // namespace

gl::Program compileCompute(const AssembledSource& source, const std::string& name) {
  const GLuint shader = compileStage(GL_COMPUTE_SHADER, source, "compute program", name);
  return link({shader}, source, "compute program", name);
}

gl::Program compileGraphics(const AssembledSource& vertex, const AssembledSource& fragment,
                            const std::string& name) {
  const GLuint vs = compileStage(GL_VERTEX_SHADER, vertex, "vertex shader", name);
  GLuint fs = 0;
  try {
    fs = compileStage(GL_FRAGMENT_SHADER, fragment, "fragment shader", name);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  return link({vs, fs}, fragment, "graphics program", name);
}

gl::Program compileVariant(const std::string& entryFile,
                           const std::map<std::string, std::string>& defines,
                           const std::string& name, const std::string& dumpDir) {
  const AssembledSource src = assemble(entryFile, defines, directoryLoader(defaultShaderDir()));
  if (!dumpDir.empty()) {
    std::filesystem::create_directories(dumpDir);
    std::ofstream(std::filesystem::path(dumpDir) / (name + ".comp")) << src.text;
  }
  return compileCompute(src, name);
}

gl::Program buildCompute(const std::string& entryFile,
                         const std::map<std::string, std::string>& defines) {
  const AssembledSource source = assemble(entryFile, defines, directoryLoader(defaultShaderDir()));
  return compileCompute(source, entryFile);
}

}  // namespace easel::shader
