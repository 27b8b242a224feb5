#pragma once
// Every benchmark's main(): the status `run` returns, or, when it throws, its message on stderr
// after the benchmark's name, and 1.
#include <cstdio>
#include <exception>

namespace easel::bench {

inline int benchMain(const char* name, int (*run)(int, char**), int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", name, e.what());
    return 1;
  }
}

}  // namespace easel::bench
