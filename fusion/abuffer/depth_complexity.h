#pragma once
// Depth complexity: how many fragments each pixel's list holds (all of them: mesh triangles
// and volume proxies, fusion/abuffer/hybrid_job.h), its histogram over the image (the DCH), and
// what the DCH says about the A-buffer methods: how many pixels each ppAO array size serves, and
// how many fragments a fixed array (the static baseline) drops.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "data/image.h"
#include "fusion/abuffer/fragment_list.h"

namespace easel {

struct DepthComplexity {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> count;  // row-major, y = 0 at the top
  std::uint32_t at(int x, int y) const {
    return count[std::size_t(y) * std::size_t(width) + std::size_t(x)];
  }
};

DepthComplexity depthComplexity(const FragmentImage& fragments);

// hist[c] = the number of pixels of complexity c, for c = 0 .. the largest (so never empty).
std::vector<std::uint64_t> depthComplexityHistogram(const DepthComplexity& complexity);

// ppAO's buckets: entry i counts the pixels whose complexity c >= 1 is at most arraySizes[i] and
// more than arraySizes[i - 1] (the smallest array that holds them), and one extra last entry the
// pixels deeper than the largest size (ppDP's "deep" pixels). Pixels of complexity 0 are in no
// bucket. arraySizes must be positive and strictly increasing (easel::Error otherwise).
std::vector<std::uint64_t> bucketPopulations(const std::vector<std::uint64_t>& hist,
                                             const std::vector<int>& arraySizes);

// The fragments a fixed array of arraySize entries per pixel drops: sum over pixels of
// max(0, c - arraySize).
std::uint64_t droppedFragments(const std::vector<std::uint64_t>& hist, int arraySize);

// CSV "depth_complexity,pixels", one row per non-empty bin, replacing `path` atomically
// (data/file_replace.h). Throws easel::Error naming the file when it cannot be written.
void writeDchCsv(const std::filesystem::path& path, const std::vector<std::uint64_t>& hist);

// The complexity image on a colour ramp (black for 0, white for the largest complexity), and
// the histogram as bars over complexity 0 .. max (grey for 0, then the ramp from blue to
// yellow) with heights in log scale (log(1 + pixels)).
Image depthComplexityPicture(const DepthComplexity& complexity);
Image dchPicture(const std::vector<std::uint64_t>& hist, int width = 512, int height = 256);
// Both as PNGs (data/io/load_volume.h's writeImage, atomic).
void writeDchPng(const std::filesystem::path& complexityPng,
                 const std::filesystem::path& histogramPng, const DepthComplexity& complexity,
                 const std::vector<std::uint64_t>& hist);

}  // namespace easel
