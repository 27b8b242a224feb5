#pragma once
// Where the shared studies live, and how a test that needs one behaves without it:
// with CI=true a missing study is a failure; elsewhere the test skips, naming the folder.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace easel::test {

// EASEL_DATA_DIR if set, else ../shared/data beside the checkout.
std::filesystem::path dataRoot();
// The repository root (for tests/golden and shaders).
std::filesystem::path sourceRoot();
// Directory for test artefacts (actual/diff images): EASEL_TEST_OUTPUT or <build>/test-output.
std::filesystem::path outputDir();
bool runningInCi();

}  // namespace easel::test

// Resolves `rel` under the data root into `var`, or skips/fails the test if it is missing.
#define EASEL_REQUIRE_DATA(var, rel)                                                        \
  const std::filesystem::path var = ::easel::test::dataRoot() / (rel);                      \
  if (!std::filesystem::exists(var)) {                                                      \
    if (::easel::test::runningInCi()) {                                                     \
      FAIL() << "CI=true but the study " << var << " is missing (set EASEL_DATA_DIR)";      \
    } else {                                                                                \
      GTEST_SKIP() << "study not found: " << var                                            \
                   << " (set EASEL_DATA_DIR to the shared data folder to run this test)";   \
    }                                                                                       \
  }
