#include "tests/support/data_root.h"

#include <cstdlib>
#include <string_view>

namespace easel::test {

std::filesystem::path dataRoot() {
  if (const char* env = std::getenv("EASEL_DATA_DIR"); env && *env) return env;
  return EASEL_DATA_DIR_DEFAULT;
}

std::filesystem::path sourceRoot() { return EASEL_SOURCE_DIR; }

std::filesystem::path outputDir() {
  std::filesystem::path dir;
  if (const char* env = std::getenv("EASEL_TEST_OUTPUT"); env && *env)
    dir = env;
  else
    dir = EASEL_TEST_OUTPUT_DEFAULT;
  std::filesystem::create_directories(dir);
  return dir;
}

bool runningInCi() {
  const char* ci = std::getenv("CI");
  return ci && (std::string_view(ci) == "true" || std::string_view(ci) == "1");
}

}  // namespace easel::test
