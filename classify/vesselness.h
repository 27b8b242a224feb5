#pragma once
// Sato's line filter ("vesselness") from the Hessian of Gaussian-smoothed data.
//
// Hessian (hessian()): second derivatives by separable convolution with sampled Gaussian
// derivative kernels, sigma in millimetres (so anisotropic spacing is handled: sigma / spacing
// voxels along each axis), derivatives per millimetre, scale-normalised by sigma^2 so that
// responses at different scales compare (Lindeberg). Clamp-to-edge at the faces, as the
// renderers read the volume.
//
// Eigenvalues (symmetricEigenvalues()): closed form for the symmetric 3x3 (trigonometric
// solution of the characteristic cubic, in double, robust when two or three eigenvalues are
// equal), ascending: l1 <= l2 <= l3.
//
// Measures (VesselnessMeasure), for bright vessels (dark vessels: the Hessian negated):
//  - SatoItk, as ITK's Hessian3DToVesselnessMeasureImageFilter: lc = -l2 when positive (else 0),
//    response lc * exp(-l3^2 / (2 (a lc)^2)) with a = alpha1 (0.5) for l3 <= 0 and alpha2 (2.0)
//    for l3 > 0.
//  - SatoGamma, Sato et al.'s form with exponent gamma (gamma12 = gamma23) and asymmetry alpha, as
//    used by Lathen et al. (gamma 1, alpha 0.25). With l1 <= l2 < 0 across the vessel and l3
//    along it: |l1| (l2/l1)^gamma (1 + l3/|l2|)^gamma for l3 <= 0,
//    |l1| (l2/l1)^gamma (1 - alpha l3/|l2|)^gamma for 0 < l3 < |l2|/alpha, and 0 otherwise
//    (also 0 unless l2 < 0).
//
// Multi-scale (vesselness()): the maximum over sigma_i = sigma1 * sqrt(2)^(i-1), i = 1..scales.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "classify/gaussian_kernels.h"
#include "classify/hessian.h"
#include "classify/progress.h"
#include "classify/scalar_grid.h"
#include "data/scene/vessel_settings.h"

namespace easel {

// VesselnessMeasure, VesselPolarity and VesselnessOptions (with sigmas() and validate()) are
// scene settings: data/scene/vessel_settings.h declares them and data/scene/vessel_settings.cpp
// defines their functions (easel_data), so they are NOT defined in this library.

// The six components of a symmetric Hessian per voxel.
struct HessianGrids {
  ScalarGrid xx, yy, zz, xy, xz, yz;
};

// Gaussian smoothing with sigma in mm (0: a copy). Kernels are cut at 4 sigma and normalised.
ScalarGrid gaussianSmooth(const ScalarGrid& in, double sigmaMm, int threads = 0,
                          const Progress& progress = {});
// Scale-normalised Hessian at sigma (mm > 0), in index-axis coordinates per millimetre. Throws
// easel::Error when sigma is not positive and finite.
HessianGrids hessian(const ScalarGrid& in, double sigmaMm, int threads = 0,
                     const Progress& progress = {});

// Eigenvalues of [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], ascending.
glm::dvec3 symmetricEigenvalues(double xx, double yy, double zz, double xy, double xz,
                                double yz);
// The measures above on ascending eigenvalues of a bright structure's Hessian.
double satoItk(glm::dvec3 ascending, double alpha1 = 0.5, double alpha2 = 2.0);
double satoGamma(glm::dvec3 ascending, double gamma = 1.0, double alpha = 0.25);

// Single-scale response at sigma (mm).
ScalarGrid vesselnessAtScale(const ScalarGrid& in, double sigmaMm, const VesselnessOptions& options,
                             const Progress& progress = {});
// Multi-scale response: the maximum over options.sigmas(). Validates options ("vesselness").
ScalarGrid vesselness(const ScalarGrid& in, const VesselnessOptions& options,
                      const Progress& progress = {});

}  // namespace easel
