#include "data/scene/vessel_settings.h"

#include <cmath>
#include <sstream>

#include "data/enum_names.h"
#include "data/error.h"

namespace easel {

namespace {
std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
bool positive(double v, double max) { return std::isfinite(v) && v > 0.0 && v <= max; }
}  // namespace

const char* vesselnessMeasureName(VesselnessMeasure m) {
  return m == VesselnessMeasure::SatoItk ? "sato-itk" : "sato-gamma";
}

std::optional<VesselnessMeasure> vesselnessMeasureFromName(const std::string& name) {
  return enumFromName(name, {VesselnessMeasure::SatoItk, VesselnessMeasure::SatoGamma},
                      vesselnessMeasureName);
}

const char* vesselPolarityName(VesselPolarity p) {
  return p == VesselPolarity::Bright ? "bright" : "dark";
}

std::optional<VesselPolarity> vesselPolarityFromName(const std::string& name) {
  return enumFromName(name, {VesselPolarity::Bright, VesselPolarity::Dark}, vesselPolarityName);
}

std::vector<double> VesselnessOptions::sigmas() const {
  std::vector<double> s;
  for (int i = 0; i < scales; ++i) s.push_back(sigma1 * std::pow(std::sqrt(2.0), double(i)));
  return s;
}

std::string VesselnessOptions::problem() const {
  if (!positive(sigma1, 100.0))
    return "vesselness sigma1 " + text(sigma1) + " mm must lie in (0, 100]";
  if (scales < 1 || scales > 16)
    return "vesselness scales " + std::to_string(scales) + " must lie in [1, 16]";
  if (!positive(alpha1, 1e6) || !positive(alpha2, 1e6))
    return "vesselness alpha1 " + text(alpha1) + " and alpha2 " + text(alpha2) +
           " must be positive and finite";
  if (!positive(gamma, 1e6) || !positive(alpha, 1e6))
    return "vesselness gamma " + text(gamma) + " and alpha " + text(alpha) +
           " must be positive and finite";
  if (threads < 0) return "vesselness threads " + std::to_string(threads) + " must be >= 0";
  return {};
}

void VesselnessOptions::validate(const std::string& where) const {
  if (const std::string p = problem(); !p.empty()) throw Error(where + ": " + p);
}

std::string VesselTuning::problem() const {
  if (!(std::isfinite(shiftMin) && std::isfinite(shiftMax) && shiftMin <= 0.0 && shiftMax >= 0.0 &&
        shiftMax - shiftMin <= 1e5))
    return "vessel shift range [" + text(shiftMin) + ", " + text(shiftMax) +
           "] HU must be finite, contain 0 and span at most 1e5";
  if (!positive(step, 1e5)) return "vessel shift step " + text(step) + " HU must be positive";
  if ((shiftMax - shiftMin) / step > 4096)
    return "vessel shift range [" + text(shiftMin) + ", " + text(shiftMax) + "] at step " +
           text(step) + " HU gives more than 4096 candidates";
  if (!(std::isfinite(coarseStep) && (coarseStep == 0.0 || coarseStep >= step)))
    return "vessel shift coarse step " + text(coarseStep) + " HU must be 0 or at least the step " +
           text(step);
  if (!positive(maxDiameter, 200.0))
    return "vessel maximum diameter " + text(maxDiameter) + " mm must lie in (0, 200]";
  if (downsample < 1 || downsample > 8)
    return "vessel shift downsample " + std::to_string(downsample) + " must lie in [1, 8]";
  if (!(std::isfinite(extend) && extend >= 0.0 && extend <= 100.0))
    return "vessel shift extension " + text(extend) + " mm must lie in [0, 100]";
  if (!(std::isfinite(smooth) && smooth >= 0.0 && smooth <= 100.0))
    return "vessel shift smoothing " + text(smooth) + " mm must lie in [0, 100]";
  if (!(weightQuantile > 0.0 && weightQuantile <= 1.0))
    return "vessel weight quantile " + text(weightQuantile) + " must lie in (0, 1]";
  return weight.problem();
}

void VesselTuning::validate(const std::string& where) const {
  if (const std::string p = problem(); !p.empty()) throw Error(where + ": " + p);
}

std::string VesselShiftSettings::problem() const {
  if (!enabled) return {};
  if (widget.empty()) return "vessel shifts need the label of the vessel widget ('widget')";
  if (!(strength >= 0.0 && strength <= 1.0))
    return "vessel shift strength " + text(strength) + " must lie in [0, 1]";
  if (!positive(colourRange, 1e5))
    return "vessel shift colour range " + text(colourRange) + " HU must be positive";
  return tuning.problem();
}

void VesselShiftSettings::validate(const std::string& where) const {
  if (const std::string p = problem(); !p.empty()) throw Error(where + ": " + p);
}

}  // namespace easel
