#include "renderer/reference/reference_raycaster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "data/error.h"
#include "tf/opacity_correction.h"
#include "renderer/reference/ray_box.h"
#include "renderer/reference/reconstruct.h"

namespace easel {

namespace {

double reconstruct(const Volume& v, Kernel kernel, const glm::dvec3& p) {
  switch (kernel) {
    case Kernel::Nearest: return sampleNearest(v, p);
    case Kernel::Trilinear: return sampleTrilinear(v, p);
    case Kernel::TricubicBSpline: return sampleBSpline64(v, p);
  }
  return 0.0;
}

struct Prepared {
  TfLut lut;                   // opacity already corrected when the job asks for Table
  bool perSample;
  glm::dmat4 worldToIndex;
  glm::dmat3 gradientToWorld;  // inverse transpose of the linear part: index gradient -> world
  double dt;
  double stepInUnits;          // dt / opacity unit distance
};

Prepared prepare(const RenderJob& job) {
  if (!job.volume) throw Error("render job has no volume");
  if (!(job.settings.step > 0.0)) throw Error("render step must be positive");
  Prepared p;
  p.worldToIndex = glm::inverse(job.volume->voxelToWorld);
  p.gradientToWorld = glm::transpose(glm::dmat3(p.worldToIndex));
  p.dt = job.worldStep();
  p.stepInUnits = job.stepInUnits();
  p.perSample = job.opacityPerSample();
  p.lut = job.classificationTable();
  return p;
}

RayResult trace(const RenderJob& job, const Prepared& prep, const Ray& ray) {
  const Volume& vol = *job.volume;
  const Kernel kernel = job.settings.kernel;
  const glm::dvec3 o(prep.worldToIndex * glm::dvec4(ray.origin, 1.0));
  const glm::dvec3 d(prep.worldToIndex * glm::dvec4(ray.dir, 0.0));
  RayResult r;
  r.depth = std::numeric_limits<double>::infinity();
  const RaySpan span = intersectIndexBox(o, d, vol.dims());
  if (!span.hit()) return r;

  const double ert = job.settings.earlyTermination;
  const std::int64_t k0 = std::int64_t(std::ceil(span.t0 / prep.dt));
  const std::int64_t k1 = std::int64_t(std::floor(span.t1 / prep.dt));
  glm::dvec3 colour(0.0);
  double alpha = 0.0;
  const ShadingParams& sp = job.shadingParams;
  for (std::int64_t k = k0; k <= k1; ++k) {
    const double t = double(k) * prep.dt;
    const glm::dvec3 p = o + d * t;
    ++r.samples;
    const double value = reconstruct(vol, kernel, p);
    if (!std::isfinite(value)) continue;  // kernel touched a NaN/Inf voxel: transparent
    const glm::dvec4 c = prep.lut.sample(value);
    const double a = prep.perSample ? correctedOpacity(c.a, prep.stepInUnits) : c.a;
    if (a <= 0.0) continue;
    glm::dvec3 rgb(c);
    if (job.settings.shading) {
      glm::dvec3 g;
      for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 e(0.0);
        e[axis] = 1.0;
        g[axis] = 0.5 * (reconstruct(vol, kernel, p + e) - reconstruct(vol, kernel, p - e));
      }
      const glm::dvec3 gw = prep.gradientToWorld * g;
      const double len = glm::length(gw);
      if (std::isfinite(len) && len > 1e-8) {
        const glm::dvec3 n = -gw / len;
        const double ndotl = std::abs(glm::dot(n, -ray.dir));  // headlight: L = H = -dir
        rgb = rgb * (sp.ambient + sp.diffuse * ndotl) +
              glm::dvec3(sp.specular * std::pow(ndotl, sp.shininess));
      }
    }
    colour += (1.0 - alpha) * a * rgb;
    alpha += (1.0 - alpha) * a;
    if (alpha >= 0.5 && !std::isfinite(r.depth)) r.depth = t;
    if (alpha >= ert) break;
  }
  r.rgba = glm::dvec4(colour, alpha);
  return r;
}

}  // namespace

RayResult traceReferenceRay(const RenderJob& job, const Ray& worldRay) {
  return trace(job, prepare(job), worldRay);
}

Image renderReference(const RenderJob& job, ReferenceStats* stats, int threads) {
  const Prepared prep = prepare(job);
  const int w = job.settings.width, h = job.settings.height;
  Image img(w, h);
  img.depth.assign(std::size_t(w) * h, std::numeric_limits<float>::infinity());
  const glm::dvec4 bg = job.settings.background;
  std::atomic<int> nextRow{0};
  std::atomic<std::uint64_t> samples{0};
  auto worker = [&] {
    std::uint64_t local = 0;
    for (int y = nextRow++; y < h; y = nextRow++) {
      for (int x = 0; x < w; ++x) {
        const RayResult r = trace(job, prep, cameraRay(job.camera, x, y, w, h));
        const double a = r.rgba.a;
        img.at(x, y) = glm::vec4(glm::dvec3(r.rgba) + (1.0 - a) * glm::dvec3(bg),
                                 a + (1.0 - a) * bg.a);
        img.depth[std::size_t(y) * w + x] = float(r.depth);
        local += r.samples;
      }
    }
    samples += local;
  };
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (stats) stats->samples = samples;
  return img;
}

}  // namespace easel
