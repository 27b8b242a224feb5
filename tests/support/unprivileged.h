#pragma once
// Runs a check as an unprivileged user, so permission errors are tested even when the suite runs
// as root (CI does), where a mode-000 file is still readable. The check runs in a forked child
// that drops to uid/gid 65534 ("nobody") for good; its result comes back through a pipe.
#include <functional>
#include <string>

namespace easel::test {

struct UnprivilegedResult {
  bool ran = false;    // false: the child could not drop privileges (see `output`)
  std::string output;  // what the check returned, or why it did not run
};

// `check` runs in the child and returns a text the parent inspects (e.g. an error message).
// An exception escaping it, or a crash, comes back as ran == true with output starting
// "(child failed) ". Must be called before the process starts threads that hold locks the child
// would need (gtest tests run on the main thread; VTK and OIIO start none at load time).
UnprivilegedResult runUnprivileged(const std::function<std::string()>& check);

}  // namespace easel::test
