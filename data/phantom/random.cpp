#include "data/phantom/random.h"

#include <cmath>

namespace easel {

namespace {
// SplitMix64 finaliser: nearby (seed, stream) pairs give unrelated engine seeds.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
}  // namespace

PhantomRandom::PhantomRandom(std::uint64_t seed, std::uint64_t stream)
    : engine_(mix(mix(seed) ^ stream)) {}

double PhantomRandom::uniform() { return double(engine_() >> 11) * 0x1.0p-53; }

double PhantomRandom::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

double PhantomRandom::normal() {
  if (hasSpare_) {
    hasSpare_ = false;
    return spare_;
  }
  const double u1 = 1.0 - uniform();  // (0, 1]: log stays finite
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * M_PI * u2;
  spare_ = r * std::sin(a);
  hasSpare_ = true;
  return r * std::cos(a);
}

}  // namespace easel
