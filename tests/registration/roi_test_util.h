#pragma once
// Scenes for the region-of-interest tests: the torso phantom and a spherical "region" whose
// signed distance is known in closed form, on a coarser lattice than the volume's (as the atlas
// stage's grids may be), turned a little so the two lattices do not line up.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>

#include "classify/scalar_grid.h"
#include "data/phantom/phantom.h"
#include "renderer/render_job.h"
#include "tf/presets.h"

namespace easel::test {

inline const Volume& torsoForRoi() {
  static const Volume v = [] {
    PhantomOptions o;
    o.dims = {64, 64, 64};
    o.spacing = {5.0, 5.0, 5.0};
    return makePhantom("torso", o);
  }();
  return v;
}

inline glm::dvec3 roiCentre() {
  return torsoForRoi().worldBounds().centre() + glm::dvec3(40, 0, 20);
}
constexpr double kRoiRadius = 60.0;  // mm

// |x - centre| - radius on a 2.5x coarser, slightly rotated lattice covering the volume's box.
inline std::shared_ptr<const ScalarGrid> sphereDistance() {
  static const auto grid = [] {
    const Bounds b = torsoForRoi().worldBounds();
    const glm::dmat4 m = glm::translate(glm::dmat4(1.0), b.min - glm::dvec3(10.0)) *
                         glm::rotate(glm::dmat4(1.0), 0.05, glm::dvec3(0, 0, 1)) *
                         glm::scale(glm::dmat4(1.0), glm::dvec3(12.5));
    ScalarGrid g = makeGrid({28, 28, 28}, m);
    for (int k = 0; k < 28; ++k)
      for (int j = 0; j < 28; ++j)
        for (int i = 0; i < 28; ++i) {
          const glm::dvec3 p(m * glm::dvec4(i, j, k, 1.0));
          g.at(i, j, k) = float(glm::length(p - roiCentre()) - kRoiRadius);
        }
    return std::make_shared<const ScalarGrid>(std::move(g));
  }();
  return grid;
}

inline RenderJob roiJob(DeEmphasis mode, double margin = 40.0, double floor = 0.1, int size = 96) {
  RenderJob job;
  job.volume = &torsoForRoi();
  job.settings.width = job.settings.height = size;
  job.settings.background = {0.05, 0.05, 0.1, 1.0};
  setTransferFunction(job, presetTransferFunction("ct-soft-tissue"));
  job.camera = Camera::framing(job.volume->worldBounds(), {0.3, 1.0, -0.2}, {0.0, 0.0, 1.0}, 35.0);
  job.roi.distance = sphereDistance();
  job.roi.deEmphasis = {margin, floor, mode};
  return job;
}

}  // namespace easel::test
