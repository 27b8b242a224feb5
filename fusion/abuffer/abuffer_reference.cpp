#include "fusion/abuffer/abuffer_reference.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "classify/parallel_for.h"
#include "data/error.h"
#include "fusion/render/fused_sample.h"

namespace easel {

namespace {

void checkOptions(const HybridReferenceOptions& o) {
  if (o.keepNearest < 0)
    throw Error("keepNearest " + std::to_string(o.keepNearest) +
                " must be 0 (keep every fragment) or positive");
}

// The first lattice index k >= 0 with k * dt >= t, exactly as the comparisons below see it, so
// that consecutive intervals [tPrev, tNext) partition the lattice: no sample is taken twice or
// lost when a fragment's t sits within rounding of a sample.
std::int64_t firstSampleAtOrAfter(double t, double dt) {
  if (!(t > 0.0)) return 0;
  std::int64_t k = std::int64_t(std::ceil(t / dt));
  while (double(k) * dt < t) ++k;
  while (k > 0 && double(k - 1) * dt >= t) --k;
  return k;
}

// The walk of hybrid_job.h over `fragments` (sorted by key), after truncation.
RayResult resolve(const HybridJob& job, const FusedSampling& prep,
                  const std::vector<ProxyBox>& proxies, const Ray& ray,
                  const std::vector<Fragment>& fragments, const HybridReferenceOptions& options,
                  HybridRayStats* stats) {
  RayResult r;
  r.depth = std::numeric_limits<double>::infinity();
  const double et = job.fused.settings.earlyTermination;
  glm::dvec3 colour(0.0);
  double alpha = 0.0;
  auto composite = [&](const glm::dvec3& rgb, double a, double t) {
    colour += (1.0 - alpha) * a * rgb;
    alpha += (1.0 - alpha) * a;
    if (alpha >= 0.5 && !std::isfinite(r.depth)) r.depth = t;
  };

  // The volumes' spans on this ray; a ray that starts inside a box starts with it active.
  const std::size_t nv = prep.volumes.size();
  std::vector<BoxSpan> spans(nv);
  std::uint32_t active = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    spans[v] = indexBoxSpan(prep.volumes[v].worldToIndex, proxies[v], ray);
    if (spans[v].hit() && spans[v].t0 < 0.0 && spans[v].t1 >= 0.0) active |= 1u << v;
  }

  // The cut keeps [keep.t0, keep.t1] of every interval's samples; meshes are not cut.
  const ClipInterval keep =
      clipInterval(job.fused.settings.clipping, ray.origin, ray.dir, 0.0,
                   std::numeric_limits<double>::infinity());
  // Samples k * dt from tFrom on while below tTo (or up to it, inclusive); true once the walk
  // terminates early.
  auto sample = [&](double tFrom, double tTo, bool inclusive) {
    if (!active) return false;
    const double dt = prep.dt;
    for (std::int64_t k = firstSampleAtOrAfter(std::max(tFrom, keep.t0), dt);; ++k) {
      const double t = double(k) * dt;
      if (inclusive ? !(t <= tTo) : !(t < tTo)) break;
      if (t > keep.t1) break;
      ++r.samples;
      FusedSample s;
      if (!mixVolumesAt(job.fused, prep, ray.origin + ray.dir * t, ray.dir, active, &s)) continue;
      composite(s.rgb, s.alpha, t);
      if (alpha >= et) return true;
    }
    return false;
  };

  std::size_t n = fragments.size();
  if (options.keepNearest > 0) n = std::min(n, std::size_t(options.keepNearest));
  std::uint32_t resolved = 0, hash = kOrderHashSeed;
  bool stopped = alpha >= et;
  double tPrev = 0.0;
  for (std::size_t i = 0; i < n && !stopped; ++i) {
    const Fragment& f = fragments[i];
    // Fragments tied in key.t may come with exact t out of order: intervals never go back.
    const double tNext = std::max(tPrev, f.t);
    if (sample(tPrev, tNext, false)) {
      stopped = true;
      break;
    }
    tPrev = tNext;
    if (!job.isProxy(f.key.object)) {
      composite(glm::dvec3(f.rgba), f.rgba.a, f.t);
    } else {
      const std::uint32_t bit = 1u << (f.key.object - std::uint32_t(job.meshes.size()));
      if (f.key.primitive == kProxyEntry)
        active |= bit;
      else
        active &= ~bit;
    }
    ++resolved;
    hash = orderHashStep(hash, f.key);
    stopped = alpha >= et;
  }
  if (!stopped && active) {
    // Volumes whose exit was dropped: to the end of their boxes.
    double tEnd = tPrev;
    for (std::size_t v = 0; v < nv; ++v)
      if (active >> v & 1u) tEnd = std::max(tEnd, spans[v].t1);
    sample(tPrev, tEnd, true);
  }
  r.rgba = glm::dvec4(colour, alpha);
  if (stats) {
    stats->fragments = std::uint32_t(fragments.size());
    stats->dropped = std::uint32_t(fragments.size() - n);
    stats->resolved = resolved;
    stats->orderHash = hash;
  }
  return r;
}

}  // namespace

RayResult traceHybridReferenceRay(const HybridJob& job, const Ray& worldRay,
                                  const HybridReferenceOptions& options, HybridRayStats* stats) {
  checkOptions(options);
  job.checkSupported();
  const std::vector<ProxyBox> proxies = proxyBoxes(job.fused);
  const std::vector<Fragment> fragments = collectFragments(job, worldRay, proxies);
  return resolve(job, prepareFusedSampling(job.fused), proxies, worldRay, fragments, options,
                 stats);
}

Image renderHybridReference(const HybridJob& job, HybridReferenceStats* stats, int threads,
                            const HybridReferenceOptions& options) {
  checkOptions(options);
  const FragmentCollector collector(job, threads);  // validates
  const FusedSampling prep = prepareFusedSampling(job.fused);
  const int w = collector.width(), h = collector.height();
  const std::size_t pixels = std::size_t(w) * std::size_t(h);
  Image img(w, h);
  img.depth.assign(pixels, std::numeric_limits<float>::infinity());
  std::vector<std::uint32_t> complexity(pixels), resolved(pixels), hashes(pixels);
  std::vector<std::uint32_t> dropped(pixels);
  const glm::dvec4 bg = job.fused.settings.background;
  std::atomic<std::uint64_t> samples{0};
  parallelFor(h, threads, [&](int y) {
    std::vector<Fragment> fragments;
    std::uint64_t local = 0;
    for (int x = 0; x < w; ++x) {
      const Ray ray = collector.collect(x, y, fragments);
      HybridRayStats rs;
      const RayResult r = resolve(job, prep, collector.proxies(), ray, fragments, options, &rs);
      const double a = r.rgba.a;
      img.at(x, y) =
          glm::vec4(glm::dvec3(r.rgba) + (1.0 - a) * glm::dvec3(bg), a + (1.0 - a) * bg.a);
      const std::size_t p = std::size_t(y) * std::size_t(w) + std::size_t(x);
      img.depth[p] = float(r.depth);
      complexity[p] = rs.fragments;
      dropped[p] = rs.dropped;
      resolved[p] = rs.resolved;
      hashes[p] = rs.orderHash;
      local += r.samples;
    }
    samples += local;
  });
  if (stats) {
    stats->base.samples = samples;
    stats->depthComplexity = {w, h, std::move(complexity)};
    stats->dch = depthComplexityHistogram(stats->depthComplexity);
    stats->totalFragments = 0;
    stats->droppedFragments = 0;
    for (std::uint32_t c : stats->depthComplexity.count) stats->totalFragments += c;
    for (std::uint32_t d : dropped) stats->droppedFragments += d;
    stats->resolved = std::move(resolved);
    stats->orderHash = std::move(hashes);
  }
  return img;
}

}  // namespace easel
