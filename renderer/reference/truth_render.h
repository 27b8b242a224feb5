#pragma once
// The ground-truth picture of a labelled phantom: what a scan free of partial-volume effects
// would show through the same transfer function. Comparing a reconstruction's rendering with it
// measures the errors interpolation makes at material boundaries (e.g. the false soft-tissue
// shell trilinear interpolation paints where air meets bone, data/phantom/sinus_phantom.h).
//
// It keeps every part of the reference's image model (renderer/render_job.h) except the
// reconstruction: the same rays, the same sample lattice t = k * dt in the volume's index box,
// per-sample opacity correction for the job's step, front-to-back compositing, early termination,
// depth and background. Each sample instead takes trueValue(world position) and is classified
// analytically by job.tf.evaluate. What the model derives from reconstructed values is left out:
//  - no shading: the true picture is piecewise constant, so it has no gradient to shade with
//    (a 2D function over gradient magnitude is evaluated at gradient 0, its value inside a
//    material);
//  - no spatial conditions (job.tf.conditions): the truth is the unconditioned function's view
//    of the true materials, which is what a condition tries to recover;
//  - no tables, pre-classification or pre-integration: they approximate the analytic function.
#include <functional>

#include <glm/vec3.hpp>

#include "data/image.h"
#include "renderer/reference/reference_raycaster.h"
#include "renderer/render_job.h"

namespace easel {

// The true value (e.g. the nominal HU of the material) at a world point (LPS, mm).
using TrueValueFunction = std::function<double(const glm::dvec3& world)>;

// The picture a partial-volume-free scan would give: each sample takes the nominal value of
// the material truly at its world position and is classified analytically (job.tf.evaluate),
// on the same sample lattice, opacity correction, compositing and background as the reference.
// A non-finite true value is transparent, as a non-finite voxel is in the reference. Up to
// `threads` workers (0: hardware concurrency); the result does not depend on their number.
// Throws easel::Error if job.volume is null (it defines the lattice and the box), job.tf has no
// widgets (a job built from a table alone) or the step is not positive.
Image renderTruth(const RenderJob& job, const TrueValueFunction& trueValue, int threads = 0);

// One ray of renderTruth, for tests: colour before the background (rgb premultiplied, a =
// accumulated opacity), depth (t where opacity first reaches 0.5, +inf if never), samples.
RayResult traceTruthRay(const RenderJob& job, const Ray& worldRay,
                        const TrueValueFunction& trueValue);

}  // namespace easel
