// The order of a pixel's fragments (fusion/abuffer/hybrid_job.h FragmentKey): depth, then
// object, then primitive. Unique within a pixel, so peeling by key neither loses nor repeats a
// fragment at equal depths, whatever order the fragments were appended in.
struct Key {
  float t;
  uint object;
  uint primitive;
};

Key fragmentKey(uint node) { return Key(F[node].t, F[node].object, F[node].primitive); }

bool keyLess(Key a, Key b) {
  if (a.t != b.t) return a.t < b.t;
  if (a.object != b.object) return a.object < b.object;
  return a.primitive < b.primitive;
}
