#pragma once
// How much host memory a large allocation may take, checked before it is made: a study that
// cannot fit should be refused with a message naming the need and the limit, not end in the
// kernel's out-of-memory killer (which takes unsaved work with it) or in std::bad_alloc thrown
// from deep inside a reader.
#include <cstdint>
#include <string>

namespace easel {

struct HostMemoryLimit {
  std::uint64_t bytes = 0;  // what may still be allocated
  std::string source;       // where the figure comes from, for messages
};

// The smallest of: MemAvailable in /proc/meminfo, the cgroup's memory.max less its current use,
// and RLIMIT_AS. EASEL_HOST_MEMORY (bytes, or with a K/M/G/T suffix) replaces them all: a user
// who wants a lower ceiling, and tests of the refusal. Throws easel::Error when EASEL_HOST_MEMORY
// is set but not a size.
HostMemoryLimit hostMemoryLimit();

// Throws easel::LimitError "<what> needs N GiB ..., but only M GiB of host memory is available
// (<source>)" when `bytes` exceeds hostMemoryLimit().
void requireHostMemory(const std::string& what, double bytes);

// "1.50 GiB", "12.0 MiB", "512 bytes".
std::string formatByteCount(double bytes);

}  // namespace easel
