#pragma once
// 64-bit FNV-1a, for the keys of on-disk caches (vessel shifts, atlas registrations): a cache
// entry is trusted only when everything it was computed from hashes to its key.
#include <cstddef>
#include <cstdint>
#include <string>

#include "data/volume.h"

namespace easel {

class Fnv {
 public:
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ b[i]) * 1099511628211ull;
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  void text(const std::string& s) {
    value(s.size());
    bytes(s.data(), s.size());
  }
  std::uint64_t result() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

// A volume's voxels, layout, rescale and placement: what every cache derived from it depends on.
inline void hashVolume(Fnv& f, const Volume& v) {
  f.bytes(v.data(), v.byteSize());
  f.value(v.dims());
  f.value(v.type());
  f.value(v.components());
  f.value(v.rescaleSlope);
  f.value(v.rescaleIntercept);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) f.value(v.voxelToWorld[c][r]);
}

}  // namespace easel
