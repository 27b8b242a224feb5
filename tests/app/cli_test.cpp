// The easel executable as a user runs it: success paths write what they say, and every bad input
// ends with a non-zero exit and a message that names the input and the problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <set>
#include <sstream>

#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "data/io/load_volume.h"
#include "tests/app/cli_run.h"
#include "tests/support/data_root.h"

namespace easel {
namespace {

using test::CliRun;
using test::easel;
using test::scratch;
using test::writeFile;

TEST(Cli, RendersAPhantomToPng) {
  const auto out = scratch("torso.png");
  std::filesystem::remove(out);
  const CliRun r = easel("render phantom:torso -o " + out.string() + " --size 64x48 --step 1");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Image img = readImage(out);
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
}

TEST(Cli, ExplainListsKeyVariantsAndAllocations) {
  const CliRun r = easel("render phantom:vessels -o " + scratch("explain.png").string() +
                      " --size 32x32 --explain --kernel tricubic --shading");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("raycast-tricubic-shaded-skip"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("#define KERNEL_TRICUBIC"), std::string::npos);
  EXPECT_NE(r.output.find("volume voxels"), std::string::npos);
  EXPECT_NE(r.output.find("occupancy"), std::string::npos);
  EXPECT_NE(r.output.find("raycast colour image"), std::string::npos);
}

TEST(Cli, ASingleVolumeWithoutSkippingAllocatesNoOccupancyGrid) {
  const CliRun r = easel("render phantom:vessels -o " + scratch("noskip.png").string() +
                      " --size 32x32 --explain --no-skip");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("occupancy"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("EMPTY_SPACE_SKIPPING"), std::string::npos) << r.output;
}

TEST(Cli, DumpShadersWritesTheAssembledVariant) {
  const auto dir = scratch("shaders");
  std::filesystem::remove_all(dir);
  const CliRun r = easel("render phantom:torso -o " + scratch("dump.png").string() +
                      " --size 16x16 --dump-shaders " + dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream f(dir / "raycast-trilinear-skip.comp");
  ASSERT_TRUE(f.good());
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("#version 450", 0), 0u);
  EXPECT_NE(text.find("#define KERNEL_TRILINEAR"), std::string::npos);
}

TEST(Cli, ReferenceRendererIsSelectable) {
  const CliRun r = easel("render phantom:partial-volume -o " + scratch("ref.png").string() +
                      " --size 24x24 --reference");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("CPU reference"), std::string::npos);
}

TEST(Cli, InfoOfAPhantomPrintsGeometryValuesAndHistogram) {
  const CliRun r = easel("info phantom:torso");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* s : {"dimensions:", "voxel type:", "spacing:", "world bounds:", "orientation:",
                        "value range:", "rescale:", "histogram"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
}

TEST(Cli, InfoHistogramTakesBinsAndScale) {
  const CliRun log = easel("info phantom:torso --bins 8");
  ASSERT_EQ(log.exitCode, 0) << log.output;
  EXPECT_NE(log.output.find("histogram (value, log-scaled bars, 8 bins)"), std::string::npos)
      << log.output;
  const CliRun linear = easel("info phantom:torso --bins 8 --linear");
  ASSERT_EQ(linear.exitCode, 0) << linear.output;
  EXPECT_NE(linear.output.find("linear-scaled bars"), std::string::npos) << linear.output;
  // The same counts either way; only the bars differ.
  EXPECT_NE(log.output, linear.output);
}

TEST(Cli, InfoRegionPrintsTheHistogramOfTheVoxelBox) {
  const CliRun r = easel("info phantom:torso --bins 16 --region 10,20,30,50,60,40");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("region [10, 50) x [20, 60) x [30, 40), 16000 voxels"),
            std::string::npos)
      << r.output;
}

TEST(Cli, InfoJsonHasTheFactsAndTheHistogramEdgesAndCounts) {
  const CliRun r = easel("info phantom:torso --json --bins 12 --region 0,0,0,64,64,64");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["dimensions"], nlohmann::json::array({128, 128, 128}));
  EXPECT_TRUE(j.contains("valueRange"));
  EXPECT_TRUE(j.contains("rescale"));
  const auto& h = j["histogram"];
  const int bins = h["bins"];
  EXPECT_LE(bins, 12);
  ASSERT_EQ(h["edges"].size(), std::size_t(bins) + 1);
  ASSERT_EQ(h["counts"].size(), std::size_t(bins));
  EXPECT_EQ(h["scale"], "log");
  std::uint64_t total = h["nonFinite"];
  for (const auto& c : h["counts"]) total += c.get<std::uint64_t>();
  EXPECT_EQ(total, 128u * 128u * 128u);
  const double lo = h["edges"][0], hi = h["edges"][bins];
  EXPECT_LE(lo, j["valueRange"][0].get<double>());
  EXPECT_GE(hi, j["valueRange"][1].get<double>());

  const auto& region = j["regionHistogram"];
  EXPECT_EQ(region["box"]["max"], nlohmann::json::array({64, 64, 64}));
  EXPECT_EQ(region["edges"], h["edges"]);  // comparable with the global histogram
  std::uint64_t inBox = region["nonFinite"];
  for (const auto& c : region["counts"]) inBox += c.get<std::uint64_t>();
  EXPECT_EQ(inBox, 64u * 64u * 64u);
}

TEST(Cli, ViewerWindowShowsWhatTheHeadlessRendererDraws) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const auto shot = scratch("view.png"), headless = scratch("headless.png");
  const std::string cmd = std::string("xvfb-run -a -s '-screen 0 640x480x24' ") + EASEL_EXE +
                          " view phantom:torso --size 64x64 --screenshot " + shot.string() +
                          " --exit > " + scratch("view.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << scratch("view.log");
  const CliRun h = easel("render phantom:torso --size 64x64 -o " + headless.string());
  ASSERT_EQ(h.exitCode, 0) << h.output;
  const ImageError e = compareImages(readImage(shot), readImage(headless));
  EXPECT_LE(e.maxError, 1.0 / 255.0);
}

// The window driven by a script: a drag (at a 5 ms target, so the ladder goes coarse), then
// idle until full quality, then the screenshot and the session saved as a scene. Rendering
// that scene headless gives the screenshot exactly; the drag changed the picture; the frame
// log shows coarse rungs during the drag and full quality at the end.
TEST(Cli, ScriptedViewerSessionIsReproducedByTheHeadlessRenderer) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  // An "idle" first, then interaction: the first idle must not hold the drag that follows.
  const std::string script = writeFile("session-events.json", R"([
    {"type": "idle"},
    {"type": "target_ms", "value": 5},
    {"type": "drag", "from": [20, 20], "to": [50, 30], "steps": 6},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-session-shot.png"}])");
  const auto scene = scratch("session.json"), headless = scratch("session-headless.png"),
             initial = scratch("session-initial.png"), log = scratch("session.log");
  const std::string cmd = std::string("xvfb-run -a -s '-screen 0 640x480x24' ") + EASEL_EXE +
                          " view phantom:torso --size 64x64 --script " + script +
                          " --frame-log --save-scene " + scene.string() + " --exit > " +
                          log.string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << log;
  std::stringstream frames;
  frames << std::ifstream(log).rdbuf();
  EXPECT_NE(frames.str().find(": step x"), std::string::npos) << frames.str();
  const std::string last = frames.str().substr(frames.str().rfind("frame "));
  EXPECT_EQ(last.find("full"), last.find(": ") + 2) << last;
  const CliRun h = easel("render " + scene.string() + " -o " + headless.string());
  ASSERT_EQ(h.exitCode, 0) << h.output;
  const Image shot = readImage(scratch("session-shot.png"));
  EXPECT_LE(compareImages(shot, readImage(headless)).maxError, 1.0 / 255.0);
  const CliRun i = easel("render phantom:torso --size 64x64 -o " + initial.string());
  ASSERT_EQ(i.exitCode, 0) << i.output;
  EXPECT_GT(compareImages(shot, readImage(initial)).maxError, 0.2);  // the drag turned it
}

// File > Open as a script drives it: an unreadable file is reported and the current scene kept;
// a good one replaces it and joins the recent files.
TEST(Cli, ViewerKeepsTheSceneWhenAFileCannotBeOpened) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const auto corrupt = scratch("open-corrupt.nii");
  std::ofstream(corrupt) << "not a NIfTI file";
  const std::string script = writeFile("open-events.json", R"([
    {"type": "open", "file": "cli-open-corrupt.nii"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-open-after-bad.png"},
    {"type": "open", "file": "phantom:sinus"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-open-after-good.png"}])");
  const auto config = scratch("open-config"), log = scratch("open.log");
  std::filesystem::remove_all(config);
  const std::string cmd = "EASEL_CONFIG_DIR=" + config.string() +
                          " xvfb-run -a -s '-screen 0 640x480x24' " + EASEL_EXE +
                          " view phantom:torso --size 48x48 --script " + script + " --exit > " +
                          log.string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << log;
  std::stringstream out;
  out << std::ifstream(log).rdbuf();
  EXPECT_NE(out.str().find("could not open " + corrupt.string()), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("the current scene is kept"), std::string::npos) << out.str();
  const auto torso = scratch("open-torso.png"), sinus = scratch("open-sinus.png");
  ASSERT_EQ(easel("render phantom:torso --size 48x48 -o " + torso.string()).exitCode, 0);
  ASSERT_EQ(easel("render phantom:sinus --size 48x48 -o " + sinus.string()).exitCode, 0);
  EXPECT_LE(compareImages(readImage(scratch("open-after-bad.png")), readImage(torso)).maxError,
            1.0 / 255.0);
  EXPECT_LE(compareImages(readImage(scratch("open-after-good.png")), readImage(sinus)).maxError,
            1.0 / 255.0);
  std::stringstream recent;
  recent << std::ifstream(config / "recent.json").rdbuf();
  EXPECT_NE(recent.str().find("phantom:sinus"), std::string::npos) << recent.str();
  EXPECT_EQ(recent.str().find("open-corrupt"), std::string::npos) << recent.str();
}

// The window as shown: the ImGui panel over the top left of the frame, the patient axes in the
// lower left, the frame itself elsewhere.
TEST(Cli, ViewerWindowShowsThePanelOverTheFrame) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const std::string script = writeFile("panel-events.json", R"([
    {"type": "idle"},
    {"type": "window_screenshot", "file": "cli-panel-window.png"},
    {"type": "screenshot", "file": "cli-panel-frame.png"}])");
  const auto log = scratch("panel.log");
  const std::string cmd = std::string("xvfb-run -a -s '-screen 0 640x480x24' ") + EASEL_EXE +
                          " view phantom:torso --size 480x400 --script " + script + " --exit > " +
                          log.string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << log;
  const Image window = readImage(scratch("panel-window.png"));
  const Image frame = readImage(scratch("panel-frame.png"));
  ASSERT_EQ(window.width, 480);
  ASSERT_EQ(window.height, 400);
  auto differs = [&](int x, int y) {
    const glm::vec4 a = window.at(x, y), b = frame.at(x, y);
    return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) > 0.1f;
  };
  EXPECT_TRUE(differs(12, 30));     // inside the panel
  EXPECT_FALSE(differs(470, 390));  // the frame, untouched
  int axes = 0;                     // the axes' pixels in the lower left corner
  for (int y = 340; y < 400; ++y)
    for (int x = 0; x < 90; ++x) axes += differs(x, y);
  EXPECT_GT(axes, 20);
}

TEST(Cli, ViewerRefusesABadScriptBeforeOpeningAWindow) {
  const std::string script = writeFile("bad-events.json", "[\n{\"type\": \"jump\"}]");
  const CliRun r = easel("view phantom:torso --script " + script);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find(script + ":2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown event type 'jump'"), std::string::npos) << r.output;
}

TEST(Cli, TransferFunctionFileAndClassificationOptionsReachTheRenderer) {
  // A widget TF file with a 2D gradient arch, drawn analytically and through its 2D table.
  const auto tf = scratch("arch.tf.json");
  std::ofstream(tf) << R"({"format": "easel-transfer-function", "version": 1, "widgets": [
    {"shape": "triangle", "axes": "value-gradient", "apex": 700, "half_width": 300,
     "y": [20, 600], "color": [1, 1, 0.9], "opacity": 0.5, "label": "bone"}]})";
  CliRun r = easel("render phantom:torso --tf " + tf.string() + " --tf-eval analytic -o " +
                   scratch("arch.png").string() + " --size 32x32 --explain");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("analytic-triangle-gradient"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("transfer-function widgets"), std::string::npos) << r.output;
  r = easel("render phantom:torso --tf " + tf.string() + " -o " + scratch("arch2d.png").string() +
            " --size 32x32 --explain");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("table2d-gradient"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2D transfer-function table"), std::string::npos) << r.output;
  r = easel("render phantom:torso --preset ct-bone --classification pre-integrated "
            "--preintegration-size 128 -o " + scratch("pre.png").string() +
            " --size 32x32 --explain");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("pre-integrated"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pre-integration table (128x128)"), std::string::npos) << r.output;
}

// The labels of the live GPU allocations --explain lists, without their size details.
std::set<std::string> allocations(const std::string& explain) {
  std::set<std::string> labels;
  std::istringstream in(explain.substr(explain.find("GPU allocations (live):")));
  static const std::regex row(R"(^\s*\d+ bytes\s+\S+\s+(.*)$)"), detail(R"( \(| \d)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_match(line, m, row)) {
      const std::string label = m[1];
      std::smatch d;
      labels.insert(std::regex_search(label, d, detail) ? label.substr(0, std::size_t(d.position(0)))
                                                        : label);
    }
  return labels;
}

// Only what the scene requires: a plain single-volume frame compiles one variant and holds
// exactly the volume, its skipping grid, the TF table, the output images and the parameters;
// each TF feature swaps in exactly its own objects.
TEST(Cli, EachFrameAllocatesOnlyWhatItsSceneNeeds) {
  const std::string base = "render phantom:torso --size 24x24 --explain -o ";
  const CliRun plain = easel(base + scratch("plain.png").string());
  ASSERT_EQ(plain.exitCode, 0) << plain.output;
  const std::string variants = plain.output.substr(plain.output.find("variants compiled:"));
  EXPECT_EQ(std::count(variants.begin(), variants.begin() + variants.find("GPU allocations"), '\n'),
            2) << plain.output;  // the heading and one variant
  const std::set<std::string> common = {"raycast parameters", "raycast sample counter",
                                        "volume voxels", "raycast colour image",
                                        "raycast depth image"};
  auto with = [&](std::set<std::string> extra) {
    extra.insert(common.begin(), common.end());
    return extra;
  };
  EXPECT_EQ(allocations(plain.output),
            with({"empty-space skipping occupancy", "transfer-function table"}))
      << plain.output;
  const CliRun analytic = easel(base + scratch("analytic.png").string() + " --tf-eval analytic");
  ASSERT_EQ(analytic.exitCode, 0) << analytic.output;
  EXPECT_EQ(allocations(analytic.output),
            with({"empty-space skipping occupancy", "transfer-function widgets",
                  "transfer-function widget points"}))
      << analytic.output;
  const CliRun pre = easel(base + scratch("preint.png").string() + " --classification pre-integrated");
  ASSERT_EQ(pre.exitCode, 0) << pre.output;
  EXPECT_EQ(allocations(pre.output), with({"pre-integration table"})) << pre.output;
}

TEST(Cli, QualityWritesTheLadderCsv) {
  const auto out = scratch("ladder.csv");
  std::filesystem::remove(out);
  const CliRun r = easel("quality phantom:partial-volume --size 16x16 --quick --frames 1 -o " +
                         out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# device: ", 0), 0u) << line;
  std::getline(in, line);
  EXPECT_EQ(line, "knob,setting,ms,rmse,max_error,fraction_over_1_255,pareto,variant");
  int rows = 0, front = 0;
  while (std::getline(in, line)) {
    ++rows;
    front += line.find(",1,raycast-") != std::string::npos;
  }
  EXPECT_GE(rows, 10);
  EXPECT_GE(front, 1);
}

struct BadInput {
  const char* what;
  std::string args;
  std::string mustMention;
};

// Names the case in test listings instead of dumping the struct's bytes.
void PrintTo(const BadInput& b, std::ostream* os) { *os << b.what; }

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, FailsWithAClearMessage) {
  const CliRun r = easel(GetParam().args);
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find(GetParam().mustMention), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}


INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        BadInput{"missing file", "render /nonexistent/study.nii -o /tmp/x.png", "/nonexistent"},
        BadInput{"unknown extension", "info " + writeFile("volume.xyz", "hello"), "volume.xyz"},
        BadInput{"malformed scene", "render " + writeFile("bad.json", "{\"version\": 1,,}") +
                                        " -o /tmp/x.png",
                 "bad.json"},
        BadInput{"unknown preset", "render phantom:torso --preset ct-nonsense -o /tmp/x.png",
                 "ct-nonsense"},
        BadInput{"unknown phantom", "render phantom:dragon -o /tmp/x.png", "dragon"},
        BadInput{"bad size", "render phantom:torso --size 12by12 -o /tmp/x.png", "--size"},
        BadInput{"zero step", "render phantom:torso --step 0 -o /tmp/x.png", "--step"},
        BadInput{"bad kernel", "render phantom:torso --kernel cubic -o /tmp/x.png", "--kernel"},
        BadInput{"no output", "render phantom:torso", "output"},
        BadInput{"budget exceeded",
                 "render phantom:torso --gpu-budget 1 -o " + scratch("budget.png").string(),
                 "budget"},
        BadInput{"several volumes analytic",
                 "render " +
                     writeFile("two.json", R"({"version": 1, "volumes": [{"phantom": "torso"},
                                                {"phantom": "vessels"}]})") +
                     " --tf-eval analytic -o /tmp/x.png",
                 "analytic evaluation is single-volume only"},
        BadInput{"output over the input",
                 "render " + writeFile("in.json", R"({"version": 1, "volumes": [{"phantom": "torso"}]})") +
                     " -o " + scratch("in.json").string(),
                 "refusing"},
        BadInput{"bad backend", "render phantom:torso --backend vulkan -o /tmp/x.png",
                 "vulkan"},
        BadInput{"zero bins", "info phantom:torso --bins 0", "--bins 0: must be 1..1048576"},
        BadInput{"too many bins", "info phantom:torso --bins 2000000", "--bins 2000000"},
        BadInput{"log and linear", "info phantom:torso --log --linear", "contradict"},
        BadInput{"malformed region", "info phantom:torso --region 1,2,3", "x0,y0,z0,x1,y1,z1"},
        BadInput{"region outside", "info phantom:torso --region 0,0,0,129,10,10",
                 "leaves the volume along x"},
        BadInput{"empty region", "info phantom:torso --region 0,0,5,10,10,5", "empty along z"},
        BadInput{"missing tf file", "render phantom:torso --tf /nonexistent/bone.json -o /tmp/x.png",
                 "/nonexistent/bone.json"},
        BadInput{"malformed tf file",
                 "render phantom:torso --tf " +
                     writeFile("bad.tf.json", "{\"version\": 1,\n \"widgets\": [{\"shape\": "
                                              "\"box\", \"values\": [5, 1]}]}") +
                     " -o /tmp/x.png",
                 "bad.tf.json:2: /widgets/0: box: lo > hi (inverted)"},
        BadInput{"tf and preset", "render phantom:torso --tf a.json --preset ct-bone -o /tmp/x.png",
                 "give one"},
        BadInput{"bad tf eval", "render phantom:torso --tf-eval exact -o /tmp/x.png", "--tf-eval"},
        BadInput{"bad classification", "render phantom:torso --classification early -o /tmp/x.png",
                 "--classification"},
        BadInput{"preclassified tricubic",
                 "render phantom:torso --classification pre --kernel tricubic -o /tmp/x.png",
                 "no cubic form"},
        BadInput{"table too small", "render phantom:torso --tf-table-size 1 -o /tmp/x.png",
                 "--tf-table-size 1"}),
    [](const auto& p) {
      std::string n = p.param.what;
      for (char& ch : n)
        if (ch == ' ') ch = '_';
      return n;
    });

}  // namespace
}  // namespace easel

namespace easel {
namespace {

using test::CliRun;
using test::easel;
using test::scratch;
using test::writeFile;

std::string fusedScene() { return (test::sourceRoot() / "scenes/fused-phantoms.json").string(); }

TEST(CliFusion, FusedSceneRendersInEveryModeAndMatchesTheReference) {
  std::map<std::string, Image> images;
  for (const std::string mode : {"bsp", "brute-force", "image", "reference"}) {
    const auto out = scratch("fused-" + mode + ".png");
    const std::string how = mode == "reference" ? "--reference" : "--fusion " + mode;
    const CliRun r = easel("render " + fusedScene() + " --size 48x48 -o " + out.string() + " " + how);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    images[mode] = readImage(out);
  }
  EXPECT_LE(compareImages(images["bsp"], images["reference"]).maxError, 1.0 / 255.0);
  EXPECT_LE(compareImages(images["brute-force"], images["reference"]).maxError, 1.0 / 255.0);
  const CliRun r = easel("render " + fusedScene() + " --size 32x32 --explain -o " +
                         scratch("fused-explain.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("fused-trilinear-2v-m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("#define FUSION_COMBO_0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("BSP: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("visible index box"), std::string::npos) << r.output;
  EXPECT_NE(easel("render " + fusedScene() + " --fusion nope -o x.png").exitCode, 0);
}

TEST(CliFusion, OpaqueMeshesFusedTranslucentOnesThroughTheABuffer) {
  const auto obj = scratch("plate.obj");
  std::ofstream(obj) << "v -40 -60 -40\nv 40 -60 -40\nv 40 -60 40\nv -40 -60 40\nf 1 2 3\nf 1 3 4\n";
  auto scene = [&](double alpha) {
    const auto p = scratch("mesh-scene-" + std::to_string(int(alpha * 10)) + ".json");
    std::ofstream(p) << R"({"version": 1, "volumes": [
      {"phantom": "torso", "dims": [32, 32, 32], "spacing": [6, 6, 6]},
      {"phantom": "vessels", "dims": [32, 32, 32], "spacing": [1, 1, 1], "weight": 0.5}],
      "meshes": [{"file": ")" << obj.string() << R"(", "color": [0.2, 0.8, 0.3, )" << alpha
                     << "]}]}";
    return p.string();
  };
  CliRun r = easel("render " + scene(1.0) + " --size 32x32 -o " + scratch("mesh.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("-meshes"), std::string::npos) << r.output;
  r = easel("render " + scene(0.5) + " --size 32x32 -o " + scratch("mesh-t.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("abuffer-ppao+ppdp"), std::string::npos) << r.output;
}

TEST(CliFusion, ViewerShowsFusedScenes) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const auto shot = scratch("fused-view.png"), headless = scratch("fused-headless.png");
  const std::string cmd = std::string("xvfb-run -a -s '-screen 0 640x480x24' ") + EASEL_EXE +
                          " view " + fusedScene() + " --size 48x48 --screenshot " + shot.string() +
                          " --exit > " + scratch("fused-view.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << scratch("fused-view.log");
  const CliRun h = easel("render " + fusedScene() + " --size 48x48 -o " + headless.string());
  ASSERT_EQ(h.exitCode, 0) << h.output;
  EXPECT_LE(compareImages(readImage(shot), readImage(headless)).maxError, 1.0 / 255.0);
}

// Spatial conditions from the command line and from a scene's TF file.
std::string pocketScene() { return (test::sourceRoot() / "scenes/air-pockets.json").string(); }

TEST(CliConditions, RulesRenderAndExplainTheirMetaData) {
  CliRun r = easel("render " + pocketScene() + " --size 32x32 --explain -o " +
                   scratch("pockets.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("-rules1-nmd1-opacity"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("neighbourhood meta-data: blood over 32x32x32 blocks"),
            std::string::npos) << r.output;
  r = easel("render phantom:air-pockets --tf " +
            (test::sourceRoot() / "scenes/tf/air-near-blood.json").string() +
            " --size 32x32 --rule 'air not near blood' --rule-mode both --nmd-block 4 --explain" +
            " -o " +
            scratch("pockets-cli.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("-both"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("blocks of 4^3 voxels"), std::string::npos) << r.output;
}

TEST(CliConditions, BadRulesAndOptionsAreClearErrors) {
  const std::string out = " --size 32x32 -o " + scratch("pockets-bad.png").string();
  CliRun r = easel("render " + pocketScene() + " --rule 'air nera blood'" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--rule"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("column"), std::string::npos) << r.output;
  r = easel("render phantom:torso --rule-mode saturation" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("no rules (give --rule)"), std::string::npos) << r.output;
  r = easel("render " + pocketScene() + " --nmd-block 7" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("must be even"), std::string::npos) << r.output;
  r = easel("render " + fusedScene() + " --rule 'air near blood'" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("fused renderer"), std::string::npos) << r.output;
  r = easel("render " + pocketScene() + " --classification pre" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("classification \"post\""), std::string::npos) << r.output;
}

// Boundary-aware reconstruction from a scene and from the command line.
std::string sinusScene() { return (test::sourceRoot() / "scenes/sinus.json").string(); }

TEST(CliBoundaryAware, RendersAndExplainsItsFeatures) {
  CliRun r = easel("render " + sinusScene() + " --size 32x32 --explain -o " +
                   scratch("sinus.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("-boundary2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("boundary-aware reconstruction: 2 features (bone, soft-tissue)"),
            std::string::npos) << r.output;
  r = easel("render " + sinusScene() + " --size 32x32 --reconstruction standard --explain -o " +
            scratch("sinus-standard.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("boundary"), std::string::npos) << r.output;
  r = easel("render phantom:sinus --tf " +
            (test::sourceRoot() / "scenes/tf/soft-tissue-shell.json").string() +
            " --size 32x32 --reconstruction boundary-aware --wide-kernel tent --explain -o " +
            scratch("sinus-tent.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("-boundary2-tent"), std::string::npos) << r.output;
  // The default CT function labels its bone widget: one feature.
  r = easel("render phantom:torso --size 32x32 --reconstruction boundary-aware -o " +
            scratch("torso-boundary.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("-boundary1"), std::string::npos) << r.output;
}

TEST(CliBoundaryAware, BadOptionsAndCombinationsAreClearErrors) {
  const std::string out = " --size 32x32 -o " + scratch("sinus-bad.png").string();
  CliRun r = easel("render " + sinusScene() + " --reconstruction boundary" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("expected standard or boundary-aware"), std::string::npos) << r.output;
  r = easel("render " + sinusScene() + " --wide-sigma 9" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("sigma"), std::string::npos) << r.output;
  r = easel("render " + sinusScene() + " --classification pre" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("classification \"post\""), std::string::npos) << r.output;
  r = easel("render " + fusedScene() + " --reconstruction boundary-aware" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("single-volume only"), std::string::npos) << r.output;
}

// Local vessel shifts: the two commands, the render options, the cache, and their errors. The
// cache goes to the test's scratch folder, never the user's.
struct CliVessels : ::testing::Test {
  // One folder per test: CTest runs the tests of this suite in parallel processes, and one
  // test's SetUp must not empty the cache another is reading.
  void SetUp() override {
    const auto dir = scratch(std::string("vessel-cache-") +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir);
    ::setenv("EASEL_CACHE_DIR", dir.c_str(), 1);
  }
  void TearDown() override { ::unsetenv("EASEL_CACHE_DIR"); }
  // A small vessel tree with the narrow widget and a vessel_shift block.
  static std::string scene() {
    const std::string tf = (test::sourceRoot() / "scenes/tf/vessels-narrow.json").string();
    // Per test too: a scene rewritten while another test's easel reads it could read empty.
    const std::string name = std::string("vessels-shift-") +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                             ".json";
    return writeFile(name, R"({"version": 1, "volumes": [{"phantom": "vessels",
      "dims": [48, 48, 48], "spacing": [1.5, 1.5, 1.5], "transfer_function": "narrow",
      "vessel_shift": {"widget": "contrast", "tuning": {"max_diameter": 12}}}],
      "transfer_functions": {"narrow": {"file": ")" + tf + R"("}}, "output": "x.png"})");
  }
};

TEST_F(CliVessels, VesselnessWritesAVolume) {
  const auto out = scratch("vesselness.nii.gz");
  std::filesystem::remove(out);
  CliRun r = easel("vesselness phantom:vessels --scales 2 --sigma1 1 -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("vesselness (sato-itk, bright, sigma 1.00 mm x 2 scales) of 128x128x128"),
            std::string::npos) << r.output;
  const Volume v = loadVolume(out);
  EXPECT_EQ(v.dims(), (std::array<int, 3>{128, 128, 128}));
  EXPECT_EQ(v.type(), VoxelType::F32);
  EXPECT_GT(v.valueRange().max, 0.0);  // the vessels respond
  EXPECT_GE(v.valueRange().min, 0.0);  // Sato's measure is never negative
  // Never over its input.
  r = easel("vesselness " + out.string() + " -o " + out.string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("own input"), std::string::npos) << r.output;
  r = easel("vesselness phantom:vessels --measure frangi -o " + out.string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--measure 'frangi' is not sato-itk or sato-gamma"), std::string::npos)
      << r.output;
}

TEST_F(CliVessels, TuneCacheAndRenderWithTheField) {
  const auto field = scratch("shift.nii.gz");
  std::filesystem::remove(field);
  CliRun r = easel("tune-vessels " + scene() + " --explain -o " + field.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("miss (missing), tuned now"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tuning: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("vessel shifts: searching"), std::string::npos) << r.output;  // progress
  const Volume shift = loadVolume(field);
  EXPECT_EQ(shift.dims(), (std::array<int, 3>{24, 24, 24}));  // the search's coarse lattice
  EXPECT_GT(shift.valueRange().max, 50.0);
  // The second run reads the cache.
  r = easel("render " + scene() + " --size 32x32 --explain -o " + scratch("shifted.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find(": hit"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("-shifted"), std::string::npos) << r.output;
  // A field given on the command line, at half strength and coloured.
  r = easel("render " + scene() + " --size 32x32 --explain --vessel-strength 0.5 --colour-by-shift "
            "--shift-field " + field.string() + " -o " + scratch("coloured.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("-shifted-colour"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("field read from " + field.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("strength 0.50"), std::string::npos) << r.output;
  // Strength 0: the plain function's variant.
  r = easel("render " + scene() + " --size 32x32 --explain --vessel-strength 0 -o " +
            scratch("plain.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("-shifted"), std::string::npos) << r.output;
}

TEST_F(CliVessels, BadOptionsAndCombinationsAreClearErrors) {
  const std::string out = " --size 32x32 -o " + scratch("vessels-bad.png").string();
  CliRun r = easel("render phantom:vessels --vessel-strength 0.5" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("need a vessel widget: give --vessel-widget LABEL"), std::string::npos)
      << r.output;
  r = easel("render phantom:vessels --vessel-widget blood" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("no drawn widget labelled 'blood' to shift"), std::string::npos)
      << r.output;
  r = easel("render " + scene() + " --vessel-strength 1.5" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("strength 1.5 must lie in [0, 1]"), std::string::npos) << r.output;
  r = easel("render " + scene() + " --shift-field /nonexistent/shift.nii.gz" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("/nonexistent/shift.nii.gz"), std::string::npos) << r.output;
  r = easel("render " + scene() + " --classification pre" + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("classification \"post\""), std::string::npos) << r.output;
  r = easel("tune-vessels phantom:vessels -o " + scratch("none.nii.gz").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("nothing to tune"), std::string::npos) << r.output;
  // A fused scene is refused before anything is loaded, not drawn without its shifts.
  const std::string fused = writeFile("fused-shift.json", R"({"version": 1, "volumes": [
      {"phantom": "vessels", "vessel_shift": {"widget": "contrast"}},
      {"phantom": "torso"}], "output": "x.png"})");
  r = easel("render " + fused + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("vessel shifts are drawn by the single-volume renderer"),
            std::string::npos) << r.output;
}

}  // namespace
}  // namespace easel
