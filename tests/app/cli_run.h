#pragma once
// Running the easel executable from a test: its exit status and everything it printed, and the
// scratch files the CLI tests write.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <sys/wait.h>

#include "tests/support/data_root.h"

namespace easel::test {

struct CliRun {
  int exitCode;
  std::string output;  // stdout and stderr
};

inline CliRun easel(const std::string& args) {
  const std::string cmd = std::string(EASEL_EXE) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe.get())) > 0) out.append(buf.data(), n);
  const int status = pclose(pipe.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline std::filesystem::path scratch(const std::string& name) {
  return outputDir() / ("cli-" + name);
}

inline std::string writeFile(const std::string& name, const std::string& text) {
  const auto p = scratch(name);
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace easel::test
