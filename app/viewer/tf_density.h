#pragma once
// What the 2D transfer-function editor draws behind its canvas and spans: the volume's 2D
// histogram over the function's axes (value x gradient magnitude, or two channels) and the
// canvas' ranges. Both are a pass over every voxel (seconds on the largest CTs), so the viewer
// derives them with the scene on the loader's thread (prepareEditorData), not when the editor
// first draws. GL- and ImGui-free.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "app/viewer/tf_editor_2d.h"
#include "data/histogram.h"
#include "data/volume.h"

namespace easel {

// The 2D canvas' histogram (counts per bin), kept while its volume and axes stay the same.
struct TfDensityImage {
  const Volume* volume = nullptr;
  std::uint64_t volumeRevision = 0;
  WidgetAxes axes = WidgetAxes::Value;
  HistogramBins x, y;
  std::vector<std::uint64_t> counts;  // x.count * y.count, x fastest; empty: none
  double maxGradient = 0.0;           // value x gradient: the largest magnitude counted
  bool matches(const Volume* v, WidgetAxes a) const {
    return v && volume == v && volumeRevision == v->revision() && axes == a;
  }
};

// Coarse enough to count quickly and to draw as one rectangle per bin.
inline constexpr int kDensityBins = 64;

// The histogram over `axes`; empty counts for a volume without the channels.
TfDensityImage tfDensity(const Volume& v, WidgetAxes axes);

// What a 2D editor of `tf` over `v` needs: its canvas and its histogram.
struct EditorData {
  TfCanvas2D canvas;
  std::shared_ptr<const TfDensityImage> density;
};
EditorData editorData(const Volume& v, const TransferFunction& tf);
// The same from a histogram already counted over the function's axes (`density`).
EditorData editorData(const Volume& v, const TransferFunction& tf,
                      std::shared_ptr<const TfDensityImage> density);

}  // namespace easel
