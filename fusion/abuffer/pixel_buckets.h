#pragma once
// ppAO's pixel buckets on the GPU (shaders/abuffer/classify.comp.glsl): every covered pixel's
// coordinates appended to the list of its bucket, and each bucket's indirect dispatch written
// from its population, so that the resolve of a bucket runs exactly over its pixels.
#include <cstdint>
#include <vector>

#include "fusion/abuffer/abuffer_options.h"
#include "renderer/gl/objects.h"

namespace easel {

class PixelBuckets {
 public:
  // A GL 4.5 context must be current for the lifetime of this object.
  PixelBuckets();
  // Classifies the pixels of a width x height frame (count image bound to image unit 3, frame
  // parameters on uniform binding 0) into `plan`'s buckets. meshCount goes to the resolve.
  void classify(const std::vector<BucketSpec>& plan, int width, int height, int meshCount);
  // Binds the bucket parameters, populations and lists for the resolve.
  void bind() const;
  // Populations (pixels per bucket) and the work groups of each indirect dispatch, read back.
  std::vector<std::uint32_t> populations() const;
  std::vector<std::uint32_t> dispatchGroups() const;
  // The largest depth complexity in each bucket (how many passes a peel bucket takes).
  std::vector<std::uint32_t> deepest() const;
  // Pixels whose resolve was cut short by a loop limit (buckets.glsl), after the resolve.
  std::uint32_t cutPixels() const;
  // The resolve of bucket b over its pixel list, by glDispatchComputeIndirect.
  void dispatch(int b) const;

 private:
  gl::Program classify_, args_;
  gl::Buffer params_, populations_, pixels_, dispatches_;
  int buckets_ = 0;
};

}  // namespace easel
