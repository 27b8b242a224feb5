#include "renderer/reference/reference_raycaster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "data/error.h"
#include "classify/parallel_for.h"
#include "classify/vessel_shift.h"
#include "tf/condition_program.h"
#include "tf/opacity_correction.h"
#include "tf/preintegration.h"
#include "renderer/reference/ray_box.h"
#include "renderer/reference/ray_compositor.h"
#include "renderer/reference/reconstruct.h"
#include "renderer/reference/feature_opacity.h"
#include "renderer/reference/sample_shading.h"

namespace easel {

namespace {

struct Prepared {
  TfLut lut;                   // opacity already corrected when the job asks for Table
  TfLut2D lut2D;               // 2D functions evaluated through a table
  PreIntegrationTable segments;  // pre-integrated classification
  bool analytic = false;
  bool table2D = false;
  bool perSample = false;      // correct each sample's opacity (else the table is corrected)
  bool usesGradient = false;   // 2D over gradient magnitude
  bool twoChannels = false;    // 2D over two channels: y is channel 1's value
  ConditionProgram conditions;  // empty when the function has none
  ConditionTables groups;       // conditioned functions evaluated through tables
  std::optional<BoundaryAwareReference> boundary;  // boundary-aware reconstruction
  std::optional<ShiftTables> shift;  // vessel shifts
  glm::dmat4 volumeToField{1.0};     // vessel shifts: volume index -> field index
  glm::dmat4 volumeToDistance{1.0};  // regions of interest: volume index -> distance index
  glm::dmat4 worldToIndex;
  glm::dmat3 gradientToWorld;  // inverse transpose of the linear part: index gradient -> world
  double dt;
  double stepInUnits;          // dt / opacity unit distance
};

Prepared prepare(const RenderJob& job) {
  if (!job.volume) throw Error("render job has no volume");
  if (!(job.settings.step > 0.0)) throw Error("render step must be positive");
  job.checkSupported();
  const RenderSettings& s = job.settings;
  Prepared p;
  p.worldToIndex = glm::inverse(job.volume->voxelToWorld);
  p.gradientToWorld = glm::transpose(glm::dmat3(p.worldToIndex));
  p.dt = job.worldStep();
  p.stepInUnits = job.stepInUnits();
  p.analytic = job.analyticEvaluation();
  if (job.conditioned()) p.conditions = ConditionProgram::compile(job.tf.conditions);
  if (job.groupTables()) p.groups = job.conditionTables(p.conditions);
  p.table2D = !p.analytic && job.tf.is2D();
  p.usesGradient = job.tf.axes() == WidgetAxes::ValueGradient;
  p.twoChannels = job.tf.axes() == WidgetAxes::TwoChannels;
  // Analytic evaluation has no table to hold corrected opacities (as in shader_key.cpp).
  // Conditions de-emphasise after the lookup: the correction has to follow them.
  p.perSample = job.correctsPerSample();
  if (job.boundaryAware())
    p.boundary.emplace(*job.volume, *job.boundary, job.settings.boundaryAware);
  if (job.shifted()) {
    p.shift = job.shiftTables();
    p.volumeToField = job.vesselShift.volumeToField(*job.volume);
  }
  if (job.roiDeEmphasis()) p.volumeToDistance = job.roi.volumeToDistance(*job.volume);
  if (p.table2D) p.lut2D = job.classificationTable2D();
  else if (!p.analytic && !job.groupTables() && !p.shift) p.lut = job.classificationTable();
  if (s.classification == Classification::PreIntegrated) {
    p.perSample = false;
    p.segments = job.preIntegrationTable();
  }
  return p;
}

glm::dvec4 classify(const RenderJob& job, const Prepared& prep, double value, double y) {
  if (prep.analytic) return job.tf.evaluate(value, y);
  if (prep.table2D) return prep.lut2D.sample(value, y);
  return prep.lut.sample(value);
}

// Post-classification at index position p: spatial conditions read the NMD there, vessel
// shifts their field.
glm::dvec4 classifyAt(const RenderJob& job, const Prepared& prep, const glm::dvec3& p,
                      double value, double y) {
  if (prep.shift) {
    const VesselShiftJob& vs = job.vesselShift;
    const double shift =
        vs.strength * sampleTrilinear(*vs.field, glm::dvec3(prep.volumeToField * glm::dvec4(p, 1.0)));
    const glm::dvec3 colour = shiftColour(shift, vs.colourRange);
    return prep.shift->sample(value, value + shift, job.tf.combineRule(),
                              vs.colourByShift ? &colour : nullptr);
  }
  if (!prep.conditions.empty()) {
    double nmd[kMaxConditionMaterials], factors[kMaxConditionRules];
    job.nmd->sample(p, nmd);
    prep.conditions.factors(nmd, factors);
    if (job.groupTables())
      return prep.groups.sample(value, prep.conditions, factors, job.tf.combineRule());
    return evaluateConditioned(job.tf, prep.conditions, factors, value, y);
  }
  return classify(job, prep, value, y);
}

// Pre-classification (shaders/raycast/preclassify.glsl): the voxels around p classified, then
// interpolated opacity-weighted. Alpha -1 when a voxel is not finite.
glm::dvec4 preClassify(const RenderJob& job, const Prepared& prep, const glm::dvec3& p) {
  const Volume& vol = *job.volume;
  auto voxel = [&](int i, int j, int k) {
    const double v = vol.valueClamped(i, j, k);
    if (!std::isfinite(v)) return glm::dvec4(0.0, 0.0, 0.0, -1.0);
    const glm::dvec4 c = classify(job, prep, v, 0.0);
    return glm::dvec4(glm::dvec3(c) * c.a, c.a);
  };
  glm::dvec4 c(0.0);
  if (job.settings.kernel == Kernel::Nearest) {
    const glm::dvec3 r = glm::floor(p + 0.5);
    c = voxel(int(r.x), int(r.y), int(r.z));
  } else {
    const glm::dvec3 b = glm::floor(p), f = p - b;
    for (int n = 0; n < 8; ++n) {
      const int ox = n & 1, oy = (n >> 1) & 1, oz = (n >> 2) & 1;
      const glm::dvec4 v = voxel(int(b.x) + ox, int(b.y) + oy, int(b.z) + oz);
      if (v.a < 0.0) return v;
      c += v * ((ox ? f.x : 1 - f.x) * (oy ? f.y : 1 - f.y) * (oz ? f.z : 1 - f.z));
    }
  }
  if (c.a < 0.0) return c;
  return glm::dvec4(c.a > 0.0 ? glm::dvec3(c) / c.a : glm::dvec3(0.0), c.a);
}

// Boundary-aware reconstruction: each feature's contribution, shaded by its own signal's
// gradient, combined by the function's rule. Alpha -1 when the footprint is not finite.
glm::dvec4 boundaryAwareSample(const RenderJob& job, const Prepared& prep, const glm::dvec3& p,
                               const glm::dvec3& rayDir) {
  thread_local std::vector<FeatureContribution> contributions;
  if (!prep.boundary->sample(p, &contributions)) return glm::dvec4(0.0, 0.0, 0.0, -1.0);
  ColourMixer mixer(job.tf.combineRule());
  for (const FeatureContribution& c : contributions)
    mixer.add(job.settings.shading ? shadeHeadlight(c.rgb, prep.gradientToWorld * c.gradient,
                                                    rayDir, job.shadingParams)
                                   : c.rgb,
              c.alpha);
  return mixer.result();
}

// Regions of interest: the sample de-emphasised by its distance to them (after conditions,
// before opacity correction, as shaders/classify/roi.glsl).
glm::dvec4 roiDeEmphasised(const RenderJob& job, const Prepared& prep, const glm::dvec3& p,
                           glm::dvec4 c) {
  if (!job.roiDeEmphasis() || !(c.a > 0.0)) return c;
  const double d = sampleTrilinear(*job.roi.distance,
                                   glm::dvec3(prep.volumeToDistance * glm::dvec4(p, 1.0)));
  glm::dvec3 rgb(c);
  double a = c.a;
  job.roi.deEmphasis.apply(d, rgb, a);
  return glm::dvec4(rgb, a);
}

RayResult trace(const RenderJob& job, const Prepared& prep, const Ray& ray,
                const SampleObserver* observer = nullptr) {
  const Volume& vol = *job.volume;
  const Kernel kernel = job.settings.kernel;
  const Classification mode = job.settings.classification;
  const glm::dvec3 o(prep.worldToIndex * glm::dvec4(ray.origin, 1.0));
  const glm::dvec3 d(prep.worldToIndex * glm::dvec4(ray.dir, 0.0));
  RayResult r;
  r.depth = std::numeric_limits<double>::infinity();
  RaySpan span = intersectIndexBox(o, d, vol.dims());
  if (job.settings.clipping.active() && span.hit()) {
    // World and index t agree (the map is affine), so the world-space cut narrows the span.
    const ClipInterval c =
        clipInterval(job.settings.clipping, ray.origin, ray.dir, span.t0, span.t1);
    span = {c.t0, c.t1};
  }
  if (!span.hit()) return r;

  const SampleLattice lattice = sampleLattice(span, prep.dt);
  RayCompositor compositor(job.settings.earlyTermination);
  double front = 0.0;
  bool haveFront = false;  // pre-integration: a segment ends at each sample after the first
  const ShadingParams& sp = job.shadingParams;
  const bool needGradient = job.settings.shading || prep.usesGradient;
  for (std::int64_t k = lattice.first; k <= lattice.last; ++k) {
    const double t = double(k) * prep.dt;
    const glm::dvec3 p = o + d * t;
    ++r.samples;
    glm::dvec4 c;
    glm::dvec3 gw(0.0);
    if (prep.boundary) {
      c = boundaryAwareSample(job, prep, p, ray.dir);
      if (c.a < 0.0) continue;  // the footprint touched a NaN/Inf voxel: transparent
    } else if (mode == Classification::Pre) {
      c = preClassify(job, prep, p);
      if (c.a < 0.0) continue;  // the kernel touched a NaN/Inf voxel: transparent
      if (job.settings.shading) gw = gradientWorld(vol, kernel, prep.gradientToWorld, p);
    } else {
      const double value = reconstructValue(vol, kernel, p);
      const double second = prep.twoChannels ? reconstructValue(vol, kernel, p, 1) : 0.0;
      if (!std::isfinite(value) || !std::isfinite(second)) {  // kernel touched a NaN/Inf voxel
        haveFront = false;
        continue;
      }
      if (needGradient) gw = gradientWorld(vol, kernel, prep.gradientToWorld, p);
      if (mode == Classification::PreIntegrated) {
        if (!haveFront) {
          front = value;
          haveFront = true;
          continue;
        }
        const glm::dvec4 seg = prep.segments.sample(front, value);
        front = value;
        c = glm::dvec4(seg.a > 0.0 ? glm::dvec3(seg) / seg.a : glm::dvec3(0.0), seg.a);
      } else {
        c = classifyAt(job, prep, p, value, prep.usesGradient ? glm::length(gw) : second);
      }
    }
    c = roiDeEmphasised(job, prep, p, c);
    const double a = prep.perSample ? correctedOpacity(c.a, prep.stepInUnits) : c.a;
    if (a <= 0.0) continue;
    glm::dvec3 rgb(c);
    if (job.settings.shading && !prep.boundary) rgb = shadeHeadlight(rgb, gw, ray.dir, sp);
    const double added = compositor.add(rgb, a, t);
    if (observer) (*observer)(p, added);
    if (compositor.done()) break;
  }
  r.rgba = compositor.rgba();
  r.depth = compositor.depth();
  return r;
}

}  // namespace

std::vector<glm::dvec4> referenceSamples(const RenderJob& job,
                                         const std::vector<glm::dvec3>& indexPoints) {
  if (job.settings.shading)
    throw Error("referenceSamples compares unshaded samples: turn the job's shading off");
  const Prepared prep = prepare(job);
  std::vector<glm::dvec4> out;
  out.reserve(indexPoints.size());
  for (const glm::dvec3& p : indexPoints) {
    glm::dvec4 c;
    if (prep.boundary) {
      c = boundaryAwareSample(job, prep, p, glm::dvec3(0.0, 0.0, 1.0));
    } else if (job.settings.classification == Classification::Pre) {
      c = preClassify(job, prep, p);
    } else {
      const double value = reconstructValue(*job.volume, job.settings.kernel, p);
      const double second =
          prep.twoChannels ? reconstructValue(*job.volume, job.settings.kernel, p, 1) : 0.0;
      c = std::isfinite(value) && std::isfinite(second) ? classifyAt(job, prep, p, value, second)
                                                        : glm::dvec4(0.0, 0.0, 0.0, -1.0);
    }
    c = roiDeEmphasised(job, prep, p, c);
    if (c.a > 0.0 && prep.perSample) c.a = correctedOpacity(c.a, prep.stepInUnits);
    out.push_back(c);
  }
  return out;
}

RayResult traceReferenceRay(const RenderJob& job, const Ray& worldRay) {
  return trace(job, prepare(job), worldRay);
}

RayResult traceReferenceRay(const RenderJob& job, const Ray& worldRay,
                            const SampleObserver& observer) {
  return trace(job, prepare(job), worldRay, &observer);
}

Image renderRays(const Camera& camera, const RenderSettings& settings,
                 const std::function<RayResult(const Ray&)>& traceRay, ReferenceStats* stats,
                 int threads) {
  const int w = settings.width, h = settings.height;
  Image img(w, h);
  img.depth.assign(std::size_t(w) * h, std::numeric_limits<float>::infinity());
  const glm::dvec4 bg = settings.background;
  std::atomic<int> nextRow{0};
  std::atomic<std::uint64_t> samples{0};
  auto worker = [&] {
    std::uint64_t local = 0;
    for (int y = nextRow++; y < h; y = nextRow++) {
      for (int x = 0; x < w; ++x) {
        const RayResult r = traceRay(cameraRay(camera, x, y, w, h));
        const double a = r.rgba.a;
        img.at(x, y) = glm::vec4(glm::dvec3(r.rgba) + (1.0 - a) * glm::dvec3(bg),
                                 a + (1.0 - a) * bg.a);
        img.depth[std::size_t(y) * w + x] = float(r.depth);
        local += r.samples;
      }
    }
    samples += local;
  };
  threads = resolvedThreads(threads, h);
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (stats) stats->samples = samples;
  return img;
}

Image renderReference(const RenderJob& job, ReferenceStats* stats, int threads) {
  const Prepared prep = prepare(job);
  return renderRays(
      job.camera, job.settings, [&](const Ray& ray) { return trace(job, prep, ray); }, stats,
      threads);
}

}  // namespace easel
