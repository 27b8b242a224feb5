#pragma once
// The affine pre-alignment of registerImages (registration.h): a closed-form start from image
// moments, refined by maximising mutual information. Both return the fixed-world -> moving-world
// matrix of SpatialTransform::affine (displacement_field.h).
//
// Moments: the foreground of each image (voxels above a tenth of its value range, weighted by
// value - min) gives a centroid c and a covariance S (world mm). The matrix maps the fixed
// centroid to the moving one, and its linear part matches the covariances, A Sf A^T = Sm:
//  - principal axes, A = Vm diag(sqrt(lm / lf)) Vf^T with the eigenvalues paired in order and
//    the moving axes' signs chosen for a proper rotation Vm Vf^T closest to the identity; this
//    recovers a rotation of an anisotropic object exactly;
//  - when the axes are ill defined (two eigenvalues within 5% in either image) or would turn by
//    more than 45 degrees, the symmetric form A = Sm^(1/2) Sf^(-1/2) instead, which never
//    reflects and turns least; mutual information then finds the rotation.
//
// Mutual information (after Mattes et al.): a joint histogram of fixed sample points and the
// moving image read through A (trilinear; points outside read its edge, the background, so
// every sample counts and the fixed marginal does not depend on A), the bins spanning each
// image's 0.1th to 99.9th percentile (a spike would squeeze the rest into a few bins). The fixed
// value falls in one bin, the moving one is spread linearly over two, which keeps the measure
// continuous in the parameters; Mattes' wider cubic B-spline window biased the optimum towards
// magnifying the moving image on noise-free, mostly flat images (a template). The points are
// jittered within their voxels (fixed seed) and the fixed image interpolated there, so that no
// transform reads unblurred values on both sides. The search maximises the normalised form
// (H(F) + H(M)) / H(F, M) (Studholme), which depends less on how much of the object overlaps.
// Twelve parameters around the fixed image's centre (translation, rotation, log-scale, shear),
// scaled so that a unit step moves the grid's corners by about one millimetre, are searched by
// Hooke-Jeeves pattern search (derivative-free, deterministic) with shrinking steps, coarse to
// fine over `levels` pyramid levels of both images. The sample points come from a fixed seed and
// the histogram is summed in a fixed order, so a result does not depend on the run or the
// thread count.
#include <glm/mat4x4.hpp>

#include "classify/progress.h"
#include "classify/scalar_grid.h"

namespace easel {

glm::dmat4 momentsAlignment(const ScalarGrid& fixed, const ScalarGrid& moving);

struct MutualInformationOptions {
  int bins = 32;
  int levels = 2;             // coarse to fine; the finer one has at most ~64 voxels per axis
  int samples = 40000;        // fixed points per level (all voxels when fewer)
  int maxEvaluations = 1500;  // per level
  int threads = 0;
};

// Mutual information (nats, the histogram above, not normalised) of `fixed` against `moving`
// read through `fixedToMoving`, on fixed's voxels (at most `samples` of them, fixed seed).
double mutualInformation(const ScalarGrid& fixed, const ScalarGrid& moving,
                         const glm::dmat4& fixedToMoving, int bins = 32, int samples = 40000);

// `initial` refined by maximising mutual information (see above). Throws easel::Error for empty
// images or options out of range, Cancelled when progress asks.
glm::dmat4 mutualInformationAlignment(const ScalarGrid& fixed, const ScalarGrid& moving,
                                      const glm::dmat4& initial,
                                      const MutualInformationOptions& options = {},
                                      const Progress& progress = {});

}  // namespace easel
