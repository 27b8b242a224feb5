#include "fusion/abuffer/pixel_buckets.h"

#include <glm/vec4.hpp>

#include "data/error.h"
#include "fusion/abuffer/resolve_shader_key.h"
#include "renderer/shader/compile.h"

namespace easel {

namespace {

struct alignas(16) BucketParams {
  glm::ivec4 sizes[kMaxBuckets / 4];
  glm::ivec4 config;  // bucket count, peel bucket or -1, list stride, mesh count
};
static_assert(sizeof(BucketParams) == (kMaxBuckets / 4 + 1) * 16, "std140 BucketParams");

}  // namespace

PixelBuckets::PixelBuckets() {
  const std::string group = std::to_string(kResolveGroup);
  classify_ = shader::buildCompute("abuffer/classify.comp.glsl");
  args_ = shader::buildCompute("abuffer/dispatch_args.comp.glsl", {{"ABUFFER_GROUP", group}});
  params_ = gl::Buffer::create(sizeof(BucketParams), nullptr, GL_DYNAMIC_STORAGE_BIT,
                               "A-buffer bucket parameters");
  populations_ = gl::Buffer::create((2 * kMaxBuckets + 1) * 4, nullptr, GL_DYNAMIC_STORAGE_BIT,
                                    "A-buffer bucket populations");
  dispatches_ = gl::Buffer::create(kMaxBuckets * 12, nullptr, GL_DYNAMIC_STORAGE_BIT,
                                   "A-buffer bucket dispatches");
}

void PixelBuckets::classify(const std::vector<BucketSpec>& plan, int width, int height,
                            int meshCount) {
  if (plan.empty() || int(plan.size()) > kMaxBuckets)
    throw Error("the A-buffer resolves with 1.." + std::to_string(kMaxBuckets) + " buckets, got " +
                std::to_string(plan.size()));
  buckets_ = int(plan.size());
  const std::size_t stride = std::size_t(width) * std::size_t(height);
  BucketParams p{};
  int peel = -1;
  for (int b = 0; b < buckets_; ++b) {
    p.sizes[b / 4][b % 4] = plan[std::size_t(b)].arraySize;
    if (plan[std::size_t(b)].peel) peel = b;
  }
  p.config = glm::ivec4(buckets_, peel, int(stride), meshCount);
  glNamedBufferSubData(params_.id(), 0, sizeof p, &p);
  gl::writeBuffer(pixels_, nullptr, stride * plan.size() * 4, "A-buffer bucket pixel lists");
  const std::uint32_t zero = 0;
  glClearNamedBufferData(populations_.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  glClearNamedBufferData(dispatches_.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  bind();
  glUseProgram(classify_.id());
  glDispatchCompute(GLuint((width + 7) / 8), GLuint((height + 7) / 8), 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  glUseProgram(args_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 14, dispatches_.id());
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT |
                  GL_BUFFER_UPDATE_BARRIER_BIT);
  gl::checkError("sorting pixels into A-buffer buckets");
}

void PixelBuckets::bind() const {
  glBindBufferBase(GL_UNIFORM_BUFFER, 1, params_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 11, populations_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 12, pixels_.id());
}

std::vector<std::uint32_t> PixelBuckets::populations() const {
  std::vector<std::uint32_t> p(static_cast<std::size_t>(buckets_));
  glGetNamedBufferSubData(populations_.id(), 0, GLsizeiptr(p.size() * 4), p.data());
  return p;
}

std::vector<std::uint32_t> PixelBuckets::deepest() const {
  std::vector<std::uint32_t> d(static_cast<std::size_t>(buckets_));
  glGetNamedBufferSubData(populations_.id(), kMaxBuckets * 4, GLsizeiptr(d.size() * 4), d.data());
  return d;
}

std::uint32_t PixelBuckets::cutPixels() const {
  std::uint32_t n = 0;
  glGetNamedBufferSubData(populations_.id(), 2 * kMaxBuckets * 4, 4, &n);
  return n;
}

std::vector<std::uint32_t> PixelBuckets::dispatchGroups() const {
  std::vector<std::uint32_t> d(std::size_t(buckets_) * 3);
  glGetNamedBufferSubData(dispatches_.id(), 0, GLsizeiptr(d.size() * 4), d.data());
  std::vector<std::uint32_t> groups;
  for (int b = 0; b < buckets_; ++b) groups.push_back(d[std::size_t(b) * 3]);
  return groups;
}

void PixelBuckets::dispatch(int b) const {
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, dispatches_.id());
  glDispatchComputeIndirect(GLintptr(b) * 12);
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
}

}  // namespace easel
