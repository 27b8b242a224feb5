#pragma once
// The slice-by-slice engine behind gaussianSmooth() and hessian() (classify/vesselness.h), for
// stages that reduce the Hessian voxel by voxel (vesselness) and so need never hold all six
// components of the whole volume.
//
// Separable Gaussian derivatives in 15 one-dimensional passes per slice, sharing the partial
// results: along z the kernels g, d1, d2 (3 passes); along y on those: g, d1, d2 of the z-g
// result, g, d1 of the z-d1 result, g of the z-d2 result (6); along x last, one pass per
// component (6). The z pass of slice k reads input slices k - r .. k + r, so slices are
// independent and run in parallel, each thread with nine slice buffers in double.
#include <functional>

#include "classify/progress.h"
#include "classify/scalar_grid.h"
#include "classify/slice_loop.h"

namespace easel {

// One z slice of the scale-normalised Hessian: nx * ny values per component, x fastest.
struct HessianSlice {
  int k = 0;
  int nx = 0, ny = 0;
  const double *xx = nullptr, *yy = nullptr, *zz = nullptr;
  const double *xy = nullptr, *xz = nullptr, *yz = nullptr;
};

// Calls `slice` once for every z slice of the Hessian of `in` at sigma (mm), from `threads`
// threads at once (each call on a different slice; the pointers are valid during the call
// only). Polls progress.cancel between slices (throws Cancelled) and reports over `span`.
// Throws easel::Error when sigma is not positive and finite or the grid's spacing is not.
void forEachHessianSlice(const ScalarGrid& in, double sigmaMm, int threads,
                         const Progress& progress, const ProgressSpan& span,
                         const std::function<void(const HessianSlice&)>& slice);

}  // namespace easel
