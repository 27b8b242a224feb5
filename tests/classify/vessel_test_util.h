#pragma once
// Volumes and functions for the vessel-shift tests: bright cylinders in soft tissue, and a
// narrow vessel widget drawn for about 400 HU (scenes/tf/vessels-narrow.json), which shows a
// lumen only where the contrast is near that value.
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "classify/vessel_metrics.h"
#include "classify/vessel_shift.h"
#include "classify/vesselness.h"
#include "data/volume.h"
#include "renderer/reference/reconstruct.h"
#include "renderer/render_job.h"
#include "tests/classify/conditions_test_util.h"

namespace easel::test {

inline constexpr double kTissueHU = 40.0;

inline Widget narrowVesselWidget(double opacity = 0.5) {
  return labelled(WidgetShape::Trapezoid, {330, 370, 430, 470}, {0.9, 0.15, 0.1}, opacity,
                  "contrast");
}
inline Widget faintTissueWidget() {
  return labelled(WidgetShape::Trapezoid, {-100, 0, 80, 120}, {0.9, 0.7, 0.6}, 0.01, "soft-tissue");
}
inline TransferFunction narrowVesselTf() {
  return TransferFunction({faintTissueWidget(), narrowVesselWidget()}, CombineRule::MaxOpacity,
                          "vessels-narrow");
}

struct Cylinder {
  glm::dvec3 point, axis;  // mm, world; axis normalised by the caller or not
  double radius;           // mm
  double hu;               // lumen contrast
};

// An I16 volume (1 mm voxels, centred at the origin) of soft tissue with these cylinders of
// constant contrast, box-filtered over 4^3 sub-samples per voxel (partial volume), then blurred
// by a Gaussian PSF of `psf` mm.
inline Volume cylinderVolume(std::array<int, 3> dims, const std::vector<Cylinder>& cylinders,
                             double psf = 0.8) {
  Volume v(dims, VoxelType::I16);
  v.setGeometry({1, 1, 1}, {-0.5 * (dims[0] - 1), -0.5 * (dims[1] - 1), -0.5 * (dims[2] - 1)},
                glm::dmat3(1.0));
  ScalarGrid g = makeGrid(dims, v.voxelToWorld);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const glm::dvec3 c(v.voxelToWorld * glm::dvec4(i, j, k, 1.0));
        double sum = 0.0;
        for (int s = 0; s < 64; ++s) {
          const glm::dvec3 p = c + (glm::dvec3(s & 3, (s >> 2) & 3, s >> 4) - 1.5) * 0.25;
          double hu = kTissueHU;
          for (const Cylinder& cy : cylinders) {
            const glm::dvec3 a = glm::normalize(cy.axis), d = p - cy.point;
            if (glm::length(d - a * glm::dot(d, a)) <= cy.radius) {
              hu = cy.hu;
              break;
            }
          }
          sum += hu;
        }
        g.at(i, j, k) = float(sum / 64.0);
      }
  if (psf > 0.0) g = gaussianSmooth(g, psf, 1);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.setStored(i, j, k, std::round(g.at(i, j, k)));
  v.invalidateStatistics();
  v.source = "cylinders";
  return v;
}

// The vessel widget's opacity at a world point as the renderers classify it: the trilinear
// value there, plus k times the shift field (trilinear on its lattice) when there is one.
inline OpacityAt vesselOpacity(const Volume& v, const Widget& w, const ScalarGrid* shift = nullptr,
                               double k = 1.0) {
  const glm::dmat4 toIndex = glm::inverse(v.voxelToWorld);
  const glm::dmat4 toField = shift ? glm::inverse(shift->voxelToWorld) : glm::dmat4(1.0);
  return [&v, w, shift, k, toIndex, toField](glm::dvec3 p) {
    double value = sampleTrilinear(v, glm::dvec3(toIndex * glm::dvec4(p, 1.0)));
    if (shift) value += k * sampleTrilinear(*shift, glm::dvec3(toField * glm::dvec4(p, 1.0)));
    return w.opacityAt(value);
  };
}

// A job over `v` drawing `tf` with the vessel widget labelled "contrast" shifted by `field`
// (null: the plain function) at strength k, from an oblique view.
inline RenderJob vesselJob(const Volume& v, const TransferFunction& tf,
                           std::shared_ptr<const ScalarGrid> field, double k = 1.0, int size = 96) {
  RenderJob job;
  job.volume = &v;
  job.settings.width = job.settings.height = size;
  job.settings.background = {0.05, 0.05, 0.1, 1.0};
  setTransferFunction(job, tf);
  job.camera = Camera::framing(v.worldBounds(), {0.5, 1.0, -0.4}, {0.0, 0.0, 1.0}, 35.0);
  if (field) {
    job.vesselShift.field = std::move(field);
    job.vesselShift.widget = vesselWidgetIndex(tf, "contrast", "test");
    job.vesselShift.strength = k;
  }
  return job;
}

}  // namespace easel::test
