#pragma once
// One frame of a hybrid scene: volumes (the fused model of fusion/render/fused_job.h, possibly
// none) and translucent meshes, resolved through an A-buffer (fusion/abuffer). Shared by the GPU
// A-buffer (static, ppAO, ppDP), its CPU reference and the benchmarks.
//
// Image model (docs/abuffer.md):
//  - every ray crosses an ordered list of fragments: one per mesh triangle it hits (two-sided,
//    t >= 0) and, for every volume's proxy box it meets (the part of the volume's box its TF can
//    show: fusion/abuffer/proxy_boxes.h), an entry fragment where it enters (only when that
//    lies ahead, t0 >= 0) and an exit fragment where it leaves (t1 >= 0); t is the ray
//    parameter of data/camera.h, and a fragment's depth complexity counts all of them;
//  - fragments are ordered by FragmentKey: t rounded to float (what the GPU stores; fragments at
//    the same float depth are coplanar), then object, then primitive. The key is unique within
//    a pixel, so the order does not depend on the order fragments were produced in;
//  - walking the list front to back, the volumes active in each interval between consecutive
//    fragments (set at their entry, cleared at their exit; a ray that starts inside a box starts
//    with it active) are sampled at the lattice t = k * dt, tPrev <= t < tNext, by the fused
//    rule (each sample also tested against the volume's box, as the brute-force fused reference
//    does; tPrev starts at 0, and the bounds never decrease: fragments tied in key.t whose exact
//    t's are out of order leave an empty interval); a mesh fragment then composites its colour
//    shadeMesh(rgb, face normal, ray) with its opacity; front to back, premultiplied; the walk
//    stops once alpha >= earlyTermination;
//  - the scene's crop box and clip planes (settings.clipping, docs/clipping.md) keep the
//    volume samples in one interval of t per ray; fragments (meshes and proxies) are not cut;
//  - volumes still active after the last fragment (an exit dropped by a truncating method) are
//    sampled to the end of their boxes;
//  - depth: the first t (sample or fragment) at which alpha reaches 0.5.
#include <compare>
#include <cstdint>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "data/mesh.h"
#include "fusion/render/fused_job.h"

namespace easel {

struct TranslucentMesh {
  const Mesh* mesh = nullptr;
  glm::dvec4 colour{1.0, 1.0, 1.0, 0.5};  // rgb, opacity in [0, 1] (1: opaque)
  std::string name;                       // for messages, e.g. "meshes[0] (tracts.trx)"
};

// A fragment's identity and place in its pixel's list. object: the mesh index for mesh
// fragments, meshes.size() + v for volume v's proxy; primitive: the triangle index within the
// mesh, or kProxyEntry / kProxyExit.
struct FragmentKey {
  float t = 0.0f;
  std::uint32_t object = 0;
  std::uint32_t primitive = 0;
  auto operator<=>(const FragmentKey&) const = default;
};
inline constexpr std::uint32_t kProxyEntry = 0;
inline constexpr std::uint32_t kProxyExit = 1;

struct HybridJob {
  FusedJob fused;  // volumes (may be empty), camera, settings, shading;
                   // fused.meshes must be empty
  std::vector<TranslucentMesh> meshes;

  std::uint32_t proxyObject(int volume) const { return std::uint32_t(meshes.size() + volume); }
  bool isProxy(std::uint32_t object) const { return object >= meshes.size(); }

  // Throws easel::Error saying what to change, for: nothing to draw, more than kMaxFusedVolumes,
  // opaque meshes in fused.meshes, mesh colours or opacities outside [0, 1], meshes without
  // triangles or with vertex indices out of range, non-finite vertices, and the volume and
  // settings checks of FusedJob::checkVolumesAndSettings (no volume at all is fine here).
  void checkSupported() const;
};

// FNV-1a over the (object, primitive) pairs of the fragments a pixel resolved, in order: equal
// hashes mean the same fragments in the same order (the GPU resolve computes the same value).
inline std::uint32_t orderHashStep(std::uint32_t h, const FragmentKey& k) {
  for (std::uint32_t word : {k.object, k.primitive}) {
    h ^= word;
    h *= 16777619u;
  }
  return h;
}
inline constexpr std::uint32_t kOrderHashSeed = 2166136261u;

}  // namespace easel
