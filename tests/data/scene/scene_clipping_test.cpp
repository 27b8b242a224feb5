// Crop box and clip planes in scene files: parsed, written back unchanged, and refused with the
// entry's JSON pointer and line when malformed; the model's own checks and ray interval.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "data/scene/scene.h"
#include "tests/data/scene/scene_test_util.h"

namespace easel {
namespace {

std::string withRender(const std::string& body) {
  return "{\n  \"version\": 1,\n  \"volumes\": [{\"phantom\": \"torso\"}],\n  \"render\": {\n" +
         body + "\n  }\n}\n";
}

const std::string kClipped = withRender(
    "    \"crop_box\": {\"min\": [-10.5, -20, 0.125], \"max\": [10.5, 20, 30.333333333333332]},\n"
    "    \"clip_planes\": [{\"point\": [0, 1, 2], \"normal\": [0, 0, -1]},\n"
    "                    {\"point\": [1e-7, -3, 4.5], \"normal\": [0.1, 0.7, 0.3]}]");

TEST(SceneClipping, CropBoxAndPlanesAreParsed) {
  const Scene s = parseScene(kClipped, "clip.json");
  const Clipping& c = s.render.clipping;
  ASSERT_TRUE(c.cropBox.has_value());
  EXPECT_EQ(c.cropBox->min, glm::dvec3(-10.5, -20.0, 0.125));
  EXPECT_EQ(c.cropBox->max, glm::dvec3(10.5, 20.0, 30.333333333333332));
  ASSERT_EQ(c.planes.size(), 2u);
  EXPECT_EQ(c.planes[0].point, glm::dvec3(0.0, 1.0, 2.0));
  EXPECT_EQ(c.planes[0].normal, glm::dvec3(0.0, 0.0, -1.0));
  EXPECT_EQ(c.planes[1].normal, glm::dvec3(0.1, 0.7, 0.3));
  EXPECT_TRUE(c.active());
}

TEST(SceneClipping, AbsentKeysMeanNoClipping) {
  const Scene s = parseScene(withRender("    \"step\": 0.5"), "plain.json");
  EXPECT_FALSE(s.render.clipping.active());
  EXPECT_EQ(sceneToJson(s).find("crop_box"), std::string::npos);
  EXPECT_EQ(sceneToJson(s).find("clip_planes"), std::string::npos);
}

TEST(SceneClipping, RoundTripsExactlyAndWritingIsAFixedPoint) {
  const Scene a = parseScene(kClipped, "clip.json");
  const std::string text = sceneToJson(a);
  const Scene b = parseScene(text, "clip.json");
  EXPECT_EQ(sceneDifference(a, b), "");
  EXPECT_EQ(b.render.clipping, a.render.clipping);
  EXPECT_EQ(sceneToJson(b), text);
}

TEST(SceneClipping, DifferenceNamesTheClippingKeys) {
  const Scene a = parseScene(kClipped, "clip.json");
  Scene b = a;
  b.render.clipping.cropBox->max.x = 11.0;
  EXPECT_EQ(sceneDifference(a, b), "render.crop_box");
  b = a;
  b.render.clipping.planes.pop_back();
  EXPECT_EQ(sceneDifference(a, b), "render.clip_planes");
}

struct Bad {
  std::string body, pointer, lineMarker, fragment;
};

TEST(SceneClipping, MalformedEntriesNameTheirPointerAndLine) {
  const std::vector<Bad> cases = {
      {"    \"crop_box\": {\"min\": [0, 5, 0],\n      \"max\": [1, 3, 1]}", "/render/crop_box",
       "\"crop_box\"", "min[1] = 5 > max[1] = 3"},
      {"    \"crop_box\": {\"min\": [0, 0, 0]}", "/render/crop_box", "\"crop_box\"",
       "needs 'min' and 'max'"},
      {"    \"crop_box\": {\"min\": [0, 0], \"max\": [1, 1, 1]}", "/render/crop_box/min",
       "\"crop_box\"", ""},
      {"    \"crop_box\": {\"min\": [0, 0, 0], \"max\": [1, 1, 1], \"mx\": 1}",
       "/render/crop_box/mx", "\"crop_box\"", "unknown key 'mx'"},
      {"    \"crop_box\": {\"min\": [0, 0, 0], \"max\": [1e9, 1, 1]}", "/render/crop_box/max/0",
       "\"crop_box\"", ""},
      {"    \"clip_planes\": [\n      {\"point\": [0, 0, 0], \"normal\": [0, 0, 1]},\n"
       "      {\"point\": [0, 0, 0], \"normal\": [0, 0, 0]}]",
       "/render/clip_planes/1/normal", "\"normal\": [0, 0, 0]", "zero length"},
      {"    \"clip_planes\": [{\"point\": [0, 0, 0]}]", "/render/clip_planes/0",
       "\"clip_planes\"", "needs 'point' and 'normal'"},
      {"    \"clip_planes\": {\"point\": [0, 0, 0], \"normal\": [0, 0, 1]}",
       "/render/clip_planes", "\"clip_planes\"", "expected an array"},
      {"    \"clip_planes\": [{\"point\": [0, 0, 0], \"normal\": [0, 0, 1]},\n"
       "      {\"point\": [0, 0, 0], \"normal\": [0, 0, 1]},\n"
       "      {\"point\": [0, 0, 0], \"normal\": [0, 0, 1]},\n"
       "      {\"point\": [0, 0, 0], \"normal\": [0, 0, 1]},\n"
       "      {\"point\": [0, 0, 0], \"normal\": [0, 0, 1]}]",
       "/render/clip_planes", "\"clip_planes\"", "5 planes, at most 4"},
      {"    \"clip_planes\": [{\"point\": [0, \"a\", 0], \"normal\": [0, 0, 1]}]",
       "/render/clip_planes/0/point/1", "\"clip_planes\"", ""},
  };
  for (const Bad& c : cases) {
    const std::string text = withRender(c.body);
    try {
      parseScene(text, "bad.json");
      ADD_FAILURE() << "accepted: " << c.body;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.pointer(), c.pointer) << e.what();
      EXPECT_EQ(e.line(), test::lineOf(text, c.lineMarker)) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    }
  }
}

TEST(Clipping, ProblemsNameTheEntry) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Clipping c;
  EXPECT_EQ(c.problem(), "");
  c.cropBox = CropBox{{0, 0, 0}, {1, 1, nan}};
  EXPECT_NE(c.problem().find("crop_box: coordinates must be finite"), std::string::npos);
  c.cropBox = CropBox{{0, 2, 0}, {1, 1, 1}};
  EXPECT_NE(c.problem().find("crop_box: min[1] = 2 > max[1] = 1"), std::string::npos);
  c.cropBox = CropBox{{0, 0, 0}, {0, 0, 0}};  // a flat box keeps a plane: allowed
  EXPECT_EQ(c.problem(), "");
  c.planes = {{{0, 0, 0}, {0, 0, 1}}, {{inf, 0, 0}, {0, 0, 1}}};
  EXPECT_NE(c.problem().find("clip_planes[1]: point and normal must be finite"),
            std::string::npos);
  c.planes = {{{0, 0, 0}, {0, 0, 1}}, {{0, 0, 0}, {0, 0, 0}}};
  EXPECT_NE(c.problem().find("clip_planes[1]: the normal has zero length"), std::string::npos);
  c.planes.assign(5, ClipPlane{});
  EXPECT_NE(c.problem().find("5 planes, at most 4"), std::string::npos);
  try {
    c.validate("--clip-plane");
    ADD_FAILURE() << "validate accepted 5 planes";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--clip-plane: clip_planes: 5 planes", 0), 0u)
        << e.what();
  }
}

TEST(Clipping, IntervalIsTheIntersectionOfSlabsAndHalfLines) {
  Clipping c;
  const glm::dvec3 o(-10.0, 0.5, 0.5), d(1.0, 0.0, 0.0);
  ClipInterval i = clipInterval(c, o, d, 0.0, 100.0);
  EXPECT_EQ(i.t0, 0.0);
  EXPECT_EQ(i.t1, 100.0);
  c.cropBox = CropBox{{-2, 0, 0}, {3, 1, 1}};
  i = clipInterval(c, o, d, 0.0, 100.0);
  EXPECT_EQ(i.t0, 8.0);
  EXPECT_EQ(i.t1, 13.0);
  c.planes = {{{1.0, 0, 0}, {-2.0, 0, 0}}};  // keep x <= 1 (the normal need not be unit)
  i = clipInterval(c, o, d, 0.0, 100.0);
  EXPECT_EQ(i.t0, 8.0);
  EXPECT_EQ(i.t1, 11.0);
  c.planes.push_back({{5.0, 0, 0}, {1.0, 0, 0}});  // and x >= 5: nothing left
  EXPECT_TRUE(clipInterval(c, o, d, 0.0, 100.0).empty());
  // Parallel to a plane: all or nothing; on the plane counts as kept (closed half-space).
  Clipping p;
  p.planes = {{{0, 0.5, 0}, {0, 1, 0}}};
  EXPECT_FALSE(clipInterval(p, o, d, 0.0, 100.0).empty());
  p.planes = {{{0, 0.6, 0}, {0, 1, 0}}};
  EXPECT_TRUE(clipInterval(p, o, d, 0.0, 100.0).empty());
  // On a crop box face, parallel to it: kept (closed box).
  Clipping b;
  b.cropBox = CropBox{{-5, 0.5, 0}, {5, 2, 1}};
  EXPECT_FALSE(clipInterval(b, o, d, 0.0, 100.0).empty());
}

}  // namespace
}  // namespace easel
