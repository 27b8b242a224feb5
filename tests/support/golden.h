#pragma once
// Golden-image comparison with two limits (per-channel difference, fraction of pixels allowed
// above it), read from a sidecar next to each golden:
//   tests/golden/<name>.png   tests/golden/<name>.json  {"max_channel_diff": 2, "max_fraction_over": 0.001}
// On failure, or with no golden yet, <outputDir>/<name>.actual.png, .diff.png (absolute
// difference, amplified) and .mask.png (pixels over the limit in white) are written and the
// message says where. With EASEL_UPDATE_GOLDENS=1 a missing or failing golden is replaced by
// the actual image instead (the sidecar is kept, or created with the defaults) and the test
// prints what it wrote. scripts/accept-goldens.sh copies reviewed .actual.png files into place.
#include <cstddef>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "data/image.h"

namespace easel::test {

struct GoldenTolerance {
  int maxChannelDiff = 2;          // per 8-bit channel (RGBA)
  double maxFractionOver = 0.001;  // fraction of pixels whose worst channel exceeds it
};

// Sidecar values, or the defaults when the file does not exist. Throws std::runtime_error on a
// malformed sidecar.
GoldenTolerance readGoldenTolerance(const std::filesystem::path& sidecar);

struct GoldenDiff {
  int worstChannelDiff = 0;
  std::size_t pixelsOver = 0;
  double fractionOver = 0.0;
  bool passes = false;
};
// 8-bit comparison of two equal-sized images (quantised with toUnorm8).
GoldenDiff compareToGolden(const Image& actual, const Image& golden, const GoldenTolerance& tol);

// Compares against tests/golden/<name>.png; artefacts go to outputDir().
::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name);
// The same with explicit folders (used by the tests of this machinery).
::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name,
                                         const std::filesystem::path& goldenDir,
                                         const std::filesystem::path& artefactDir);

}  // namespace easel::test
