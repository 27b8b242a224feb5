#pragma once
// The A-buffer's storage (shaders/abuffer/fragments.glsl): a head-pointer image and a
// depth-complexity image of the frame's size, one fragment pool (SSBO) and its allocation
// counter. The pool keeps its capacity from frame to frame; the renderer grows it when a frame
// produced more fragments than it holds (never truncating), up to maxFragments().
#include <cstddef>
#include <cstdint>
#include <vector>

#include "renderer/gl/objects.h"

namespace easel {

inline constexpr std::size_t kFragmentBytes = 32;  // shaders/abuffer/fragments.glsl Fragment

class FragmentPool {
 public:
  // maxBytes 0: the cap is GL_MAX_SHADER_STORAGE_BLOCK_SIZE (a GL context must be current).
  explicit FragmentPool(std::size_t maxBytes = 0);

  // (Re)allocates the images for this size and clears heads, counts and the counter.
  void begin(int width, int height);
  // Makes the pool hold at least `fragments` (LimitError above maxFragments() or the budget).
  void reserve(std::size_t fragments);
  // Binds images 2 (heads) and 3 (counts), SSBOs 9 (pool) and 10 (counter, capacity).
  void bind() const;

  std::size_t capacity() const { return capacity_; }
  std::size_t maxFragments() const { return maxFragments_; }
  // Fragments the last build produced (stored or not); waits for the GPU.
  std::size_t allocated() const;
  // The depth complexity per pixel, row 0 at the top.
  std::vector<std::uint32_t> readCounts() const;
  // The capacity a frame of `needed` fragments grows the pool to: doubling from the current
  // capacity; throws LimitError naming the cap when `needed` exceeds it.
  std::size_t grownCapacity(std::size_t needed) const;

 private:
  gl::Texture heads_, counts_;
  gl::Buffer fragments_, state_;
  std::size_t capacity_ = 0, maxFragments_ = 0;
  int width_ = 0, height_ = 0;
  bool capIsSetting_ = false;
};

}  // namespace easel
