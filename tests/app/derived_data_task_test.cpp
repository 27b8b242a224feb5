// The viewer's off-thread derivation of an edit's meta-data (app/viewer/derived_data_task.h):
// it gives the NMD the synchronous path computes, hands the cache back, reports a function it
// cannot derive for, marks a cancelled derivation, and refuses a second start while one runs.
#include "app/viewer/derived_data_task.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "data/phantom/phantom.h"
#include "tests/support/data_root.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

DerivedDataTask::Result wait(DerivedDataTask& task) {
  for (int i = 0; i < 6000; ++i) {
    if (auto r = task.take()) return std::move(*r);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ADD_FAILURE() << "the derivation did not finish in 60 s";
  return {};
}

struct Fixture {
  Volume volume;
  TransferFunction tf;
  Fixture() {
    PhantomOptions o;
    o.dims = {32, 32, 32};
    volume = makePhantom("air-pockets", o);
    tf = loadTransferFunction(test::sourceRoot() / "scenes/tf/air-near-blood.json");
  }
};

TEST(DerivedDataTask, GivesTheNmdOfTheSynchronousPathAndTheCacheBack) {
  Fixture f;
  DerivedDataTask task;
  NmdCache cache;
  ASSERT_TRUE(task.start(f.volume, {f.tf, Reconstruction::Standard, 256, "scene.json", 7}, cache));
  EXPECT_TRUE(task.busy());
  NmdCache other;
  EXPECT_FALSE(task.start(f.volume, {f.tf, Reconstruction::Standard, 256, "scene.json", 8}, other));
  DerivedDataTask::Result r = wait(task);
  EXPECT_FALSE(task.busy());
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_FALSE(r.cancelled);
  EXPECT_EQ(r.tag, 7u);
  EXPECT_EQ(r.tf, f.tf);
  ASSERT_TRUE(r.nmd);
  EXPECT_EQ(r.boundary, nullptr);
  NmdCache direct;
  const auto expected = direct.update(f.volume, f.tf);
  EXPECT_EQ(r.nmd->texels, expected->texels);
  EXPECT_EQ(r.nmd->materials, expected->materials);
  // The cache that came back knows the volume: nothing is recomputed for the same function.
  r.cache.update(f.volume, f.tf);
  EXPECT_EQ(r.cache.lastUpdate().materialsComputed, 0);
}

TEST(DerivedDataTask, ReportsWhatCannotBeDerivedAndMarksACancelledOne) {
  Fixture f;
  DerivedDataTask task;
  NmdCache cache;
  std::vector<Widget> widgets;
  for (const Widget& w : f.tf.widgets())
    if (w.label != "blood") widgets.push_back(w);
  TransferFunction edited(widgets, f.tf.combineRule(), f.tf.name());
  edited.conditions = f.tf.conditions;  // "air near blood" without a blood widget
  ASSERT_TRUE(task.start(f.volume, {edited, Reconstruction::Standard, 256, "scene.json", 1}, cache));
  DerivedDataTask::Result r = wait(task);
  EXPECT_NE(r.error.find("scene.json: "), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("blood"), std::string::npos) << r.error;

  ASSERT_TRUE(task.start(f.volume, {f.tf, Reconstruction::Standard, 256, "scene.json", 2},
                         r.cache));
  task.cancel();
  r = wait(task);
  EXPECT_TRUE(r.cancelled);
}

TEST(DerivedDataTask, DerivesBoundaryAwareFeatures) {
  Fixture f;
  TransferFunction plain = f.tf;
  plain.conditions = {};
  DerivedDataTask task;
  NmdCache cache;
  ASSERT_TRUE(
      task.start(f.volume, {plain, Reconstruction::BoundaryAware, 256, "scene.json", 3}, cache));
  EXPECT_NE(task.what().find("boundary-aware"), std::string::npos);
  const DerivedDataTask::Result r = wait(task);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.nmd, nullptr);
  ASSERT_TRUE(r.boundary);
  EXPECT_FALSE(r.boundary->support.empty());
}

}  // namespace
}  // namespace easel
