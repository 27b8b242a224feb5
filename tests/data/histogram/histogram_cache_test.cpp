// Volume::histograms(): computed once per volume state, shared, thread-safe, never dangling.
#include <thread>
#include <type_traits>

#include <gtest/gtest.h>

#include "data/volume_histograms.h"
#include "tests/data/histogram/histogram_test_util.h"

namespace easel {
namespace {

static_assert(std::is_nothrow_move_constructible_v<Volume>,
              "std::vector<Volume> must move volumes, not copy their voxels");

Volume small() { return test::randomVolume({10, 9, 8}, VoxelType::I16, -50, 50, 11); }

TEST(HistogramCache, ASecondRequestReturnsTheSameObject) {
  const Volume v = small();
  const auto a = v.histograms({64, 4});
  const auto b = v.histograms({64, 4});
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(a->options(), (HistogramOptions{64, 4}));
}

TEST(HistogramCache, EachOptionSetIsCachedOnItsOwn) {
  const Volume v = small();
  const auto a = v.histograms({64, 4});
  const auto b = v.histograms({32, 4});
  const auto c = v.histograms({64, 0});
  EXPECT_NE(a.get(), b.get());
  EXPECT_NE(a.get(), c.get());
  EXPECT_EQ(v.histograms({64, 4}).get(), a.get());
  EXPECT_EQ(v.histograms({32, 4}).get(), b.get());
}

TEST(HistogramCache, TheOldestOptionSetIsDroppedBeyondTheLimit) {
  const Volume v = small();
  const auto first = v.histograms({1, 4});
  for (int bins = 2; bins <= int(HistogramCache::kMaxEntries); ++bins) v.histograms({bins, 4});
  EXPECT_EQ(v.histograms({1, 4}).get(), first.get());
  v.histograms({100, 4});  // evicts {1, 4}
  EXPECT_NE(v.histograms({1, 4}).get(), first.get());
}

TEST(HistogramCache, EditedVoxelsOrRescaleGiveFreshHistograms) {
  Volume v = small();
  const auto before = v.histograms();
  v.setStored(0, 0, 0, 1000);
  const auto edited = v.histograms();
  EXPECT_NE(edited.get(), before.get());
  EXPECT_EQ(edited->global().counts.size(), std::size_t(edited->bins().count));
  EXPECT_EQ(edited->bins().binOf(1000), edited->bins().count - 1);

  v.invalidateStatistics();
  const auto invalidated = v.histograms();
  EXPECT_NE(invalidated.get(), edited.get());

  v.rescaleIntercept = -1024.0;
  const auto rescaled = v.histograms();
  EXPECT_NE(rescaled.get(), invalidated.get());
  EXPECT_EQ(rescaled->bins().lo, invalidated->bins().lo - 1024.0);
  EXPECT_EQ(rescaled->global().counts, invalidated->global().counts);
}

TEST(HistogramCache, ACopySharesTheHistogramsUntilItIsEdited) {
  const Volume v = small();
  const auto original = v.histograms();
  Volume copy = v;
  EXPECT_EQ(copy.histograms().get(), original.get());
  copy.setStored(1, 1, 1, 7);
  EXPECT_NE(copy.histograms().get(), original.get());
  EXPECT_EQ(v.histograms().get(), original.get());
}

TEST(HistogramCache, HistogramsOutliveTheirVolume) {
  auto v = std::make_unique<Volume>(small());
  const auto h = v->histograms({16, 4});
  const std::vector<std::uint64_t> counts = h->global().counts;
  v.reset();
  EXPECT_EQ(h->global().counts, counts);
  EXPECT_EQ(h->global().total(), 720u);
}

TEST(HistogramCache, ConcurrentRequestsComputeOnceAndAllGetTheSameObject) {
  const Volume v = test::randomVolume({40, 40, 40}, VoxelType::U16, 0, 4000, 5);
  std::vector<const VolumeHistograms*> got(8, nullptr);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] { got[t] = v.histograms({128, 8}).get(); });
  for (auto& t : threads) t.join();
  for (const auto* p : got) EXPECT_EQ(p, got[0]);
  EXPECT_EQ(v.histograms({128, 8}).get(), got[0]);
}

TEST(HistogramCache, RegionHistogramUsesTheCachedBricks) {
  const Volume v = small();
  const VoxelBox box{{1, 2, 3}, {9, 8, 7}};
  const Histogram r = regionHistogram(v, box, {32, 4});
  EXPECT_EQ(r.counts, test::bruteForce(v, v.histograms({32, 4})->bins(), box).counts);
}

}  // namespace
}  // namespace easel
