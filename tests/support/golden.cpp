#include "tests/support/golden.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "tests/support/data_root.h"

namespace easel::test {

namespace fs = std::filesystem;

namespace {

bool updateRequested() {
  const char* v = std::getenv("EASEL_UPDATE_GOLDENS");
  return v && std::string_view(v) == "1";
}

fs::path artefact(const fs::path& dir, const std::string& name, const char* suffix) {
  return dir / (name + suffix);
}

void writeFileImage(const Image& img, const fs::path& path) {
  fs::create_directories(path.parent_path());
  writeImage(img, path);
}

void writeSidecar(const fs::path& path, const GoldenTolerance& tol) {
  nlohmann::json j;
  j["max_channel_diff"] = tol.maxChannelDiff;
  j["max_fraction_over"] = tol.maxFractionOver;
  fs::create_directories(path.parent_path());
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

int worstChannel(const glm::vec4& a, const glm::vec4& b) {
  int worst = 0;
  for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(toUnorm8(a[c])) - int(toUnorm8(b[c]))));
  return worst;
}

// RGB: per-channel difference x8 (alpha differences added to all three); opaque.
Image diffImage(const Image& a, const Image& g) {
  Image d(a.width, a.height);
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const int da = std::abs(int(toUnorm8(a.rgba[i].a)) - int(toUnorm8(g.rgba[i].a)));
    glm::vec4 p(0.0f, 0.0f, 0.0f, 1.0f);
    for (int c = 0; c < 3; ++c) {
      const int dc = std::abs(int(toUnorm8(a.rgba[i][c])) - int(toUnorm8(g.rgba[i][c])));
      p[c] = std::min(1.0f, 8.0f * float(std::max(dc, da)) / 255.0f);
    }
    d.rgba[i] = p;
  }
  return d;
}

Image maskImage(const Image& a, const Image& g, int limit) {
  Image m(a.width, a.height);
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const float v = worstChannel(a.rgba[i], g.rgba[i]) > limit ? 1.0f : 0.0f;
    m.rgba[i] = glm::vec4(v, v, v, 1.0f);
  }
  return m;
}

std::string acceptHint(const fs::path& artefactDir) {
  return "\n  after reviewing the actual image: scripts/accept-goldens.sh " + artefactDir.string() +
         "  (or rerun with EASEL_UPDATE_GOLDENS=1)";
}

}  // namespace

GoldenTolerance readGoldenTolerance(const fs::path& sidecar) {
  GoldenTolerance tol;
  if (!fs::exists(sidecar)) return tol;
  std::ifstream in(sidecar);
  nlohmann::json j;
  try {
    in >> j;
    if (j.contains("max_channel_diff")) tol.maxChannelDiff = j.at("max_channel_diff").get<int>();
    if (j.contains("max_fraction_over")) tol.maxFractionOver = j.at("max_fraction_over").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(sidecar.string() + ": not a golden sidecar: " + e.what());
  }
  if (tol.maxChannelDiff < 0 || tol.maxChannelDiff > 255 || !(tol.maxFractionOver >= 0.0) ||
      tol.maxFractionOver > 1.0)
    throw std::runtime_error(sidecar.string() + ": max_channel_diff must be 0-255 and max_fraction_over 0-1");
  return tol;
}

GoldenDiff compareToGolden(const Image& actual, const Image& golden, const GoldenTolerance& tol) {
  GoldenDiff d;
  if (actual.width != golden.width || actual.height != golden.height) return d;
  for (std::size_t i = 0; i < actual.rgba.size(); ++i) {
    const int w = worstChannel(actual.rgba[i], golden.rgba[i]);
    d.worstChannelDiff = std::max(d.worstChannelDiff, w);
    if (w > tol.maxChannelDiff) ++d.pixelsOver;
  }
  d.fractionOver = actual.rgba.empty() ? 0.0 : double(d.pixelsOver) / double(actual.rgba.size());
  d.passes = d.fractionOver <= tol.maxFractionOver;
  return d;
}

::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name) {
  return matchesGolden(actual, name, sourceRoot() / "tests" / "golden", outputDir());
}

::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name,
                                         const fs::path& goldenDir, const fs::path& artefactDir) {
  const fs::path goldenPath = artefact(goldenDir, name, ".png");
  const fs::path sidecarPath = artefact(goldenDir, name, ".json");
  const fs::path actualPath = artefact(artefactDir, name, ".actual.png");
  const bool update = updateRequested();

  auto writeGolden = [&](const std::string& why) {
    writeFileImage(actual, goldenPath);
    if (!fs::exists(sidecarPath)) writeSidecar(sidecarPath, GoldenTolerance{});
    std::cout << "[golden] EASEL_UPDATE_GOLDENS=1: wrote " << goldenPath.string() << " (" << why << ")"
              << std::endl;
    return ::testing::AssertionSuccess() << "wrote golden " << goldenPath.string();
  };

  GoldenTolerance tol;
  try {
    tol = readGoldenTolerance(sidecarPath);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << e.what();
  }

  if (!fs::exists(goldenPath)) {
    if (update) return writeGolden("there was none");
    writeFileImage(actual, actualPath);
    return ::testing::AssertionFailure() << "no golden image " << goldenPath.string() << "; wrote the actual image to "
                                         << actualPath.string() << acceptHint(artefactDir);
  }
  Image golden;
  try {
    golden = readImage(goldenPath);
  } catch (const Error& e) {
    if (update) return writeGolden("the old one was unreadable");
    return ::testing::AssertionFailure() << "cannot read golden: " << e.what();
  }
  if (golden.width != actual.width || golden.height != actual.height) {
    if (update) return writeGolden("the size changed");
    writeFileImage(actual, actualPath);
    return ::testing::AssertionFailure() << "golden " << goldenPath.string() << " is " << golden.width << "x"
                                         << golden.height << ", actual image is " << actual.width << "x"
                                         << actual.height << "; wrote " << actualPath.string()
                                         << acceptHint(artefactDir);
  }
  const GoldenDiff d = compareToGolden(actual, golden, tol);
  if (d.passes) return ::testing::AssertionSuccess();
  if (update) return writeGolden("it differed");

  const fs::path diffPath = artefact(artefactDir, name, ".diff.png");
  const fs::path maskPath = artefact(artefactDir, name, ".mask.png");
  writeFileImage(actual, actualPath);
  writeFileImage(diffImage(actual, golden), diffPath);
  writeFileImage(maskImage(actual, golden, tol.maxChannelDiff), maskPath);
  std::ostringstream m;
  m << "image differs from golden " << goldenPath.string() << ": " << d.pixelsOver << " pixels ("
    << 100.0 * d.fractionOver << "%) differ by more than " << tol.maxChannelDiff << "/255 (allowed "
    << 100.0 * tol.maxFractionOver << "%), worst channel difference " << d.worstChannelDiff << "/255"
    << "\n  actual: " << actualPath.string() << "\n  diff (x8): " << diffPath.string()
    << "\n  mask: " << maskPath.string() << acceptHint(artefactDir);
  return ::testing::AssertionFailure() << m.str();
}

}  // namespace easel::test
