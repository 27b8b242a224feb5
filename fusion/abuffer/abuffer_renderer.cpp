#include "fusion/abuffer/abuffer_renderer.h"

#include <algorithm>
#include <chrono>

#include "data/error.h"
#include "fusion/abuffer/depth_complexity.h"
#include "fusion/render/fused_params.h"
#include "renderer/gl/context.h"
#include "renderer/raycast/clip_params.h"

namespace easel {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

ABufferRenderer::ABufferRenderer() {
  if (!gl::currentContext()) throw Error("the A-buffer renderer needs a current GL context");
  build_ = std::make_unique<ABufferBuild>();
  buckets_ = std::make_unique<PixelBuckets>();
  params_ = gl::Buffer::create(sizeof(FusedParams), nullptr, GL_DYNAMIC_STORAGE_BIT,
                               "A-buffer frame parameters (uniform block)");
}

ABufferRenderer::~ABufferRenderer() = default;

Image ABufferRenderer::render(const HybridJob& job, const ABufferOptions& options,
                              ABufferStats* stats) {
  job.checkSupported();
  const std::vector<BucketSpec> plan = bucketPlan(options);
  const RenderSettings& s = job.fused.settings;
  if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
    throw Error("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                " is outside 1..16384");
  const int n = int(job.fused.volumes.size());
  requireComputeTextureUnits(n + 1, "hybrid frame", "one per volume, the TF tables");
  if (!pool_ || poolCapBytes_ != options.maxPoolBytes) {
    pool_ = std::make_unique<FragmentPool>(options.maxPoolBytes);
    poolCapBytes_ = options.maxPoolBytes;
  }

  ABufferStats st;
  st.method = options.method;
  const auto t0 = Clock::now();

  // Volumes and the frame parameters (the build's proxies read the camera rays too).
  volumes_.sync(job.fused.volumes);
  const double dt = n > 0 ? job.fused.worldStep() : 1.0;
  // Each volume's proxy: the bricks its table can show (the same boxes as the reference's).
  std::vector<ProxyBox> proxies;
  std::vector<glm::vec4> proxyRecords;
  if (n > 0) {
    std::vector<TfLut> tables;
    for (int i = 0; i < n; ++i) tables.push_back(job.fused.classificationTable(i));
    volumes_.write(job.fused.volumes, tables, dt);
    for (int i = 0; i < n; ++i) {
      const auto& extent =
          volumes_.visibleExtent(job.fused.volumes[std::size_t(i)], tables[std::size_t(i)]);
      proxies.push_back(extent ? ProxyBox{extent->lo, extent->hi} : ProxyBox{});
      proxyRecords.push_back(glm::vec4(glm::vec3(proxies.back().lo), 0.0f));
      proxyRecords.push_back(glm::vec4(glm::vec3(proxies.back().hi), 0.0f));
    }
  }
  gl::writeBuffer(proxyBoxes_, proxyRecords.data(), proxyRecords.size() * sizeof(glm::vec4),
                  "A-buffer proxy boxes (index space)");
  FusedParams p{};
  setCameraRays(p, job.fused.camera, s.width, s.height);
  p.background = glm::vec4(s.background);
  p.march = glm::vec4(float(dt), float(s.earlyTermination), 0.0f,
                      job.fused.camera.orthographic ? 1.0f : 0.0f);
  const ShadingParams& sp = job.fused.shadingParams;
  p.shadingCoeffs = glm::vec4(sp.ambient, sp.diffuse, sp.specular, sp.shininess);
  p.imageSize = glm::ivec4(s.width, s.height, 0, n);
  setClipParams(s.clipping, p);
  glNamedBufferSubData(params_.id(), 0, sizeof p, &p);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, params_.id());

  // Build; an overflowing frame grows the pool (geometrically, to its cap) and is rebuilt.
  const std::size_t pixels = std::size_t(s.width) * std::size_t(s.height);
  pool_->reserve(options.initialPoolFragments > 0 ? options.initialPoolFragments
                                                  : std::max<std::size_t>(4 * pixels, 1024));
  for (;;) {
    pool_->begin(s.width, s.height);
    build_->draw(job, proxies, *pool_);
    const std::size_t produced = pool_->allocated();
    st.fragments = produced;
    if (produced <= pool_->capacity()) break;
    pool_->reserve(produced);
    ++st.poolGrowths;
  }
  st.poolCapacity = pool_->capacity();
  glFinish();
  const auto t1 = Clock::now();
  st.buildMilliseconds = std::chrono::duration<double, std::milli>(t1 - t0).count();

  buckets_->classify(plan, s.width, s.height, int(job.meshes.size()));
  const std::vector<std::uint32_t> populations = buckets_->populations();
  const std::vector<std::uint32_t> groups = buckets_->dispatchGroups();
  const std::vector<std::uint32_t> deepest = buckets_->deepest();
  st.classifyMilliseconds = msSince(t1);

  const auto t2 = Clock::now();
  output_.bind(s.width, s.height);
  output_.clear(glm::vec4(s.background));
  gl::writeBuffer(pixelStats_, nullptr, pixels * 16, "A-buffer pixel statistics");
  const std::uint32_t zero = 0;
  glClearNamedBufferData(pixelStats_.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  pool_->bind();
  buckets_->bind();
  volumes_.bind(job.fused.volumes);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, params_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 13, pixelStats_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 16, proxyBoxes_.id());
  for (int b = 0; b < int(plan.size()); ++b) {
    if (populations[std::size_t(b)] == 0) continue;  // the DCH has no pixel for this size
    ResolveShaderKey key;
    key.arraySize = plan[std::size_t(b)].arraySize;
    key.peel = plan[std::size_t(b)].peel;
    key.volumes = n;
    key.kernel = s.kernel;
    key.shading = s.shading;
    key.opacityPerSample = s.opacityCorrection == OpacityCorrection::PerSample;
    key.clip = ClipKey::of(s.clipping);
    const gl::Program& prog = programs_.get(key);
    glUseProgram(prog.id());
    const GLuint id = prog.id();
    glProgramUniform1i(id, glGetUniformLocation(id, "bucket"), b);
    if (!key.peel) {
      buckets_->dispatch(b);
    } else {
      // One dispatch per pass; the deepest pixel of the bucket needs ceil(N / M) of them.
      gl::writeBuffer(peelStates_, nullptr, std::size_t(populations[std::size_t(b)]) * 64,
                      "A-buffer peeling state");
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 15, peelStates_.id());
      const std::uint32_t m = std::uint32_t(key.arraySize);
      const int passes = int((deepest[std::size_t(b)] + m - 1) / m);
      for (int pass = 0; pass < passes; ++pass) {
        glProgramUniform1i(id, glGetUniformLocation(id, "pass"), pass);
        glProgramUniform1i(id, glGetUniformLocation(id, "lastPass"), pass + 1 == passes);
        buckets_->dispatch(b);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
      }
    }
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    st.buckets.push_back(
        {plan[std::size_t(b)], populations[std::size_t(b)], groups[std::size_t(b)], key.name()});
  }
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  glFinish();
  st.resolveMilliseconds = msSince(t2);
  if (const std::uint32_t cut = buckets_->cutPixels(); cut > 0)
    throw LimitError(std::to_string(cut) + " pixels of this frame could not be resolved: their " +
                     "fragment lists (up to " +
                     std::to_string(*std::max_element(deepest.begin(), deepest.end())) +
                     " fragments) need more loop iterations than this GL implementation runs " +
                     "in one shader invocation (llvmpipe: 65,535); use ppDP with a larger "
                     "peeling array, a smaller image or fewer meshes");
  Image img = output_.readBack();
  st.samples = output_.samples();
  gl::checkError("resolving the A-buffer");

  if (stats) {
    st.depthComplexity = pool_->readCounts();
    st.dch = depthComplexityHistogram(DepthComplexity{s.width, s.height, st.depthComplexity});
    st.pixelStats.resize(pixels);
    glGetNamedBufferSubData(pixelStats_.id(), 0, GLsizeiptr(pixels * 16), st.pixelStats.data());
    for (std::size_t i = 0; i < pixels; ++i) {
      const std::uint32_t c = st.depthComplexity[i];
      if (c == 0) {
        st.pixelStats[i].y = kOrderHashSeed;  // no fragment resolved, as the reference says
        continue;
      }
      st.dropped += droppedInBucket(plan[std::size_t(bucketOf(plan, c))], c);
      st.maxPasses = std::max(st.maxPasses, st.pixelStats[i].z);
    }
    *stats = std::move(st);
  }
  return img;
}

}  // namespace easel
