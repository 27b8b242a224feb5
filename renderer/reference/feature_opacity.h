#pragma once
// Where one labelled feature's opacity lies under a job's reconstruction: the measure of false
// shells (docs/boundary-aware.md, "Evaluation"). At an index-space position p:
//  - standard, post-classified: the label's own drawn widgets at the value the job's kernel
//    reconstructs;
//  - pre-classified: those widgets' opacity at the voxels, interpolated trilinearly;
//  - boundary-aware: the feature's contribution (classify/boundary_aware.h).
// Opacity per unit distance, before any step correction. Functions over gradient magnitude are
// evaluated at gradient 0 on the standard paths (the measure is for 1D functions).
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "renderer/render_job.h"

namespace easel {

class FeatureOpacity {
 public:
  // Throws easel::Error when the function draws no widget with this label.
  FeatureOpacity(const RenderJob& job, const std::string& label);
  ~FeatureOpacity();
  double at(const glm::dvec3& index) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The feature's opacity integrated over world points that sample a region evenly, each
// standing for `pointVolume` mm^3, per mm^2 of `area`: opacity per unit distance x mm^3 / mm^2.
// Multi-threaded (0: all cores).
double integratedOpacity(const RenderJob& job, const std::string& label,
                         const std::vector<glm::dvec3>& worldPoints, double pointVolume,
                         double area, int threads = 0);

// The classified samples the reference composites at these index positions (colour, and the
// opacity for the job's step; the job's shading must be off): for comparing reconstructions point
// by point. Alpha -1 where the kernel touches a non-finite voxel.
std::vector<glm::dvec4> referenceSamples(const RenderJob& job,
                                         const std::vector<glm::dvec3>& indexPoints);

}  // namespace easel
