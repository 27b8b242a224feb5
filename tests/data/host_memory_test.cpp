// Host memory is checked before a large allocation: the limit's sources, the EASEL_HOST_MEMORY
// override, and the refusal at each place a study's voxels are allocated (Volume, the readers'
// header check) with a message naming the need, the limit and the file.
#include "data/host_memory.h"

#include <gtest/gtest.h>

#include <fstream>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "data/volume.h"
#include "tests/support/error_message.h"
#include "tests/support/scoped_env.h"

namespace easel::test {
namespace {

namespace fs = std::filesystem;

TEST(HostMemory, TheMachineHasALimitAndSaysWhereItComesFrom) {
  const HostMemoryLimit limit = hostMemoryLimit();
  EXPECT_GT(limit.bytes, 0u);
  EXPECT_NE(limit.source, "no limit found") << "/proc/meminfo has MemAvailable on Linux";
}

TEST(HostMemory, OverrideTakesSizesWithUnits) {
  for (auto [text, bytes] : {std::pair{"4096", 4096ull}, std::pair{"2K", 2048ull},
                             std::pair{"3M", 3ull << 20}, std::pair{"1.5G", 3ull << 29},
                             std::pair{"1GiB", 1ull << 30}, std::pair{"2 MB", 2ull << 20}}) {
    ScopedEnv env("EASEL_HOST_MEMORY", text);
    EXPECT_EQ(hostMemoryLimit().bytes, bytes) << text;
    EXPECT_EQ(hostMemoryLimit().source, "EASEL_HOST_MEMORY");
  }
  for (const char* bad : {"lots", "-5M", "12Q", "1e400", "nan"}) {
    ScopedEnv env("EASEL_HOST_MEMORY", bad);
    const std::string m = errorMessageOf([] { hostMemoryLimit(); });
    EXPECT_NE(m.find(std::string("EASEL_HOST_MEMORY='") + bad + "' is not a size"),
              std::string::npos)
        << m;
  }
}

TEST(HostMemory, AVolumeAboveTheLimitIsRefusedBeforeAllocation) {
  ScopedEnv env("EASEL_HOST_MEMORY", "4M");
  const std::string m = errorMessageOf([] { Volume v({256, 256, 64}, VoxelType::U16); });
  EXPECT_EQ(m,
            "a volume of 256x256x64 uint16 needs 8.0 MiB, but only 4.0 MiB of host memory is "
            "available (EASEL_HOST_MEMORY)");
  EXPECT_NO_THROW(Volume({128, 128, 64}, VoxelType::U16));  // 2 MiB fits
  try {
    Volume v({256, 256, 64}, VoxelType::U16);
    FAIL();
  } catch (const LimitError&) {
  }
}

TEST(HostMemory, AFileIsRefusedFromItsHeaderBeforeTheReaderAllocates) {
  const fs::path dir =
      fs::temp_directory_path() / ("easel-host-memory-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / "big.nrrd";
  // 512^3 floats declared, no voxels present: the limit must be the error, not the truncation.
  std::ofstream(path) << "NRRD0004\ntype: float\ndimension: 3\nsizes: 512 512 512\nendian: "
                         "little\nencoding: raw\n\n";
  {
    ScopedEnv env("EASEL_HOST_MEMORY", "1000M");
    const std::string m = errorMessageOf([&] { loadVolume(path); });
    EXPECT_EQ(m, path.string() +
                     ": reading 512x512x512 voxels (the reader's buffer and Easel's "
                     "copy) needs 1.00 GiB, but only 1000.0 MiB of host memory is "
                     "available (EASEL_HOST_MEMORY)");
  }
  {
    // Exactly enough fits: the load goes on and finds the voxels missing.
    ScopedEnv env("EASEL_HOST_MEMORY", "1G");
    const std::string m = errorMessageOf([&] { loadVolume(path); });
    EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace easel::test
