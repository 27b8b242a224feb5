#pragma once
// How the A-buffer resolves a frame: one static array for every pixel (the baseline, which keeps
// each pixel's nearest `staticArray` fragments and drops the rest), ppAO buckets (a program per
// power-of-two array size, each over only the pixels of its depth complexity), ppDP (per-pixel
// depth peeling with a small array, any depth) or ppAO with ppDP for the pixels deeper than the
// largest bucket (Lindholm et al., CGF 2015).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace easel {

enum class ABufferMethod { Static, PpAO, PpDP, PpAOPpDP };

const char* abufferMethodName(ABufferMethod m);  // "static", "ppao", "ppdp", "ppao+ppdp"
// Throws easel::Error listing the names for an unknown one.
ABufferMethod parseABufferMethod(const std::string& name);

// 4, 8, 16, 32, 64, 128, 256 (out of line: GCC 12 warns falsely, -Wdangling-pointer, about an
// initializer list in a default member initializer).
std::vector<int> defaultBucketSizes();

struct ABufferOptions {
  ABufferMethod method = ABufferMethod::PpAOPpDP;
  int staticArray = 64;                                 // Static
  std::vector<int> bucketSizes = defaultBucketSizes();  // PpAO, ascending: 4, 8, ..., 256
  int peelArray = 8;                                    // PpDP
  int deepPeelArray = 0;  // PpAOPpDP's pixels deeper than the largest bucket; 0: that bucket's
                          // size (few passes: each pass costs a dispatch and a list scan)
  std::size_t initialPoolFragments = 0;  // 0: four per pixel; the pool grows to fit
  std::size_t maxPoolBytes = 0;          // 0: GL_MAX_SHADER_STORAGE_BLOCK_SIZE and the budget

  // Throws easel::Error for sizes outside 1..kMaxArraySize, unsorted or too many buckets.
  void check() const;
};

inline constexpr int kMaxArraySize = 1024;
inline constexpr int kMaxBuckets = 16;  // shaders/abuffer/buckets.glsl

struct BucketSpec {
  int arraySize = 0;
  bool peel = false;  // resolves any depth in passes of arraySize fragments
};

// The buckets a method resolves with, in the order the shaders number them.
std::vector<BucketSpec> bucketPlan(const ABufferOptions& options);

// The bucket a pixel of depth complexity c > 0 falls in (buckets.glsl's rule): the first
// non-peel bucket whose array holds c, else the peel bucket, else the last (truncating) one.
int bucketOf(const std::vector<BucketSpec>& plan, std::uint32_t c);

// Fragments a pixel of complexity c loses in its bucket: 0 when peeling, else c - arraySize.
std::uint64_t droppedInBucket(const BucketSpec& bucket, std::uint32_t c);

}  // namespace easel
