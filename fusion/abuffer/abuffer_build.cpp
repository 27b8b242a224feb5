#include "fusion/abuffer/abuffer_build.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <limits>

#include "data/error.h"
#include "fusion/abuffer/fragment_pool.h"
#include "fusion/render/flat_triangles.h"
#include "fusion/render/mesh_pass.h"
#include "fusion/render/visible_boxes.h"
#include "renderer/shader/assembler.h"
#include "renderer/shader/compile.h"

namespace easel {

namespace {

void uniformMatrix(GLuint p, const char* name, const glm::mat4& m) {
  glProgramUniformMatrix4fv(p, glGetUniformLocation(p, name), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace

ABufferBuild::ABufferBuild() {
  const auto loader = shader::directoryLoader(shader::defaultShaderDir());
  const auto vertex = shader::assemble("fusion/mesh.vert.glsl", {}, loader);
  meshProgram_ = shader::compileGraphics(
      vertex, shader::assemble("abuffer/build.frag.glsl", {}, loader), "abuffer/build");
  proxyProgram_ = shader::compileGraphics(
      vertex, shader::assemble("abuffer/build.frag.glsl", {{"PROXY", "1"}}, loader),
      "abuffer/build-proxy");
  meshVao_ = gl::createVertexArray("A-buffer meshes");
  proxyVao_ = gl::createVertexArray("A-buffer volume proxies");
  framebuffer_ = gl::createFramebuffer("A-buffer build (no attachments)");
}

void ABufferBuild::uploadMeshes(const HybridJob& job) {
  std::vector<const Mesh*> meshes;
  std::vector<std::size_t> triangles;
  for (const TranslucentMesh& m : job.meshes) {
    meshes.push_back(m.mesh);
    triangles.push_back(m.mesh->triangles.size());
  }
  if (meshVertices_ && meshes == uploaded_ && triangles == uploadedTriangles_) return;
  std::vector<glm::vec3> data;
  draws_.clear();
  for (const TranslucentMesh& tm : job.meshes) {
    const int first = int(data.size() / 2);
    draws_.push_back({first, appendFlatTriangles(*tm.mesh, tm.name, data)});
  }
  meshVertices_ = gl::Buffer();
  if (!data.empty()) {
    meshVertices_ = gl::Buffer::create(
        data.size() * sizeof(glm::vec3), data.data(), 0,
        "A-buffer mesh vertices (" + std::to_string(data.size() / 6) + " triangles)");
    bindFlatTriangleLayout(meshVao_, meshVertices_);
  }
  uploaded_ = meshes;
  uploadedTriangles_ = triangles;
}

std::pair<double, double> ABufferBuild::depthRange(const HybridJob& job) {
  const Camera& cam = job.fused.camera;
  const glm::dvec3 forward = cameraBasis(cam).forward;
  ViewDepthRange depth;
  for (const TranslucentMesh& m : job.meshes)
    for (const glm::vec3& p : m.mesh->positions) depth.add(cam, forward, glm::dvec3(p));
  for (const FusedVolume& v : job.fused.volumes)
    for (const glm::dvec3& c : fullBox(*v.volume).corners()) depth.add(cam, forward, c);
  return depth.planes(cam);
}

void ABufferBuild::draw(const HybridJob& job, const std::vector<ProxyBox>& proxies,
                        FragmentPool& pool) {
  const int w = job.fused.settings.width, h = job.fused.settings.height;
  if (w != width_ || h != height_) {
    glNamedFramebufferParameteri(framebuffer_.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, w);
    glNamedFramebufferParameteri(framebuffer_.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, h);
    if (glCheckNamedFramebufferStatus(framebuffer_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("the A-buffer's attachment-less framebuffer is incomplete on this GL");
    width_ = w;
    height_ = h;
  }
  uploadMeshes(job);
  const auto [near, far] = depthRange(job);
  const glm::mat4 vp(meshViewProjection(job.fused.camera, w, h, near, far));

  pool.bind();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glViewport(0, 0, w, h);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // two-sided: every crossing is a fragment
  glDisable(GL_BLEND);

  const GLuint mp = meshProgram_.id();
  uniformMatrix(mp, "viewProjection", vp);
  glProgramUniform2f(mp, glGetUniformLocation(mp, "meshShading"),
                     float(job.fused.meshShading.ambient), float(job.fused.meshShading.diffuse));
  glUseProgram(mp);
  glBindVertexArray(meshVao_.id());
  for (std::size_t i = 0; i < job.meshes.size(); ++i) {
    const glm::vec4 c(job.meshes[i].colour);
    glProgramUniform4f(mp, glGetUniformLocation(mp, "meshColour"), c.r, c.g, c.b, c.a);
    glProgramUniform1ui(mp, glGetUniformLocation(mp, "object"), GLuint(i));
    if (draws_[i].second > 0) glDrawArrays(GL_TRIANGLES, draws_[i].first, draws_[i].second);
  }

  if (!job.fused.volumes.empty()) {
    std::vector<glm::vec3> data;
    std::vector<int> drawn;  // volumes with a proxy
    for (int i = 0; i < int(job.fused.volumes.size()); ++i) {
      const ProxyBox& proxy = proxies.at(std::size_t(i));
      if (proxy.empty()) continue;  // its function shows nothing: no fragment at all
      drawn.push_back(i);
      const auto c = fusion::OrientedBox{job.fused.volumes[std::size_t(i)].volume->voxelToWorld,
                                         proxy.lo, proxy.hi}
                         .corners();
      // Two triangles per face; the winding does not matter (no culling, the entry or exit
      // is decided from the ray's analytic crossings).
      static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
      for (const auto& f : kFaces) {
        const glm::vec3 a(c[std::size_t(f[0])]), b(c[std::size_t(f[1])]), cc(c[std::size_t(f[2])]),
            d(c[std::size_t(f[3])]);
        appendFlatTriangle(data, a, b, cc);
        appendFlatTriangle(data, a, cc, d);
      }
    }
    gl::writeBuffer(proxyVertices_, data.data(), data.size() * sizeof(glm::vec3),
                    "A-buffer proxy boxes");
    bindFlatTriangleLayout(proxyVao_, proxyVertices_);
    const GLuint pp = proxyProgram_.id();
    uniformMatrix(pp, "viewProjection", vp);
    glUseProgram(pp);
    glBindVertexArray(proxyVao_.id());
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      const int i = drawn[k];
      const Volume& v = *job.fused.volumes[std::size_t(i)].volume;
      const ProxyBox& proxy = proxies[std::size_t(i)];
      uniformMatrix(pp, "proxyWorldToIndex", glm::mat4(glm::inverse(v.voxelToWorld)));
      glProgramUniform3f(pp, glGetUniformLocation(pp, "proxyLo"), float(proxy.lo.x),
                         float(proxy.lo.y), float(proxy.lo.z));
      glProgramUniform3f(pp, glGetUniformLocation(pp, "proxyHi"), float(proxy.hi.x),
                         float(proxy.hi.y), float(proxy.hi.z));
      glProgramUniform1ui(pp, glGetUniformLocation(pp, "object"), job.proxyObject(i));
      glDrawArrays(GL_TRIANGLES, GLint(k * 36), 36);
    }
  }
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                  GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  gl::checkError("building the A-buffer");
}

}  // namespace easel
