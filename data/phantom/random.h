#pragma once
// Portable random draws for the phantoms: std::mt19937_64's sequence is fixed by the standard,
// the std distributions are not (libstdc++ and libc++ give different numbers), so the
// distributions are written here.
#include <cstdint>
#include <random>

namespace easel {

class PhantomRandom {
 public:
  // `stream` separates independent uses of one seed (tree shape vs noise), so that switching
  // noise on does not change the tree.
  PhantomRandom(std::uint64_t seed, std::uint64_t stream);

  double uniform();                      // [0, 1), 53 random bits
  double uniform(double lo, double hi);  // [lo, hi)
  double normal();                       // standard normal (Box-Muller)

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace easel
