// The front-to-back walk over a pixel's sorted fragments (fusion/abuffer/hybrid_job.h): the
// volumes active between two fragments are sampled on the lattice t = k dt, tPrev <= t < tNext;
// mesh fragments are composited; proxy fragments set or clear their volume. The state carries
// across ppDP passes (abuffer/resolve.comp.glsl PeelState).
struct Walk {
  vec3 colour;    // premultiplied
  float alpha;
  float depth;    // first t at which alpha reached 0.5
  float tPrev;    // where the current interval starts
  uint mask;      // active volumes
  uint samples;
  uint applied;   // fragments applied
  uint hash;      // FNV-1a over (object, primitive) of the applied fragments
  bool done;      // opaque enough: early termination
};

void compositeSample(inout Walk w, vec3 rgb, float a, float t) {
  w.colour += (1.0 - w.alpha) * a * rgb;
  w.alpha += (1.0 - w.alpha) * a;
  if (w.alpha >= 0.5 && isinf(w.depth)) w.depth = t;
  if (w.alpha >= P.march.y) w.done = true;
}

#if FUSION_VOLUMES > 0
// Each volume's proxy box in index space (fusion/abuffer/proxy_boxes.h); lo > hi: none.
struct ProxyBox {
  vec4 lo, hi;
};
layout(std430, binding = 16) readonly buffer ProxyBoxes { ProxyBox X[]; };

vec2 volumeSpan(int i, vec3 o, vec3 d) {
  vec3 oi = (V[i].worldToIndex * vec4(o, 1.0)).xyz;
  vec3 di = (V[i].worldToIndex * vec4(d, 0.0)).xyz;
  return intersectBox(oi, di, X[i].lo.xyz, X[i].hi.xyz);
}

// Samples k in [kFirst, kLast] of the active volumes.
void marchLattice(inout Walk w, float kFirst, float kLast, vec3 o, vec3 d) {
  float dt = P.march.x;
#ifdef EASEL_CLIP
  // The cut narrows every interval on the same lattice (common/clip.glsl); meshes are not cut.
  vec2 kept = clipInterval(o, d);
  kFirst = max(kFirst, ceil(kept.x / dt));
  kLast = min(kLast, floor(kept.y / dt));
#endif
  float k = kFirst;
  for (; k <= kLast && !w.done; k += 1.0) {
    float t = k * dt;
    ++w.samples;
    SampleMix m = sampleVolumes(w.mask, o + d * t, d);
    if (m.total > 0.0) compositeSample(w, m.weighted / m.total, m.alpha, t);
  }
  if (k <= kLast && !w.done) loopCut = true;
}
#endif

Walk startWalk(vec3 o, vec3 d) {
  Walk w = Walk(vec3(0.0), 0.0, 1.0 / 0.0, 0.0, 0u, 0u, 0u, 2166136261u, false);
#if FUSION_VOLUMES > 0
  // A ray that starts inside a box has no entry fragment for it (clipped at the eye).
  for (int i = 0; i < P.imageSize.w; ++i) {
    vec2 s = volumeSpan(i, o, d);
    if (s.x <= 0.0 && s.y >= 0.0) w.mask |= 1u << uint(i);
  }
#endif
  return w;
}

uint hashStep(uint h, uint word) { return (h ^ word) * 16777619u; }

void applyFragment(inout Walk w, uint node, vec3 o, vec3 d) {
  Fragment f = F[node];
#if FUSION_VOLUMES > 0
  if (w.mask != 0u) marchLattice(w, ceil(w.tPrev / P.march.x), ceil(f.t / P.march.x) - 1.0, o, d);
#endif
  if (w.done) return;
  w.tPrev = f.t;
  w.hash = hashStep(hashStep(w.hash, f.object), f.primitive);
  ++w.applied;
  uint meshes = uint(B.config.w);
  if (f.object < meshes) {
    if (f.rgba.a > 0.0) compositeSample(w, f.rgba.rgb, f.rgba.a, f.t);
  } else if (f.primitive == kProxyEntry) {
    w.mask |= 1u << (f.object - meshes);
  } else {
    w.mask &= ~(1u << (f.object - meshes));
  }
}

// Volumes still active after the last fragment (an exit a truncating bucket dropped) are
// sampled to the end of their boxes.
void finishWalk(inout Walk w, vec3 o, vec3 d) {
#if FUSION_VOLUMES > 0
  if (w.done || w.mask == 0u) return;
  float tEnd = -1.0;
  for (int i = 0; i < P.imageSize.w; ++i)
    if ((w.mask & (1u << uint(i))) != 0u) tEnd = max(tEnd, volumeSpan(i, o, d).y);
  if (tEnd >= w.tPrev) marchLattice(w, ceil(w.tPrev / P.march.x), floor(tEnd / P.march.x), o, d);
#endif
}
