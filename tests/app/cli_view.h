#pragma once
// Running the viewer from a CLI test: `easel view` under xvfb-run with a script, a fresh config
// folder (so no recent files leak between tests), its output; and comparing its screenshots.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "data/image.h"
#include "data/io/load_volume.h"
#include "tests/app/cli_run.h"

namespace easel::test {

inline bool haveXvfb() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

// `easel view INPUT --script SCRIPT OPTIONS` (OPTIONS with a leading space), its stdout and
// stderr (also in scratch NAME.log); expects exit status 0.
inline std::string viewWithScript(const std::string& input, const std::string& script,
                                  const std::string& name, const std::string& options) {
  const auto config = scratch(name + "-config");
  std::filesystem::remove_all(config);
  const auto out = scratch(name + ".log");
  const std::string cmd = "EASEL_CONFIG_DIR=" + config.string() +
                          " timeout 180 xvfb-run -a -s '-screen 0 640x480x24' " + EASEL_EXE +
                          " view " + input + " --script " + script + options + " > " +
                          out.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::stringstream text;
  text << std::ifstream(out).rdbuf();
  EXPECT_EQ(rc, 0) << text.str();
  return text.str();
}

// viewWithScript at SIZE ("64x64") that ends with the script and saves the session to scratch
// NAME-session.json (OPTIONS with a leading space).
inline std::string viewAndSaveSession(const std::string& input, const std::string& script,
                                      const std::string& name, const std::string& size,
                                      const std::string& options = "") {
  return viewWithScript(input, script, name,
                        " --size " + size + options + " --exit --save-scene " +
                            scratch(name + "-session.json").string());
}

// The largest channel difference between two scratch images (names without the "cli-" prefix).
inline double maxError(const std::string& a, const std::string& b) {
  return compareImages(readImage(scratch(a)), readImage(scratch(b))).maxError;
}

// The session the viewer saved (scratch NAME-session.json) rendered headless at SIZE against the
// window's screenshot `shot`: equal to 1/255.
inline void expectSessionRendersAsShown(const std::string& name, const std::string& shot,
                                        const std::string& size) {
  const CliRun r = easel("render " + scratch(name + "-session.json").string() + " --size " + size +
                         " -o " + scratch(name + "-headless.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_LE(maxError(name + "-headless.png", shot), 1.0 / 255.0);
}

}  // namespace easel::test
