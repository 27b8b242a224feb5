#include "app/vessel_options.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "data/error.h"

namespace easel::app {

void addVesselOptions(CLI::App& cmd, VesselOptions& o) {
  cmd.add_option("--vessel-widget", o.widget,
                 "Shift the widget with this label locally to follow the vessels' contrast");
  cmd.add_option("--vessel-strength", o.strength,
                 "Vessel shift strength k in [0, 1] (0: the plain transfer function)");
  cmd.add_flag("--colour-by-shift", o.colourByShift, "Colour the vessel widget by the local shift");
  cmd.add_option("--shift-field", o.field, "A shift field written by `easel tune-vessels`");
  cmd.add_flag("--no-shift-cache", o.noCache,
               "Tune the shift field again instead of reading "
               "the disk cache");
  cmd.add_option("--max-vessel-diameter", o.maxDiameter,
                 "Largest vessel diameter in mm (sets the tuning's search scale)");
}

void applyVesselOptions(const VesselOptions& o, Scene& scene) {
  if (!o.given()) return;
  VolumeEntry* entry = nullptr;
  for (VolumeEntry& v : scene.volumes)
    if (v.visible) {
      entry = &v;
      break;
    }
  if (!entry) return;
  VesselShiftSettings& s = entry->vesselShift;
  if (!o.widget.empty()) {
    s.enabled = true;
    s.widget = o.widget;
  }
  if (!s.enabled)
    throw Error(
        "--vessel-strength, --colour-by-shift, --shift-field, --no-shift-cache and "
        "--max-vessel-diameter need a vessel widget: give --vessel-widget LABEL or a "
        "scene whose volume has a \"vessel_shift\" block");
  if (o.strength) s.strength = *o.strength;
  if (o.colourByShift) s.colourByShift = true;
  if (!o.field.empty()) s.field = o.field;
  if (o.noCache) s.cache = false;
  if (o.maxDiameter) s.tuning.maxDiameter = *o.maxDiameter;
  s.validate("command line");
}

void printVesselShift(const Frame& frame) {
  const VesselShiftJob& vs = frame.job.vesselShift;
  if (!vs.field) return;
  const ScalarGrid& g = *vs.field;
  const glm::dvec2 r = vs.range();
  std::printf(
      "vessel shifts: widget %d ('%s'), strength %.2f%s; field %dx%dx%d (%zu bytes), "
      "k*shift in [%.1f, %.1f] HU\n",
      vs.widget, frame.job.tf.widgets()[std::size_t(vs.widget)].label.c_str(), vs.strength,
      vs.colourByShift ? ", coloured by shift" : "", g.dims[0], g.dims[1], g.dims[2],
      g.v.size() * sizeof(float), r.x, r.y);
  const ShiftCacheReport& c = frame.shiftCache;
  if (!c.file.empty())
    std::printf("  cache %s: %s%s\n", c.file.string().c_str(),
                c.hit ? "hit" : ("miss (" + c.miss + "), tuned now").c_str(),
                c.writeError.empty() ? "" : ("; not stored: " + c.writeError).c_str());
  else if (!frame.shiftSource.empty())
    std::printf("  field read from %s\n", frame.shiftSource.c_str());
  if (frame.shiftStats.coarseCandidates > 0) {  // tuned by this run
    const VesselShiftStats& st = frame.shiftStats;
    std::printf(
        "  tuning: %d coarse + %d fine candidates at sigma %.2f mm; search %.0f ms, "
        "raw vesselness %.0f ms, regularisation %.0f ms\n",
        st.coarseCandidates, st.fineCandidates, st.searchSigma, st.searchMilliseconds,
        st.weightMilliseconds, st.regulariseMilliseconds);
  }
}

Progress stderrProgress() {
  auto last = std::make_shared<std::pair<int, std::string>>(-1, "");
  Progress p;
  p.report = [last](double f, const std::string& stage) {
    const int tenth = int(f * 10.0);
    if (tenth == last->first && stage == last->second) return;
    *last = {tenth, stage};
    std::fprintf(stderr, "easel: %s %3.0f%%\n", stage.c_str(), 100.0 * f);
  };
  return p;
}

}  // namespace easel::app
