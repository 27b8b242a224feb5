// Two-channel rendering benchmark (docs/dual-energy.md, docs/benchmarks.md): what reading a
// second channel costs per frame, and which GPU layout pays less, on the dual-energy phantom
// (and the stroke T2/FLAIR pair when the shared data is there). Per case, one row per variant:
//  - one-channel-1d: the 80 kV channel alone through the best single-energy 1D function (the
//    baseline: what a single-energy study costs);
//  - value-gradient-2d: one channel through a 2D table over (value, gradient magnitude): the
//    other way to a 2D function, six extra fetches per sample;
//  - two-channel-packed / -separate: both channels through the 2D table over the channels, from
//    one RG texture or from two R textures;
//  - two-channel-analytic: the same widgets evaluated per sample (no table).
// Every variant samples every lattice point (no empty-space skipping, no early termination), so
// the times compare the cost per sample, not what each function leaves transparent.
// Each row: gpu_median_ms (renderer/quality/quality_ladder.h timeFrames), its ratio to the
// baseline, and for the two-channel rows the image error against the analytic frame (the 2D
// table's discretisation). Unshaded and shaded. One JSON document on stdout, a table on stderr.
//
//   easel_bench_channels [--size 256] [--volume 128] [--frames 5] [--cases dect,stroke] [--smoke]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "data/channels.h"
#include "data/phantom/phantom.h"
#include "renderer/frame_setup.h"
#include "renderer/gl/context.h"
#include "renderer/quality/quality_ladder.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_options.h"
#include "tests/support/data_root.h"
#include "tf/tf_file.h"

namespace easel::bench {
namespace {

struct Study {
  std::string name;
  Volume volume;                 // two channels
  TransferFunction oneChannel;   // over channel 0
  TransferFunction twoChannels;  // over both
};

// The value-gradient variant: the 1D function's widgets as 2D rectangles over (value, |g|)
// covering every gradient, so it draws what the 1D function draws, through a 2D table.
TransferFunction overGradient(const TransferFunction& oneChannel) {
  std::vector<Widget> widgets;
  for (const Widget& w : oneChannel.widgets()) {
    const glm::dvec2 k = w.keyRange();
    Widget r = w;
    r.shape = WidgetShape::Rectangle;
    r.axes = WidgetAxes::ValueGradient;
    r.p = {k.x, k.y, 0.0, 1e4};
    r.opacityPoints.clear();
    r.colourPoints.clear();
    widgets.push_back(r);
  }
  return TransferFunction(widgets, oneChannel.combineRule(), "value-gradient");
}

Study dectStudy(int volumeSize) {
  PhantomOptions o;
  o.dims = {volumeSize, volumeSize, volumeSize / 2};
  o.seed = 3;
  o.noiseHU = 10;
  const std::filesystem::path tf = test::sourceRoot() / "scenes/tf";
  return {"dect", makePhantom("dual-energy", o),
          loadTransferFunction(tf / "dect-iodine-bone-80kv.json"),
          loadTransferFunction(tf / "dect-iodine-bone-2d.json")};
}

std::optional<Study> strokeStudy() {
  const std::filesystem::path scene = test::sourceRoot() / "scenes/stroke-t2-flair.json";
  const std::filesystem::path data = test::dataRoot() / "mr-multicontrast-stroke";
  if (!std::filesystem::exists(data)) {
    if (test::runningInCi()) throw Error("CI=true but " + data.string() + " is missing");
    std::fprintf(stderr, "stroke: skipped, %s not found (set EASEL_DATA_DIR)\n",
                 data.string().c_str());
    return std::nullopt;
  }
  Scene s = sceneForInput(scene.string());
  for (ChannelEntry& c : s.volumes[0].channels)
    c.file = (data / std::filesystem::path(c.file).filename()).string();
  Frame f = prepareFrame(s);
  // The T2 channel alone, through a ramp over its upper range, is the single-channel baseline.
  Widget ramp;
  ramp.shape = WidgetShape::Ramp;
  ramp.p = {150.0, 400.0, 0.0, 0.0};
  ramp.opacity = 0.05;
  return Study{"stroke", *f.volume, TransferFunction({ramp}, CombineRule::MaxOpacity, "t2-ramp"),
               f.transferFunction};
}

void benchStudy(const BenchOptions& o, const Study& s, GpuRaycaster& gpu, const std::string& device,
                nlohmann::json& rows, nlohmann::json& ratios) {
  const Volume first = selectChannels(s.volume, {0});
  for (bool shading : {false, true}) {
    auto job = [&](const Volume& v, const TransferFunction& tf, ChannelLayout layout,
                   TfEvaluation evaluation) {
      RenderJob j;
      j.volume = &v;
      j.settings.width = j.settings.height = o.size;
      j.settings.shading = shading;
      j.settings.channelLayout = layout;
      j.settings.tfEvaluation = evaluation;
      // Every variant samples every lattice point of every ray: the functions differ in what
      // they make transparent, and skipping or early termination would time that instead of
      // the cost of a sample.
      j.settings.emptySpaceSkipping = false;
      j.settings.earlyTermination = 1.0;
      setTransferFunction(j, tf);
      j.opacityUnitDistance = tf.opacityUnitDistance;
      j.camera = Camera::framing(v.worldBounds(), {0.0, 1.0, -0.7}, {0.0, 0.0, 1.0}, 30.0);
      return j;
    };
    const RenderJob analyticJob =
        job(s.volume, s.twoChannels, ChannelLayout::Packed, TfEvaluation::Analytic);
    for (int w = 0; w < o.warmup; ++w) gpu.render(analyticJob);
    const TimedFrame analytic = timeFrames(gpu, analyticJob, o.frames);
    struct Variant {
      const char* name;
      RenderJob job;
    };
    const std::vector<Variant> variants = {
        {"one-channel-1d", job(first, s.oneChannel, ChannelLayout::Packed, TfEvaluation::Table)},
        {"value-gradient-2d",
         job(first, overGradient(s.oneChannel), ChannelLayout::Packed, TfEvaluation::Table)},
        {"two-channel-packed",
         job(s.volume, s.twoChannels, ChannelLayout::Packed, TfEvaluation::Table)},
        {"two-channel-separate",
         job(s.volume, s.twoChannels, ChannelLayout::Separate, TfEvaluation::Table)},
        {"two-channel-analytic", analyticJob}};
    double baseline = 0.0;
    for (const Variant& v : variants) {
      for (int w = 0; w < o.warmup; ++w) gpu.render(v.job);
      const TimedFrame t = std::string(v.name) == "two-channel-analytic"
                               ? analytic
                               : timeFrames(gpu, v.job, o.frames);
      if (baseline == 0.0) baseline = t.milliseconds;
      nlohmann::json row = {{"bench", "channels"},
                            {"case", s.name},
                            {"volume", s.volume.dims()},
                            {"size", o.size},
                            {"shading", shading},
                            {"variant_name", v.name},
                            {"gpu_median_ms", t.milliseconds},
                            {"over_one_channel", t.milliseconds / baseline},
                            {"variant", t.variant},
                            {"device", device}};
      const bool twoChannel = std::string(v.name).rfind("two-channel", 0) == 0;
      if (twoChannel) {
        const ImageError e = compareImages(t.image, analytic.image);
        row["rmse_vs_analytic"] = e.rmse;
        row["max_error_vs_analytic"] = e.maxError;
        ratios.push_back({{"case", s.name},
                          {"shading", shading},
                          {"variant_name", v.name},
                          {"over_one_channel", t.milliseconds / baseline}});
      }
      rows.push_back(row);
      std::fprintf(stderr, "%-7s %-7s %-22s %10.1f %8.2f\n", s.name.c_str(),
                   shading ? "shaded" : "flat", v.name, t.milliseconds, t.milliseconds / baseline);
    }
  }
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Easel two-channel rendering: the cost of the second channel and the GPU layout"};
  BenchOptions o;
  o.size = 256;
  int volumeSize = 128;
  addBenchOptions(app, o, "dect,stroke", "dect (procedural), stroke (shared data)",
                  "easel-bench-channels");
  app.add_option("--volume", volumeSize, "Dual-energy phantom edge length in voxels (1 mm)");
  CLI11_PARSE(app, argc, argv);
  applySmoke(o);
  if (o.smoke) volumeSize = 32;
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::fprintf(stderr, "LP_NUM_THREADS=%s, %u hardware threads\n", threads ? threads : "",
               std::thread::hardware_concurrency());
  auto ctx = gl::createHeadlessContext();
  const std::string device = ctx->description();
  GpuRaycaster gpu;
  std::fprintf(stderr, "%-7s %-7s %-22s %10s %8s\n", "case", "shading", "variant", "gpu ms",
               "ratio");
  nlohmann::json rows = nlohmann::json::array(), ratios = nlohmann::json::array();
  auto wanted = [&](const std::string& n) {
    return ("," + o.cases + ",").find("," + n + ",") != std::string::npos;
  };
  if (wanted("dect")) benchStudy(o, dectStudy(volumeSize), gpu, device, rows, ratios);
  if (wanted("stroke"))
    if (const auto s = strokeStudy()) benchStudy(o, *s, gpu, device, rows, ratios);
  const nlohmann::json doc = {
      {"bench", "channels"}, {"device", device}, {"lp_num_threads", threads ? threads : ""},
      {"frames", o.frames},  {"rows", rows},     {"ratios", ratios}};
  std::printf("%s\n", doc.dump(2).c_str());
  return 0;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_channels", easel::bench::run, argc, argv);
}
