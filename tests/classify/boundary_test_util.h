#pragma once
// Transfer functions and jobs for the boundary-aware reconstruction tests: the sinus phantom's
// materials (air -1000, soft tissue 40, bone 1000 HU) as trapezoids that do not overlap.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "classify/boundary_aware.h"
#include "renderer/frame_setup.h"
#include "renderer/render_job.h"
#include "tests/classify/conditions_test_util.h"

namespace easel::test {

inline Widget airWidget(double opacity = 1.0) {
  Widget w =
      labelled(WidgetShape::Trapezoid, {-2000, -1900, -500, -300}, {0.3, 0.6, 1.0}, opacity, "air");
  w.role = WidgetRole::Classifier;
  return w;
}
inline Widget softWidget(double opacity = 0.05) {
  return labelled(WidgetShape::Trapezoid, {-150, -50, 100, 200}, {0.95, 0.7, 0.55}, opacity,
                  "soft-tissue");
}
inline Widget boneWidget(double opacity = 0.02) {
  return labelled(WidgetShape::Trapezoid, {300, 500, 2000, 2100}, {1.0, 1.0, 0.9}, opacity, "bone");
}

// scenes/tf/soft-tissue-shell.json: soft tissue drawn, bone faint, air only classified.
inline TransferFunction softTissueShellTf() {
  return TransferFunction({airWidget(), softWidget(), boneWidget()}, CombineRule::MaxOpacity,
                          "soft-tissue-shell");
}

// Eight labelled trapezoids m0..m7 centred `spacing` HU apart from 0 (two texture groups).
inline TransferFunction eightFeatureTf(double spacing, CombineRule rule) {
  std::vector<Widget> widgets;
  for (int m = 0; m < 8; ++m) {
    const double c = spacing * m, h = 0.4 * spacing;
    widgets.push_back(labelled(WidgetShape::Trapezoid, {c - h, c - h / 2, c + h / 2, c + h},
                               {0.12 * m, 0.6, 1.0 - 0.12 * m}, 0.2, "m" + std::to_string(m)));
  }
  return TransferFunction(widgets, rule, "eight features");
}

// A float volume of value(i, j, k) at each voxel.
inline Volume filledVolume(std::array<int, 3> dims,
                           const std::function<float(int, int, int)>& value) {
  Volume v(dims, VoxelType::F32);
  float* d = v.as<float>();
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        d[(std::size_t(k) * std::size_t(dims[1]) + std::size_t(j)) * std::size_t(dims[0]) +
          std::size_t(i)] = value(i, j, k);
  return v;
}

// A job over `v` with this function and reconstruction, its boundary-aware data computed.
inline RenderJob boundaryJob(const Volume& v, const TransferFunction& tf, Reconstruction r,
                             int size = 64) {
  RenderJob job;
  job.volume = &v;
  job.camera = defaultCamera(v);
  job.settings.width = job.settings.height = size;
  job.settings.step = 0.5;
  job.settings.reconstruction = r;
  setTransferFunction(job, tf);
  if (r == Reconstruction::BoundaryAware)
    job.boundary = computeBoundaryAware(v, tf, job.settings.tfTableSize, "test", 2);
  return job;
}

// The four reconstructions the evaluations compare.
struct Method {
  const char* name;
  Reconstruction reconstruction;
  Kernel kernel;
  Classification classification;
};
inline constexpr Method kMethods[] = {
    {"post-trilinear", Reconstruction::Standard, Kernel::Trilinear, Classification::Post},
    {"pre-classified", Reconstruction::Standard, Kernel::Trilinear, Classification::Pre},
    {"post-tricubic", Reconstruction::Standard, Kernel::TricubicBSpline, Classification::Post},
    {"boundary-aware", Reconstruction::BoundaryAware, Kernel::Trilinear, Classification::Post},
};

inline RenderJob jobFor(const Volume& v, const TransferFunction& tf, const Method& m,
                        int size = 64) {
  RenderJob job = boundaryJob(v, tf, m.reconstruction, size);
  job.settings.kernel = m.kernel;
  job.settings.classification = m.classification;
  return job;
}

}  // namespace easel::test
