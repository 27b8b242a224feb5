// The viewer's GL-free parts: the standard views in patient coordinates, the progressive
// quality ladder, scripted input and its errors, and what input does to the camera.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <sstream>
#include <thread>

#include "app/viewer/event_script.h"
#include "app/viewer/interaction.h"
#include "app/viewer/progressive_quality.h"
#include "app/viewer/recent_files.h"
#include "app/viewer/scene_loader.h"
#include "data/standard_views.h"
#include "renderer/frame_setup.h"
#include "tests/support/error_message.h"

namespace easel {
namespace {

const Bounds kBox{{-100.0, -80.0, -60.0}, {100.0, 80.0, 60.0}};

// LPS: x to the patient's left, y posterior, z superior. The camera stands on the named side.
TEST(StandardViews, StandOnTheNamedSideInLps) {
  struct Expect {
    StandardView view;
    glm::dvec3 side, up;
  } expected[] = {{StandardView::Anterior, {0, -1, 0}, {0, 0, 1}},
                  {StandardView::Posterior, {0, 1, 0}, {0, 0, 1}},
                  {StandardView::Left, {1, 0, 0}, {0, 0, 1}},
                  {StandardView::Right, {-1, 0, 0}, {0, 0, 1}},
                  {StandardView::Superior, {0, 0, 1}, {0, -1, 0}},
                  {StandardView::Inferior, {0, 0, -1}, {0, -1, 0}}};
  for (const Expect& e : expected) {
    const Camera c = standardView(kBox, e.view);
    const glm::dvec3 side = glm::normalize(c.eye - c.target);
    EXPECT_NEAR(glm::dot(side, e.side), 1.0, 1e-12) << standardViewName(e.view);
    EXPECT_NEAR(glm::dot(cameraBasis(c).up, e.up), 1.0, 1e-12) << standardViewName(e.view);
    EXPECT_EQ(standardViewFromName(standardViewName(e.view)), e.view);
  }
  EXPECT_FALSE(standardViewFromName("front"));
  Volume v({4, 4, 4}, VoxelType::U8);
  const Camera d = defaultCamera(v), a = standardView(v.worldBounds(), StandardView::Anterior);
  EXPECT_EQ(d.eye, a.eye);
  EXPECT_EQ(d.up, a.up);
}

TEST(ProgressiveQuality, HoldsTheTargetAndRefinesWhenIdle) {
  ProgressiveQuality q(50.0);
  EXPECT_TRUE(q.full());
  EXPECT_EQ(q.current().name(), "full");
  for (int i = 0; i < 20; ++i) q.interacting(400.0);  // far too slow: down to the last rung
  EXPECT_EQ(q.current().name(), "step x8, 1/4 res");
  RenderSettings full;
  full.width = 200;
  full.height = 101;
  full.step = 0.5;
  const RenderSettings coarse = q.apply(full);
  EXPECT_EQ(coarse.width, 50);
  EXPECT_EQ(coarse.height, 25);
  EXPECT_EQ(coarse.step, 4.0);
  q.interacting(40.0);  // within the target: stays
  EXPECT_EQ(q.rung(), 5);
  q.interacting(10.0);  // well under: one rung finer
  EXPECT_EQ(q.rung(), 4);
  int refinements = 0;
  while (q.refine()) ++refinements;
  EXPECT_EQ(refinements, 4);
  EXPECT_TRUE(q.full());
  EXPECT_EQ(q.apply(full).step, 0.5);
  EXPECT_EQ(q.apply(full).width, 200);
  q.setTargetMs(0.0);
  EXPECT_EQ(q.targetMs(), 5.0);
}

TEST(EventScript, ParsesEveryEvent) {
  const auto events = parseEventScript(R"([
    {"type": "drag", "from": [1, 2], "to": [30, 40], "steps": 3},
    {"type": "scroll", "dy": -2},
    {"type": "key", "key": "r"},
    {"type": "view", "name": "left"},
    {"type": "target_ms", "value": 30},
    {"type": "idle"},
    {"type": "wait", "seconds": 0.01},
    {"type": "screenshot", "file": "shots/a.png"}])",
                                       "/scripts/s.json");
  ASSERT_EQ(events.size(), 8u);
  EXPECT_EQ(events[0].type, ScriptEvent::Type::Drag);
  EXPECT_EQ(events[0].to, glm::dvec2(30, 40));
  EXPECT_EQ(events[0].steps, 3);
  EXPECT_EQ(events[1].value, -2.0);
  EXPECT_EQ(events[3].text, "left");
  EXPECT_EQ(events[7].text, "/scripts/shots/a.png");
  EXPECT_EQ(events[5].where, "/scripts/s.json:7 (/5)");
}

TEST(EventScript, ErrorsNameTheLine) {
  auto error = [](const std::string& text) {
    return test::errorMessageOf([&] { parseEventScript(text, "s.json"); });
  };
  EXPECT_NE(error("{}").find("an event script is a JSON array"), std::string::npos);
  EXPECT_NE(error("[\n{\"type\": \"jump\"}]").find("s.json:2"), std::string::npos);
  EXPECT_NE(error("[{\"type\": \"jump\"}]").find("unknown event type 'jump'"), std::string::npos);
  EXPECT_NE(error("[{\"type\": \"view\", \"name\": \"front\"}]").find("unknown view 'front'"),
            std::string::npos);
  EXPECT_NE(error("[{\"type\": \"drag\", \"from\": [1, 2]}]").find("needs 'to'"),
            std::string::npos);
  EXPECT_NE(error("[{\"type\": \"key\", \"key\": \"x\"}]").find("unknown key 'x'"),
            std::string::npos);
  EXPECT_NE(error("[{\"type\": \"scroll\", \"dy\": 1, \"dx\": 2}]").find("dx"), std::string::npos);
  EXPECT_NE(error("[{\"type\": \"wait\", \"seconds\": 1e9}]").find("seconds"), std::string::npos);
  EXPECT_NE(error("[{\"type\": ").find("s.json"), std::string::npos);
  EXPECT_NE(test::errorMessageOf([] {
              loadEventScript("/nonexistent/s.json");
            }).find("/nonexistent/s.json"),
            std::string::npos);
}

TEST(ViewerInteraction, DragOrbitsAboutTheTargetAndResetReturns) {
  const Camera home = standardView(kBox, StandardView::Anterior);
  ViewerInteraction ui(home, kBox);
  EXPECT_TRUE(ui.takeChanged());  // the first frame
  ui.move(10, 10);                // not pressed: nothing
  EXPECT_FALSE(ui.takeChanged());
  ui.press(10, 10);
  ui.move(60, 30);
  ui.release();
  EXPECT_TRUE(ui.takeChanged());
  const Camera& c = ui.camera();
  EXPECT_NEAR(glm::length(c.eye - c.target), glm::length(home.eye - home.target), 1e-9);
  EXPECT_GT(glm::length(c.eye - home.eye), 10.0);
  ui.scroll(1.0);
  EXPECT_NEAR(glm::length(ui.camera().eye - ui.camera().target),
              0.9 * glm::length(home.eye - home.target), 1e-9);
  ui.reset();
  EXPECT_EQ(ui.camera().eye, home.eye);
  ui.view(StandardView::Superior);
  EXPECT_GT(ui.camera().eye.z, 0.0);
}

TEST(RecentFiles, NewestFirstAtMostTenAndNeverOverwritesAForeignFile) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("easel-recent-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    RecentFiles r(dir / "recent.json");
    for (int i = 0; i < 12; ++i) EXPECT_EQ(r.add({"file" + std::to_string(i), ""}), "");
    r.add({"file5", ""});
    EXPECT_EQ(r.entries().size(), 10u);
    EXPECT_EQ(r.entries().front().input, "file5");
  }
  RecentFiles again(dir / "recent.json");
  ASSERT_EQ(again.entries().size(), 10u);
  EXPECT_EQ(again.entries()[0].input, "file5");
  EXPECT_EQ(again.entries()[1].input, "file11");
  std::ofstream(dir / "foreign.json") << "my notes";
  std::string warning;
  RecentFiles foreign(dir / "foreign.json", &warning);
  EXPECT_NE(warning.find("foreign.json"), std::string::npos) << warning;
  foreign.add({"x", ""});
  EXPECT_EQ(foreign.entries().front().input, "x");
  std::stringstream kept;
  kept << std::ifstream(dir / "foreign.json").rdbuf();
  EXPECT_EQ(kept.str(), "my notes");
  std::filesystem::remove_all(dir);
}

TEST(SceneLoader, LoadsOffTheCallingThreadReportsFailuresAndCancels) {
  SceneLoader loader([](const OpenRequest& request, const Progress& progress) {
    const std::string& input = request.input;
    if (input == "bad") throw InputError("bad", "is not a study");
    if (input == "slow")
      for (int i = 0; i < 10000; ++i) {
        progress(i / 10000.0, "waiting");
        progress.checkCancel();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    ViewerScene s;
    s.input = input;
    return s;
  });
  auto wait = [&](ViewerScene& scene, std::string& error) {
    for (int i = 0; i < 5000 && !loader.take(scene, error); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  };
  ViewerScene scene;
  std::string error;
  ASSERT_TRUE(loader.start({"good", ""}));
  wait(scene, error);
  EXPECT_EQ(error, "");
  EXPECT_EQ(scene.input, "good");
  ASSERT_TRUE(loader.start({"bad", ""}));
  wait(scene, error);
  EXPECT_EQ(error, "bad: is not a study");
  ASSERT_TRUE(loader.start({"slow", ""}));
  EXPECT_TRUE(loader.busy());
  EXPECT_FALSE(loader.start({"another", ""}));  // one load at a time
  loader.cancel();
  wait(scene, error);
  EXPECT_EQ(error, "cancelled");
  EXPECT_FALSE(loader.busy());
}

}  // namespace
}  // namespace easel
