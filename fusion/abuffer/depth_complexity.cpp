#include "fusion/abuffer/depth_complexity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <glm/common.hpp>
#include <string>

#include "data/error.h"
#include "data/file_replace.h"
#include "data/io/load_volume.h"
#include "fusion/abuffer/abuffer_options.h"

namespace easel {

namespace fs = std::filesystem;

namespace {

// Black, blue, red, yellow, white at s = 0, 1/4, 1/2, 3/4, 1.
glm::vec4 ramp(double s) {
  static constexpr std::array<glm::vec3, 5> stops = {glm::vec3(0.0f), glm::vec3(0.1f, 0.2f, 0.9f),
                                                     glm::vec3(0.9f, 0.1f, 0.1f),
                                                     glm::vec3(1.0f, 0.9f, 0.0f), glm::vec3(1.0f)};
  s = std::clamp(s, 0.0, 1.0) * double(stops.size() - 1);
  const std::size_t i = std::min(std::size_t(s), stops.size() - 2);
  const float f = float(s - double(i));
  return glm::vec4(glm::mix(stops[i], stops[i + 1], f), 1.0f);
}

}  // namespace

DepthComplexity depthComplexity(const FragmentImage& fragments) {
  DepthComplexity d;
  d.width = fragments.width;
  d.height = fragments.height;
  d.count.resize(std::size_t(d.width) * std::size_t(d.height));
  for (std::size_t p = 0; p < d.count.size(); ++p)
    d.count[p] = std::uint32_t(fragments.offsets[p + 1] - fragments.offsets[p]);
  return d;
}

std::vector<std::uint64_t> depthComplexityHistogram(const DepthComplexity& complexity) {
  std::uint32_t largest = 0;
  for (std::uint32_t c : complexity.count) largest = std::max(largest, c);
  std::vector<std::uint64_t> hist(std::size_t(largest) + 1, 0);
  for (std::uint32_t c : complexity.count) ++hist[c];
  return hist;
}

std::vector<std::uint64_t> bucketPopulations(const std::vector<std::uint64_t>& hist,
                                             const std::vector<int>& arraySizes) {
  for (std::size_t i = 0; i < arraySizes.size(); ++i) {
    if (arraySizes[i] <= 0)
      throw Error("ppAO array size " + std::to_string(arraySizes[i]) + " must be positive");
    if (i > 0 && arraySizes[i] <= arraySizes[i - 1])
      throw Error("ppAO array sizes must increase: " + std::to_string(arraySizes[i]) + " follows " +
                  std::to_string(arraySizes[i - 1]));
  }
  // The renderers' rule (abuffer_options.h bucketOf), with the deep pixels in a last bucket.
  std::vector<BucketSpec> plan;
  for (int s : arraySizes) plan.push_back({s, false});
  plan.push_back({0, true});
  std::vector<std::uint64_t> out(plan.size(), 0);
  for (std::size_t c = 1; c < hist.size(); ++c)
    out[std::size_t(bucketOf(plan, std::uint32_t(c)))] += hist[c];
  return out;
}

std::uint64_t droppedFragments(const std::vector<std::uint64_t>& hist, int arraySize) {
  if (arraySize < 0)
    throw Error("array size " + std::to_string(arraySize) + " must not be negative");
  std::uint64_t dropped = 0;
  for (std::size_t c = 1; c < hist.size(); ++c)
    dropped += hist[c] * droppedInBucket({arraySize, false}, std::uint32_t(c));
  return dropped;
}

void writeDchCsv(const fs::path& path, const std::vector<std::uint64_t>& hist) {
  std::string text = "depth_complexity,pixels\n";
  for (std::size_t c = 0; c < hist.size(); ++c)
    if (hist[c] != 0) text += std::to_string(c) + "," + std::to_string(hist[c]) + "\n";
  const std::string name = path.string();
  const std::error_code ec = replaceFile(path, "", [&](const fs::path& temp) {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw Error("cannot write " + name + ": the temporary file " + temp.string() +
                  " cannot be created");
    out << text;
    out.flush();
    if (!out) throw Error("cannot write " + name + ": the write failed (disk full?)");
  });
  if (ec)
    throw Error("cannot write " + name +
                ": moving the temporary file into place failed: " + ec.message());
}

Image depthComplexityPicture(const DepthComplexity& complexity) {
  Image img(complexity.width, complexity.height);
  std::uint32_t largest = 0;
  for (std::uint32_t c : complexity.count) largest = std::max(largest, c);
  for (std::size_t p = 0; p < complexity.count.size(); ++p)
    img.rgba[p] = ramp(largest ? double(complexity.count[p]) / largest : 0.0);
  return img;
}

Image dchPicture(const std::vector<std::uint64_t>& hist, int width, int height) {
  if (width <= 0 || height <= 0)
    throw Error("a histogram picture needs a positive size, not " + std::to_string(width) + "x" +
                std::to_string(height));
  Image img(width, height);
  for (glm::vec4& p : img.rgba) p = glm::vec4(0.12f, 0.12f, 0.12f, 1.0f);
  if (hist.empty()) return img;
  const std::size_t n = hist.size();
  std::uint64_t most = 0;
  for (std::uint64_t h : hist) most = std::max(most, h);
  if (most == 0) return img;
  const double top = std::log1p(double(most));
  for (int x = 0; x < width; ++x) {
    // The bins this column shows (one bin spans several columns when there are few).
    const std::size_t b0 = std::size_t(x) * n / std::size_t(width);
    const std::size_t b1 = std::max(b0 + 1, std::size_t(x + 1) * n / std::size_t(width));
    std::uint64_t value = 0;
    for (std::size_t b = b0; b < b1 && b < n; ++b) value = std::max(value, hist[b]);
    if (value == 0) continue;
    const int bar = std::max(1, int(std::lround(std::log1p(double(value)) / top * height)));
    const glm::vec4 colour = b0 == 0
                                 ? glm::vec4(0.6f, 0.6f, 0.6f, 1.0f)
                                 : ramp(0.25 + 0.6 * (n > 1 ? double(b0) / double(n - 1) : 1.0));
    for (int y = height - std::min(bar, height); y < height; ++y) img.at(x, y) = colour;
  }
  return img;
}

void writeDchPng(const fs::path& complexityPng, const fs::path& histogramPng,
                 const DepthComplexity& complexity, const std::vector<std::uint64_t>& hist) {
  writeImage(depthComplexityPicture(complexity), complexityPng);
  writeImage(dchPicture(hist), histogramPng);
}

}  // namespace easel
