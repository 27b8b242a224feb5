#pragma once
// The options every peer benchmark takes, with one meaning each: image size, timed and warm-up
// frames, the cases, where peer files go, the CI smoke mode and skipping the peer.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

namespace easel::bench {

struct BenchOptions {
  int size = 512;
  int frames = 5;
  int warmup = 1;
  bool smoke = false;
  bool noPeer = false;
  std::string cases;
  std::string workDir;
};

inline void addBenchOptions(CLI::App& app, BenchOptions& o, const std::string& defaultCases,
                            const std::string& knownCases, const std::string& workDirName) {
  o.cases = defaultCases;
  o.workDir = (std::filesystem::temp_directory_path() / workDirName).string();
  app.add_option("--size", o.size, "Image width and height");
  app.add_option("--frames", o.frames, "Timed frames per renderer");
  app.add_option("--warmup", o.warmup, "Untimed frames first (shader compilation, uploads)");
  app.add_option("--cases", o.cases, "Comma-separated: " + knownCases);
  app.add_option("--work-dir", o.workDir, "Where peer specs, images and logs go");
  app.add_flag("--smoke", o.smoke, "One tiny frame of each case (CI's bench-smoke)");
  app.add_flag("--no-peer", o.noPeer, "Skip the VTK peer");
}

// --smoke: one 48x48 frame after one warm-up, so CI runs every case without timing anything.
inline void applySmoke(BenchOptions& o) {
  if (!o.smoke) return;
  o.size = 48;
  o.frames = 1;
  o.warmup = 1;
}

}  // namespace easel::bench
