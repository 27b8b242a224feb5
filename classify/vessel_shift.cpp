#include "classify/vessel_shift.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "classify/parallel_for.h"
#include "classify/vesselness.h"
#include "data/error.h"

namespace easel {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The widget's shape at value + t, block-averaged onto the coarse voxels [lo, hi] (inclusive) of
// `lattice` (coarseLattice of the values, factor f): the grid the filter sees, made without a
// full-resolution copy, and only over the box a fine candidate is evaluated on.
ScalarGrid mapThroughWidget(const ScalarGrid& values, const ScalarGrid& lattice, const Widget& w,
                            double t, int f, std::array<int, 3> lo, std::array<int, 3> hi,
                            int threads) {
  ScalarGrid out = makeGrid(
      {hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1},
      lattice.voxelToWorld * glm::translate(glm::dmat4(1.0), glm::dvec3(lo[0], lo[1], lo[2])));
  const std::array<int, 3>& d = values.dims;
  parallelFor(out.dims[2], threads, [&](int kk) {
    const int k = lo[2] + kk;
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        // As downsampleGrid averages: float shapes summed in double over the block's voxels.
        double sum = 0.0;
        int count = 0;
        const int x0 = i * f, x1 = std::min(d[0], x0 + f);
        for (int z = k * f; z < std::min(d[2], k * f + f); ++z)
          for (int y = j * f; y < std::min(d[1], j * f + f); ++y) {
            const float* row = values.v.data() + values.index(0, y, z);
            for (int x = x0; x < x1; ++x, ++count) sum += float(w.shapeAt(double(row[x]) + t));
          }
        out.at(i - lo[0], j - lo[1], kk) = float(sum / count);
      }
  });
  return out;
}

std::vector<double> candidates(double lo, double hi, double step) {
  std::vector<double> c;
  const int n = int(std::floor((hi - lo) / step + 1e-9));
  for (int i = 0; i <= n; ++i) c.push_back(lo + step * i);
  if (std::find(c.begin(), c.end(), 0.0) == c.end()) c.push_back(0.0);  // "no shift" competes
  std::sort(c.begin(), c.end());
  return c;
}

// The raw data's normalised vesselness weighs 0 below this and 1 above 1 - this.
constexpr float kWeightFloor = 0.25f;

// A mapped background above this (a twentieth of the widget's peak) counts as shown.
constexpr float kVisibleBackground = 0.05f;

struct Search {
  ScalarGrid winner, response;
};

// Keeps, per coarse voxel inside [lo, hi], the candidate t when its response beats the best so
// far; `accept(n)` (coarse index) restricts which voxels may take it.
template <class Accept>
void offer(Search& s, const ScalarGrid& values, const ScalarGrid& brightest, const Widget& w,
           double t, int f, double sigma, double backgroundRadius, const VesselnessOptions& options,
           std::array<int, 3> lo, std::array<int, 3> hi, const Accept& accept) {
  const ScalarGrid mapped = mapThroughWidget(values, s.response, w, t, f, lo, hi, options.threads);
  const ScalarGrid r = vesselnessAtScale(mapped, sigma, options);
  // The darkest mapped value around each voxel: where even that shows, t has made the vessel's
  // surroundings visible. Second derivatives ignore a uniform background, so without this the
  // search would raise t until the background reached the widget's plateau, and thin vessels
  // would be drawn inside a visible halo.
  const ScalarGrid background = minFilter(mapped, backgroundRadius);
  for (int k = 0; k < r.dims[2]; ++k)
    for (int j = 0; j < r.dims[1]; ++j)
      for (int i = 0; i < r.dims[0]; ++i) {
        const std::size_t n = s.response.index(lo[0] + i, lo[1] + j, lo[2] + k);
        const float v = r.at(i, j, k);
        // A shift is chosen for a block only if it draws the block's most central voxel (at half
        // the widget's peak or more), the one nearest a lumen's axis: the response is also
        // high for shifts that lift a lumen's centre past the widget and draw its
        // partial-volume rim as a hollow tube.
        if (v > s.response.v[n] && w.shapeAt(double(brightest.v[n]) + t) >= 0.5 &&
            background.at(i, j, k) <= kVisibleBackground && accept(n)) {
          s.response.v[n] = v;
          s.winner.v[n] = float(t);
        }
      }
}

double quantileOfPositive(const ScalarGrid& g, double q) {
  std::vector<float> pos;
  for (float v : g.v)
    if (v > 0.0f) pos.push_back(v);
  if (pos.empty()) return 0.0;
  const std::size_t n = std::min(pos.size() - 1, std::size_t(q * double(pos.size() - 1) + 0.5));
  std::nth_element(pos.begin(), pos.begin() + std::ptrdiff_t(n), pos.end());
  return pos[n];
}
}  // namespace

VesselShiftField tuneVesselShifts(const Volume& volume, const Widget& w, const VesselTuning& tuning,
                                  const std::string& where, const Progress& progress) {
  tuning.validate(where);
  if (w.is2D())
    throw Error(where + ": the vessel widget must be a 1D widget over the value (it is 2D)");
  const int f = tuning.downsample;
  const ScalarGrid values = physicalValues(volume);
  VesselShiftField out;
  VesselShiftStats& st = out.stats;

  // 1. Search.
  auto t0 = Clock::now();
  VesselnessOptions search = tuning.weight;
  search.polarity = VesselPolarity::Bright;  // the mapped data: vessels are bright in the widget
  const ScalarGrid lattice = coarseLattice(values.dims, values.voxelToWorld, f);
  const glm::dvec3 cs = lattice.spacing();
  st.searchSigma = std::max(tuning.maxDiameter / 2.0, std::max({cs.x, cs.y, cs.z}));
  Search s{lattice, lattice};
  // The voxel nearest a lumen's axis: the brightest of its block, the darkest for dark vessels.
  const ScalarGrid brightest = [&] {
    if (tuning.weight.polarity == VesselPolarity::Bright) return blockMaximum(values, f);
    ScalarGrid negated = values;
    for (float& x : negated.v) x = -x;
    ScalarGrid darkest = blockMaximum(negated, f);
    for (float& x : darkest.v) x = -x;
    return darkest;
  }();
  // Beyond the largest vessel's radius: the cube then reaches past the wall of any vessel.
  const double backgroundRadius = tuning.maxDiameter / 2.0 + std::max({cs.x, cs.y, cs.z});
  const std::array<int, 3> all{s.response.dims[0] - 1, s.response.dims[1] - 1,
                               s.response.dims[2] - 1};
  const bool exhaustive = tuning.coarseStep == 0.0 || tuning.coarseStep <= tuning.step;
  const std::vector<double> coarse =
      candidates(tuning.shiftMin, tuning.shiftMax, exhaustive ? tuning.step : tuning.coarseStep);
  st.coarseCandidates = int(coarse.size());
  const double searchShare = 0.7;
  for (std::size_t c = 0; c < coarse.size(); ++c) {
    progress.checkCancel();
    progress(searchShare * double(c) / double(coarse.size()) * (exhaustive ? 1.0 : 0.5),
             "vessel shifts: searching");
    offer(s, values, brightest, w, coarse[c], f, st.searchSigma, backgroundRadius, search,
          {0, 0, 0}, all, [](std::size_t) { return true; });
  }
  if (!exhaustive) {
    const ScalarGrid coarseWinner = s.winner;
    float top = 0.0f;
    for (float r : s.response.v) top = std::max(top, r);
    // Voxels whose winning response is negligible carry noise, not vessels: they would ask for
    // fine candidates everywhere.
    const float significant = 0.01f * top;
    const int pad = int(std::ceil(4.0 * st.searchSigma / std::min({cs.x, cs.y, cs.z}))) + 1;
    const std::vector<double> fine = candidates(tuning.shiftMin, tuning.shiftMax, tuning.step);
    for (std::size_t c = 0; c < fine.size(); ++c) {
      const double t = fine[c];
      if (std::find(coarse.begin(), coarse.end(), t) != coarse.end()) continue;
      progress.checkCancel();
      progress(searchShare * (0.5 + 0.5 * double(c) / double(fine.size())),
               "vessel shifts: refining");
      auto near = [&](std::size_t n) {
        return s.response.v[n] > significant &&
               std::abs(double(coarseWinner.v[n]) - t) < tuning.coarseStep;
      };
      std::array<int, 3> lo{all[0] + 1, all[1] + 1, all[2] + 1}, hi{-1, -1, -1};
      for (int k = 0; k <= all[2]; ++k)
        for (int j = 0; j <= all[1]; ++j)
          for (int i = 0; i <= all[0]; ++i)
            if (near(s.response.index(i, j, k))) {
              const std::array<int, 3> q{i, j, k};
              for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], q[a]);
                hi[a] = std::max(hi[a], q[a]);
              }
            }
      if (hi[0] < 0) continue;
      std::size_t box = 1;
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::max(0, lo[a] - pad);
        hi[a] = std::min(all[a], hi[a] + pad);
        box *= std::size_t(hi[a] - lo[a] + 1);
      }
      ++st.fineCandidates;
      st.fineVoxels += box;
      offer(s, values, brightest, w, t, f, st.searchSigma, backgroundRadius, search, lo, hi, near);
    }
  }
  st.searchMilliseconds = msSince(t0);

  // 3 (first, it is independent): the raw data's multi-scale vesselness, on the coarse lattice.
  t0 = Clock::now();
  progress(searchShare, "vessel shifts: vesselness of the data");
  progress.checkCancel();
  VesselnessOptions raw = tuning.weight;
  ScalarGrid v = downsampleGrid(vesselness(values, raw), f);
  st.weightReference = quantileOfPositive(v, tuning.weightQuantile);
  const float inv = st.weightReference > 0.0 ? float(1.0 / st.weightReference) : 0.0f;
  for (float& x : v.v) x *= inv;
  // A ramp from a quarter to three quarters of the reference: CT noise and small tubular
  // texture give the raw data's vesselness a faint floor almost everywhere, which a plain clamp
  // would turn into shifts of tens of HU across a whole CTA.
  ScalarGrid clamped = v;
  for (float& x : clamped.v)
    x = std::clamp((x - kWeightFloor) / (1.0f - 2.0f * kWeightFloor), 0.0f, 1.0f);
  // Over the extension: the wall and the band around it keep the full shift (the apparent
  // lumen ends there), not a fraction of it.
  out.weight = maxFilter(clamped, tuning.extend);
  st.weightMilliseconds = msSince(t0);

  // 2. Extension by a weighted average; 3. weighting; 4. smoothing.
  t0 = Clock::now();
  progress(0.95, "vessel shifts: regularising");
  progress.checkCancel();
  const int threads = tuning.weight.threads;
  // Each voxel's winner counts by its response times the square of the raw data's normalised
  // vesselness there: the response alone also peaks off the axis, where a large shift makes a
  // vessel's partial-volume rim a hollow tube (the 410 HU cylinder of the tests wins +290 two
  // voxels off its axis, +30 on it); the raw vesselness peaks on the axis, and squared it lets
  // the axis's shift spread over the wall instead of the rim's.
  ScalarGrid confidence = s.response, weighted = s.response;
  for (std::size_t n = 0; n < weighted.count(); ++n) {
    confidence.v[n] *= v.v[n] * v.v[n];
    weighted.v[n] = confidence.v[n] * s.winner.v[n];
  }
  const ScalarGrid num = gaussianSmooth(weighted, tuning.extend, threads);
  const ScalarGrid den = gaussianSmooth(confidence, tuning.extend, threads);
  float denTop = 0.0f;
  for (float d : den.v) denTop = std::max(denTop, d);
  ScalarGrid field = makeGrid(num.dims, num.voxelToWorld);
  for (std::size_t n = 0; n < field.count(); ++n) {
    // Where no voxel nearby responded the average is undefined: 0 (the weight is 0 there too).
    const float extended = den.v[n] > 1e-6f * denTop ? num.v[n] / den.v[n] : 0.0f;
    field.v[n] = extended * out.weight.v[n];
  }
  out.shift = gaussianSmooth(field, tuning.smooth, threads);
  st.minShift = st.maxShift = 0.0;
  for (float x : out.shift.v) {
    st.minShift = std::min(st.minShift, double(x));
    st.maxShift = std::max(st.maxShift, double(x));
  }
  st.regulariseMilliseconds = msSince(t0);
  out.winner = std::move(s.winner);
  out.response = std::move(s.response);
  progress(1.0, "vessel shifts: done");
  return out;
}

}  // namespace easel
