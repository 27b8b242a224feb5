// Transfer-function accuracy/cost benchmark: what each way of classifying costs and how far it
// is from the exact answer, measured on the same frames.
//  - "lut" rows: the baked table at 256/1024/4096 entries against analytic evaluation of the
//    widgets: the function's own error (dense sampling, CPU) and the image error against the
//    CPU reference with analytic evaluation, and the GPU cost of each.
//  - "integration" rows: post-classification, pre-integration and pre-classification at the
//    same coarse step against a fine-step analytic reference, with their GPU cost (and the
//    pre-integration table's build time).
// One JSON object per row on stdout, a table on stderr.
//
//   easel_bench_tf [--size 256] [--frames 5] [--smoke]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/frame_setup.h"
#include "renderer/gl/context.h"
#include "renderer/quality/quality_ladder.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/bench/bench_main.h"
#include "tf/preintegration.h"
#include "tf/presets.h"
#include "tests/bench/bench_timing.h"

namespace easel::bench {
namespace {

// Sharp features a table must resolve: a 10 HU box (a contrast rim) and a narrow Gaussian.
TransferFunction sharpTf() {
  Widget soft;
  soft.shape = WidgetShape::Trapezoid;
  soft.p = {-100, 0, 60, 120};
  soft.colour = {0.8, 0.5, 0.4};
  soft.opacity = 0.03;
  soft.label = "soft-tissue";
  Widget rim;
  rim.shape = WidgetShape::Box;
  rim.p = {290, 300, 0, 0};
  rim.colour = {0.9, 0.2, 0.2};
  rim.opacity = 0.6;
  rim.label = "contrast";
  Widget bone;
  bone.shape = WidgetShape::Gaussian;
  bone.p = {700, 15, 0, 0};
  bone.colour = {1.0, 1.0, 0.9};
  bone.opacity = 0.8;
  bone.label = "bone";
  return TransferFunction({soft, rim, bone}, CombineRule::MaxOpacity, "sharp");
}

// Largest difference of opacity and of opacity-weighted colour between table and function.
nlohmann::json functionError(const TransferFunction& tf, const TfLut& lut) {
  const glm::dvec2 d = tf.valueDomain();
  double maxA = 0.0, maxC = 0.0, sumA2 = 0.0;
  const int n = 200001;
  for (int i = 0; i < n; ++i) {
    const double v = d.x + (d.y - d.x) * i / (n - 1);
    const glm::dvec4 e = tf.evaluate(v), t = lut.sample(v);
    const double da = std::abs(e.a - t.a);
    maxA = std::max(maxA, da);
    sumA2 += da * da;
    for (int c = 0; c < 3; ++c) maxC = std::max(maxC, std::abs(e[c] * e.a - t[c] * t.a));
  }
  return {{"max_opacity_error", maxA},
          {"rms_opacity_error", std::sqrt(sumA2 / n)},
          {"max_weighted_colour_error", maxC}};
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Easel transfer-function accuracy and cost"};
  int size = 256, frames = 5;
  bool smoke = false;
  app.add_option("--size", size, "Image width and height");
  app.add_option("--frames", frames, "Timed frames per variant");
  app.add_flag("--smoke", smoke, "Tiny images, one frame (CI's bench-smoke)");
  CLI11_PARSE(app, argc, argv);
  if (smoke) {
    size = 32;
    frames = 1;
  }
  auto ctx = gl::createHeadlessContext();
  GpuRaycaster gpu;
  const char* threads = std::getenv("LP_NUM_THREADS");
  const std::string device = ctx->description();
  std::fprintf(stderr, "device: %s, LP_NUM_THREADS=%s\n", device.c_str(), threads ? threads : "");

  Scene scene;
  VolumeEntry e;
  e.phantom = "torso";
  if (smoke) e.phantomOptions.dims = {48, 48, 48};
  scene.volumes.push_back(e);
  scene.render.width = scene.render.height = size;
  Frame frame = prepareFrame(scene);

  // --- table resolution against analytic evaluation ---
  std::fprintf(stderr, "%-15s %-9s %12s %12s %10s %10s\n", "tf", "eval", "max |da|", "image rmse",
               "image max", "gpu ms");
  for (const std::string& name : {std::string("ct-vessels"), std::string("sharp")}) {
    const TransferFunction tf = name == "sharp" ? sharpTf() : presetTransferFunction(name);
    RenderJob job = frame.job;
    job.settings.step = 0.5;
    job.settings.tfEvaluation = TfEvaluation::Analytic;
    setTransferFunction(job, tf);
    const Image truth = renderReference(job);
    const TimedFrame analytic = timeFrames(gpu, job, frames);
    auto report = [&](const std::string& eval, int entries, const TimedFrame& t,
                      const nlohmann::json& fnErr) {
      const ImageError err = compareImages(t.image, truth);
      nlohmann::json row = {{"bench", "lut"}, {"tf", name}, {"evaluation", eval},
                            {"entries", entries}, {"size", size}, {"step_voxels", 0.5},
                            {"image_rmse", err.rmse}, {"image_max_error", err.maxError},
                            {"image_fraction_over_1_255", err.fractionOver1of255},
                            {"gpu_median_ms", t.milliseconds}, {"variant", t.variant}, {"device", device}};
      row.update(fnErr);
      std::printf("%s\n", row.dump().c_str());
      std::fprintf(stderr, "%-15s %-9s %12.2e %12.2e %10.2e %10.2f\n", name.c_str(),
                   (eval + (entries ? std::to_string(entries) : "")).c_str(),
                   fnErr.value("max_opacity_error", 0.0), err.rmse, err.maxError, t.milliseconds);
    };
    report("analytic", 0, analytic, nlohmann::json::object());
    for (int n : {256, 1024, 4096}) {
      RenderJob lutJob = job;
      lutJob.settings.tfEvaluation = TfEvaluation::Table;
      lutJob.settings.tfTableSize = n;
      setTransferFunction(lutJob, tf);
      report("table", n, timeFrames(gpu, lutJob, frames), functionError(tf, lutJob.lut));
    }
  }

  // --- classification order at a coarse step against a fine-step analytic reference ---
  std::fprintf(stderr, "%-15s %-15s %6s %12s %10s %10s\n", "tf", "classification", "step",
               "image rmse", "image max", "gpu ms");
  const TransferFunction tf = sharpTf();
  RenderJob fine = frame.job;
  fine.settings.tfEvaluation = TfEvaluation::Analytic;
  fine.settings.step = smoke ? 0.25 : 0.05;
  setTransferFunction(fine, tf);
  const auto tTruth = Clock::now();
  const Image truth = renderReference(fine);
  std::fprintf(stderr, "(reference at step %.2f: %.0f ms)\n", fine.settings.step, msSince(tTruth));
  for (double step : {0.5, 1.0, 2.0}) {
    for (Classification mode :
         {Classification::Post, Classification::PreIntegrated, Classification::Pre}) {
      RenderJob job = frame.job;
      job.settings.step = step;
      job.settings.classification = mode;
      setTransferFunction(job, tf);
      nlohmann::json row = {{"bench", "integration"}, {"tf", "sharp"},
                            {"classification", classificationName(mode)},
                            {"step_voxels", step}, {"size", size},
                            {"reference_step_voxels", fine.settings.step}, {"device", device}};
      if (mode == Classification::PreIntegrated) {
        const auto t0 = Clock::now();
        (void)job.preIntegrationTable();
        row["table_build_ms"] = msSince(t0);
        row["table_entries"] = job.settings.preIntegrationSize;
      }
      const TimedFrame t = timeFrames(gpu, job, frames);
      const ImageError err = compareImages(t.image, truth);
      row["image_rmse"] = err.rmse;
      row["image_max_error"] = err.maxError;
      row["image_fraction_over_1_255"] = err.fractionOver1of255;
      row["gpu_median_ms"] = t.milliseconds;
      row["variant"] = t.variant;
      std::printf("%s\n", row.dump().c_str());
      std::fprintf(stderr, "%-15s %-15s %6.2f %12.2e %10.2e %10.2f\n", "sharp",
                   classificationName(mode), step, err.rmse, err.maxError, t.milliseconds);
    }
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_tf", easel::bench::run, argc, argv);
}
