#include "fusion/render/mesh_pass.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>

#include "data/error.h"
#include "fusion/render/flat_triangles.h"
#include "renderer/shader/assembler.h"
#include "renderer/shader/compile.h"

namespace easel {

glm::dmat4 meshViewProjection(const Camera& cam, int width, int height, double near, double far) {
  const CameraBasis b = cameraBasis(cam);
  const double h = viewPlaneHeight(cam);
  const double w = h * double(width) / double(height);
  glm::dmat4 view(1.0);  // rows: right, up, forward (camera coordinates xr, yu, zf)
  for (int c = 0; c < 3; ++c) {
    view[c][0] = b.right[c];
    view[c][1] = b.up[c];
    view[c][2] = b.forward[c];
  }
  view[3] = glm::dvec4(-glm::dot(b.right, cam.eye), -glm::dot(b.up, cam.eye),
                       -glm::dot(b.forward, cam.eye), 1.0);
  glm::dmat4 proj(0.0);
  if (cam.orthographic) {
    proj[0][0] = 2.0 / w;
    proj[1][1] = 2.0 / h;
    proj[2][2] = 2.0 / (far - near);
    proj[3][2] = -(far + near) / (far - near);
    proj[3][3] = 1.0;
  } else {
    // u = xr / (zf w) and NDC x = 2u; the same for y. w_clip = zf.
    proj[0][0] = 2.0 / w;
    proj[1][1] = 2.0 / h;
    proj[2][2] = (far + near) / (far - near);
    proj[3][2] = -2.0 * far * near / (far - near);
    proj[2][3] = 1.0;
  }
  return proj * view;
}

MeshPass::MeshPass() {
  const auto loader = shader::directoryLoader(shader::defaultShaderDir());
  program_ =
      shader::compileGraphics(shader::assemble("fusion/mesh.vert.glsl", {}, loader),
                              shader::assemble("fusion/mesh.frag.glsl", {}, loader), "fusion/mesh");
  vao_ = gl::createVertexArray("opaque meshes");
  framebuffer_ = gl::createFramebuffer("opaque mesh pass");
}

void MeshPass::upload(const FusedJob& job) {
  std::vector<const Mesh*> meshes;
  std::vector<std::size_t> triangles;
  for (const OpaqueMesh& m : job.meshes) {
    meshes.push_back(m.mesh);
    triangles.push_back(m.mesh->triangles.size());
  }
  if (vertices_ && meshes == uploaded_ && triangles == uploadedTriangles_) return;
  std::vector<glm::vec3> data;
  draws_.clear();
  for (const OpaqueMesh& om : job.meshes) {
    const int first = int(data.size() / 2);
    draws_.push_back({first, appendFlatTriangles(*om.mesh, om.name, data)});
  }
  vertices_ = gl::Buffer();
  vertices_ = gl::Buffer::create(
      data.size() * sizeof(glm::vec3), data.data(), 0,
      "opaque mesh vertices (" + std::to_string(data.size() / 6) + " triangles)");
  bindFlatTriangleLayout(vao_, vertices_);
  uploaded_ = meshes;
  uploadedTriangles_ = triangles;
}

void MeshPass::render(const FusedJob& job) {
  const auto t0 = std::chrono::steady_clock::now();
  const int w = job.settings.width, h = job.settings.height;
  if (!colour_ || w != width_ || h != height_) {
    colour_ = gl::Texture();
    rayT_ = gl::Texture();
    depth_ = gl::Texture();
    const std::size_t px = std::size_t(w) * h;
    colour_ = gl::Texture::create2D(GL_RGBA32F, w, h, px * 16, "mesh pass colour (RGBA32F)");
    rayT_ = gl::Texture::create2D(GL_R32F, w, h, px * 4, "mesh pass ray parameter (R32F)");
    depth_ = gl::Texture::create2D(GL_DEPTH_COMPONENT32F, w, h, px * 4, "mesh pass depth");
    glNamedFramebufferTexture(framebuffer_.id(), GL_COLOR_ATTACHMENT0, colour_.id(), 0);
    glNamedFramebufferTexture(framebuffer_.id(), GL_COLOR_ATTACHMENT1, rayT_.id(), 0);
    glNamedFramebufferTexture(framebuffer_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glNamedFramebufferDrawBuffers(framebuffer_.id(), 2, buffers);
    if (glCheckNamedFramebufferStatus(framebuffer_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("the opaque-mesh framebuffer is incomplete on this GL implementation");
    width_ = w;
    height_ = h;
  }
  upload(job);

  // Near and far planes from the meshes' extent along the view axis.
  const glm::dvec3 forward = cameraBasis(job.camera).forward;
  ViewDepthRange depth;
  for (const OpaqueMesh& m : job.meshes)
    for (const glm::vec3& p : m.mesh->positions) depth.add(job.camera, forward, glm::dvec3(p));
  const auto [near, far] = depth.planes(job.camera);
  const glm::mat4 vp(meshViewProjection(job.camera, w, h, near, far));

  const float clearColour[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  const float clearT = std::numeric_limits<float>::infinity();
  const float clearDepth = 1.0f;
  glClearNamedFramebufferfv(framebuffer_.id(), GL_COLOR, 0, clearColour);
  glClearNamedFramebufferfv(framebuffer_.id(), GL_COLOR, 1, &clearT);
  glClearNamedFramebufferfv(framebuffer_.id(), GL_DEPTH, 0, &clearDepth);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // two-sided, like the reference's hit test
  glDisable(GL_BLEND);
  glUseProgram(program_.id());
  const GLuint p = program_.id();
  glProgramUniformMatrix4fv(p, glGetUniformLocation(p, "viewProjection"), 1, GL_FALSE,
                            glm::value_ptr(vp));
  glProgramUniform3f(p, glGetUniformLocation(p, "eye"), float(job.camera.eye.x),
                     float(job.camera.eye.y), float(job.camera.eye.z));
  glProgramUniform3f(p, glGetUniformLocation(p, "forward"), float(forward.x), float(forward.y),
                     float(forward.z));
  glProgramUniform1i(p, glGetUniformLocation(p, "orthographic"), job.camera.orthographic ? 1 : 0);
  glProgramUniform2f(p, glGetUniformLocation(p, "meshShading"), float(job.meshShading.ambient),
                     float(job.meshShading.diffuse));
  glBindVertexArray(vao_.id());
  for (std::size_t i = 0; i < job.meshes.size(); ++i) {
    const glm::vec3 c(job.meshes[i].colour);
    glProgramUniform3f(p, glGetUniformLocation(p, "meshColour"), c.r, c.g, c.b);
    glDrawArrays(GL_TRIANGLES, draws_[i].first, draws_[i].second);
  }
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDisable(GL_DEPTH_TEST);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  gl::checkError("drawing the opaque meshes");
  ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace easel
