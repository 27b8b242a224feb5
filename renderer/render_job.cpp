#include "renderer/render_job.h"

#include <algorithm>
#include <cmath>

#include <glm/matrix.hpp>

#include "data/error.h"

namespace easel {

TfLut2D RenderJob::classificationTable2D() const {
  const int nx = settings.tfTableSize, ny = table2DRows(tf.axes(), settings.tfTableSize);
  const TfLut2D t = tf.bake2D(nx, ny);
  return opacityPerSample() ? t : t.withCorrectedOpacity(stepInUnits());
}

ConditionTables RenderJob::conditionTables(const ConditionProgram& program) const {
  return bakeConditionTables(tf, program, lut.lo, lut.hi, settings.tfTableSize);
}

glm::dmat4 VesselShiftJob::volumeToField(const Volume& v) const {
  return glm::inverse(field->voxelToWorld) * v.voxelToWorld;
}

glm::dmat4 RoiJob::volumeToDistance(const Volume& v) const {
  return glm::inverse(distance->voxelToWorld) * v.voxelToWorld;
}

glm::dvec2 VesselShiftJob::range() const {
  if (!field) return glm::dvec2(0.0);
  if (rangeField_ != field) {
    fieldRange_ = glm::dvec2(0.0);
    for (float s : field->v) {
      fieldRange_.x = std::min(fieldRange_.x, double(s));
      fieldRange_.y = std::max(fieldRange_.y, double(s));
    }
    rangeField_ = field;
  }
  // Strength is in [0, 1]: scaling keeps the order of the extremes.
  return strength * fieldRange_;
}

ShiftTables RenderJob::shiftTables() const {
  return bakeShiftTables(tf, vesselShift.widget, lut.lo, lut.hi, settings.tfTableSize);
}

double RenderJob::maxOpacity(double a, double b) const {
  if (shifted()) {
    // The widgets' bounds, the vessel widget's over the shifted interval, widened by one table
    // step each side: the tables interpolate between entries read inside that interval.
    const glm::dvec2 r = vesselShift.range();
    const double slack = (lut.hi - lut.lo) / std::max(1, settings.tfTableSize - 1);
    double top = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < tf.widgets().size(); ++i) {
      const Widget& w = tf.widgets()[i];
      const double m = int(i) == vesselShift.widget
                           ? w.maxOpacity(a - slack + r.x, b + slack + r.y)
                           : w.maxOpacity(a - slack, b + slack);
      top = std::max(top, m);
      sum += m;
    }
    return tf.combineRule() == CombineRule::Additive ? std::min(1.0, sum) : top;
  }
  if (analyticEvaluation() || tf.is2D() || conditioned()) return tf.maxOpacity(a, b);
  return lut.maxOpacity(a, b);
}

PreIntegrationTable RenderJob::preIntegrationTable() const {
  double lo = lut.lo, hi = lut.hi;
  if (volume) {
    const ValueRange r = volume->valueRange();
    if (std::isfinite(r.min) && std::isfinite(r.max)) {
      lo = std::min(lo, r.min);
      hi = std::max(hi, r.max);
    }
  }
  // Resampling the table is exact where it was defined and clamps like it beyond.
  TfLut wide;
  wide.lo = lo;
  wide.hi = hi;
  const int n = std::max(int(lut.rgba.size()), settings.tfTableSize);
  wide.rgba.resize(std::size_t(n));
  for (int i = 0; i < n; ++i)
    wide.rgba[std::size_t(i)] = glm::vec4(
        tf.widgets().empty() ? lut.sample(lo + (hi - lo) * i / (n - 1))
                             : tf.evaluate(lo + (hi - lo) * i / (n - 1)));
  return buildPreIntegrationTable(wide, settings.preIntegrationSize, worldStep(),
                                  opacityUnitDistance);
}

void RenderJob::checkSupported() const {
  const bool widgets = !tf.widgets().empty();
  const std::string name = tf.name().empty() ? "the transfer function" : "'" + tf.name() + "'";
  if (analyticEvaluation() && !widgets)
    throw Error("analytic transfer-function evaluation needs the function's widgets; this job "
                "has only a table (use tf_evaluation \"table\")");
  if (volume) checkChannels(name);
  if (tf.is2D() && settings.classification == Classification::PreIntegrated)
    throw Error(name + " is 2D: pre-integration is defined for 1D functions (use "
                "classification \"post\")");
  if (tf.axes() == WidgetAxes::ValueGradient && settings.classification == Classification::Pre)
    throw Error(name + " is 2D over gradient magnitude, which does not exist at single voxels: "
                "pre-classification needs a 1D function (use classification \"post\")");
  if (tf.axes() == WidgetAxes::TwoChannels && settings.classification == Classification::Pre)
    throw Error(name + " is 2D over two channels; pre-classification is implemented for 1D "
                "functions only (use classification \"post\")");
  if (settings.classification == Classification::Pre &&
      settings.kernel == Kernel::TricubicBSpline)
    throw Error("pre-classification interpolates classified voxels trilinearly; it has no "
                "cubic form (use kernel \"trilinear\" or \"nearest\")");
  if (settings.classification == Classification::PreIntegrated &&
      settings.tfEvaluation == TfEvaluation::Analytic)
    throw Error("pre-integration integrates the baked table; it has no analytic form (use "
                "tf_evaluation \"table\")");
  if (lut.rgba.size() < 2 && !tf.is2D())
    throw Error("render job has no transfer-function table");
  if (conditioned()) checkConditions(name);
  if (boundaryAware()) checkBoundaryAware(name);
  if (shifted()) checkVesselShift(name);
  if (roiDeEmphasis()) checkRoi(name);
  settings.clipping.validate("render settings");
}

void RenderJob::checkRoi(const std::string& name) const {
  if (settings.classification == Classification::PreIntegrated)
    throw Error("regions of interest de-emphasise each sample before opacity correction; "
                "pre-integrated segments are corrected already: use classification \"post\" "
                "or \"pre\" with " + name);
  if (const std::string why = roi.deEmphasis.problem(); !why.empty())
    throw Error("region-of-interest de-emphasis: " + why);
  if (roi.distance->count() == 0)
    throw Error("region-of-interest de-emphasis has an empty distance grid");
}

void RenderJob::checkChannels(const std::string& name) const {
  const int n = volume->components();
  const std::string source = volume->source.empty() ? "the volume" : "'" + volume->source + "'";
  if (tf.axes() == WidgetAxes::TwoChannels && n != 2)
    throw Error(name + " is 2D over two channels, but " + source + " has " + std::to_string(n) +
                (n == 1 ? " channel: give the volume two (\"channels\" or \"dual_energy\")"
                        : " channels: pick two with \"tf_channels\""));
  if (tf.axes() != WidgetAxes::TwoChannels && n != 1)
    throw Error(source + " has " + std::to_string(n) + " channels, and " + name +
                " reads one: pick it with \"tf_channels\", or use a function over two "
                "channels");
}

void RenderJob::checkVesselShift(const std::string& name) const {
  if (settings.classification != Classification::Post)
    throw Error("vessel shifts move the vessel widget per sample after reconstruction: use "
                "classification \"post\"");
  if (tf.is2D())
    throw Error(name + " is 2D; vessel shifts move a 1D vessel widget along the value axis");
  if (analyticEvaluation())
    throw Error("vessel shifts are evaluated through tables: use tf_evaluation \"table\"");
  if (conditioned())
    throw Error(name + " has spatial conditions; they are not combined with vessel shifts: use "
                "one or the other");
  if (boundaryAware())
    throw Error("vessel shifts are not combined with boundary-aware reconstruction: use one or "
                "the other");
  const int w = vesselShift.widget;
  if (w < 0 || w >= int(tf.widgets().size()) || tf.widgets()[std::size_t(w)].is2D() ||
      tf.widgets()[std::size_t(w)].role != WidgetRole::Visual)
    throw Error(name + ": the vessel shift names widget " + std::to_string(w) +
                ", which is not a drawn 1D widget of the function");
  if (!(vesselShift.strength >= 0.0 && vesselShift.strength <= 1.0))
    throw Error("vessel shift strength " + std::to_string(vesselShift.strength) +
                " must lie in [0, 1]");
  if (!(vesselShift.colourRange > 0.0))
    throw Error("vessel shift colour range must be positive");
}

void RenderJob::checkBoundaryAware(const std::string& name) const {
  settings.boundaryAware.validate("render settings");
  if (settings.classification != Classification::Post)
    throw Error("boundary-aware reconstruction classifies each feature's own signal after "
                "reconstructing it: use classification \"post\"");
  if (settings.kernel != Kernel::Trilinear)
    throw Error("boundary-aware reconstruction has its own kernels (trilinear inside materials, "
                "a wide one at boundaries): use kernel \"trilinear\"");
  if (conditioned())
    throw Error(name + " has spatial conditions; they are not combined with boundary-aware "
                "reconstruction: use one or the other");
  const int features = boundary ? boundary->features.count() : 0;
  if (!boundary || boundary->features.n != settings.tfTableSize ||
      boundary->support.size() != std::size_t((features + 3) / 4) ||
      !(boundary->support.front().grid ==
        NmdGrid::forVolume(volume->dims(), featureSupportOptions())))
    throw Error(name + " is drawn with boundary-aware reconstruction but the job has no feature "
                "support over this volume (compute it with computeBoundaryAware)");
}

void RenderJob::checkConditions(const std::string& name) const {
  tf.conditions.validate(name + "'s spatial conditions");
  if (settings.classification != Classification::Post)
    throw Error(name + " has spatial conditions, which act on each widget's contribution after "
                "reconstruction: use classification \"post\"");
  const std::vector<std::string> materials = tf.conditions.materials();
  if (!nmd || nmd->materials != materials ||
      !(nmd->grid == NmdGrid::forVolume(volume->dims(), tf.conditions.nmd)))
    throw Error(name + " has spatial conditions but the job has no neighbourhood meta-data of "
                "their materials over this volume (compute it with classify/nmd_cache.h)");
}

void setTransferFunction(RenderJob& job, const TransferFunction& tf) {
  job.tf = tf;
  job.opacityUnitDistance = tf.opacityUnitDistance;
  if (!tf.is2D()) job.lut = tf.bake(job.settings.tfTableSize);
  else job.lut = TfLut{};
}

}  // namespace easel
