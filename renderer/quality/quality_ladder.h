#pragma once
// The speed/accuracy ladder of one scene: each knob that trades speed for accuracy is swept
// on its own from the scene's settings, and every setting is timed on the GPU (median of
// repeated frames) and compared with the CPU reference at the finest setting of the image model
// (step 1/16 voxel, the scene's kernel, post-classification, analytic TF evaluation, same size).
// `easel quality` prints it as CSV; scripts/quality_plot.py draws error against time.
#include <functional>
#include <string>
#include <vector>

#include "data/image.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/render_job.h"

namespace easel {

struct QualityRow {
  std::string knob;     // "step", "kernel", "classification", "skip_block", "resolution", "tf"
  std::string setting;  // "0.25", "tricubic", ...
  double milliseconds = 0.0;  // median GPU dispatch time
  std::string variant;        // the shader variant that ran
  ImageError error;           // against the reference
  bool pareto = false;        // on the front of (time, rmse) over all rows
};

struct QualityOptions {
  int frames = 5;             // timed frames per setting (after one warm-up)
  bool quick = false;         // fewer settings per knob (tests, smoke runs)
  double referenceStep = 1.0 / 16.0;
};

// `progress` (may be empty) is told each setting as it starts.
std::vector<QualityRow> runQualityLadder(GpuRaycaster& gpu, const RenderJob& base,
                                         const QualityOptions& options,
                                         const std::function<void(const std::string&)>& progress = {});

// One setting timed: a warm-up frame (compile, upload), then the median GPU dispatch time of
// `frames` frames, the last image and the variant that ran.
struct TimedFrame {
  Image image;
  double milliseconds = 0.0;
  std::string variant;
};
TimedFrame timeFrames(GpuRaycaster& gpu, const RenderJob& job, int frames);

// Marks the rows no other row beats in both time and RMSE (ties in both keep both).
void markParetoFront(std::vector<QualityRow>& rows);

// CSV with a header line: knob,setting,ms,rmse,max_error,fraction_over_1_255,pareto,variant.
std::string qualityCsv(const std::vector<QualityRow>& rows);

// Bilinear resampling of an image to w x h (pixel centres aligned), for comparing renders of
// other resolutions with the reference.
Image resampleBilinear(const Image& image, int w, int h);

}  // namespace easel
