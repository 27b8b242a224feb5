#include "renderer/raycast/probe.h"

#include <glm/vec4.hpp>

#include "renderer/raycast/raycast_params.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/raycast/volume_texture.h"
#include "renderer/shader/assembler.h"
#include "renderer/shader/compile.h"

namespace easel {

namespace {

std::vector<float> runProbe(std::map<std::string, std::string> defines,
                            const std::vector<glm::vec4>& inputs, const RaycastParams& params,
                            const VolumeTexture* volume) {
  const shader::AssembledSource src =
      shader::assemble("raycast/probe.comp.glsl", defines,
                       shader::directoryLoader(shader::defaultShaderDir()));
  const gl::Program prog = shader::compileCompute(src, "raycast probe");
  const std::size_t n = inputs.size();
  gl::Buffer ubo = gl::Buffer::create(sizeof(params), &params, 0, "probe parameters");
  gl::Buffer in = gl::Buffer::create(std::max<std::size_t>(n, 1) * sizeof(glm::vec4),
                                     inputs.data(), 0, "probe inputs");
  gl::Buffer out = gl::Buffer::create(std::max<std::size_t>(n, 1) * sizeof(float), nullptr,
                                      GL_MAP_READ_BIT, "probe outputs");
  glUseProgram(prog.id());
  glUniform1ui(0, GLuint(n));
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, in.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, out.id());
  if (volume) glBindTextureUnit(0, volume->texture.id());
  glDispatchCompute(GLuint((n + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<float> result(n);
  glGetNamedBufferSubData(out.id(), 0, GLsizeiptr(n * sizeof(float)), result.data());
  gl::checkError("running the raycast probe");
  return result;
}

}  // namespace

std::vector<float> gpuReconstruct(const Volume& volume, Kernel kernel,
                                  const std::vector<glm::vec3>& positions) {
  const VolumeTexture vt = uploadVolumeTexture(volume);
  RaycastParams p{};
  p.valueMap = vt.valueMap;
  p.dims = glm::ivec4(volume.dims()[0], volume.dims()[1], volume.dims()[2], 1);
  std::vector<glm::vec4> in;
  in.reserve(positions.size());
  for (const auto& q : positions) in.emplace_back(q, 0.0f);
  auto defines = ShaderKey{kernel, false, false}.defines();
  defines["PROBE_RECONSTRUCT"] = "1";
  return runProbe(defines, in, p, &vt);
}

std::vector<float> gpuCorrectOpacity(const std::vector<glm::vec2>& alphaAndStep) {
  RaycastParams p{};
  std::vector<glm::vec4> in;
  in.reserve(alphaAndStep.size());
  for (const auto& q : alphaAndStep) in.emplace_back(q, 0.0f, 0.0f);
  auto defines = ShaderKey{}.defines();
  defines["PROBE_OPACITY"] = "1";
  return runProbe(defines, in, p, nullptr);
}

}  // namespace easel
