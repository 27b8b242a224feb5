#pragma once
// Pre-integrated classification (Engel, Kraus, Ertl 2001) for 1D transfer functions.
//
// Post-classification samples the TF at each ray sample and so misses features narrower than a
// step (thin shells flicker, sharp opacity edges alias). Pre-integration instead classifies each
// ray SEGMENT between consecutive samples, assuming the value varies linearly from the front
// sample sf to the back sample sb, by integrating the volume rendering integral over it exactly
// for the TF as its TfLut samples it (alpha and colour linear in value between entries).
//
// Extinction is derived from the TF's opacity per `unitDistance` mm:
//   tau(v) = -ln(1 - alpha(v)) / unitDistance,
// so a constant value over length d gives exactly the post-classified corrected opacity
// 1 - (1 - alpha)^(d / unitDistance) (tf/opacity_correction.h). alpha == 1 is NOT clamped: the
// logarithmic singularity of tau is integrable, so a segment that merely touches alpha == 1 has
// a finite optical depth (computed exactly), and a stretch where alpha == 1 throughout is opaque
// for any length, as post-classification makes it. For a segment of length d:
//   opacity  A = 1 - exp(-int_0^d tau(v(t)) dt)
//   colour   C = int_0^d rgb(v(t)) tau(v(t)) exp(-int_0^t tau(v(u)) du) dt   (premultiplied)
// GL-free; the renderers upload `rgba` as a 2D texture and fetch it with (front, back).
#include <vector>

#include <glm/vec4.hpp>

#include "tf/transfer_function.h"

namespace easel {

// Entries per axis a table may have: n*n*16 bytes of float RGBA (4096 -> 256 MiB).
inline constexpr int kMaxPreIntegrationEntries = 4096;

struct PreIntegrationTable {
  double lo = 0.0, hi = 1.0;    // value range of both axes (the TF table's)
  int n = 0;                    // entries per axis
  double segmentLength = 0.0;   // dt in mm it was built for
  std::vector<glm::vec4> rgba;  // n*n, index [back * n + front]; rgb PREMULTIPLIED, a = opacity
  // Bilinear lookup in (front, back), clamped: what the GPU's filtered 2D texture fetch does.
  glm::dvec4 sample(double front, double back) const;
};

// The segment integral of the TF as sampled by `lut`, for segments of `segmentLength` mm and
// opacity per `unitDistance` mm, at n x n (front, back) values from lut.lo to lut.hi. Opacity is
// exact (closed-form optical depth); colour is second order in the sub-piece width, with
// sub-pieces refined where extinction changes quickly (see preintegration.cpp). Entries with
// front == back are exactly the post-classified sample. Opacity is symmetric in (front, back)
// bit for bit. Throws easel::Error for n outside [2, kMaxPreIntegrationEntries] (LimitError
// above), segmentLength or unitDistance not finite and > 0, or a lut with < 2 entries or an
// empty range. O(n * (lut entries + n)) time.
PreIntegrationTable buildPreIntegrationTable(const TfLut& lut, int n, double segmentLength,
                                             double unitDistance);

// The same integral for one segment, in (long) double with adaptive quadrature: the reference
// the table is tested against (slow: for tests and tools, not for the render loop). Values
// outside [lut.lo, lut.hi] see the clamped table, as TfLut::sample does.
glm::dvec4 integrateSegment(const TfLut& lut, double front, double back, double segmentLength,
                            double unitDistance);

}  // namespace easel
