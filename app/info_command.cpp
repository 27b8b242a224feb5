// easel info PATH: what a study is, before anyone renders it.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <regex>

#include "app/commands.h"
#include "app/info_json.h"
#include "data/error.h"
#include "data/histogram_format.h"
#include "data/channels.h"
#include "data/io/dicom_dual_energy.h"
#include "data/io/dicom_series.h"
#include "data/joint_histogram.h"
#include "data/io/load_volume.h"
#include "data/volume_histograms.h"
#include "data/volume_report.h"
#include "renderer/frame_setup.h"

namespace easel::app {

namespace {

struct InfoOptions {
  std::string input, series, region;
  std::string joint;  // "A,B": the joint histogram of two channels
  int bins = 24;  // one screen of text bars
  bool log = false, linear = false, json = false, dualEnergy = false;
};

// --joint A,B as two channel indices of v.
std::pair<int, int> jointChannels(const std::string& text, const Volume& v) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    throw Error("--joint '" + text + "': expected two channels, e.g. \"80 kV,140 kV\" or 0,1");
  return {channelIndex(v, text.substr(0, comma), "--joint"),
          channelIndex(v, text.substr(comma + 1), "--joint")};
}

VoxelBox parseRegion(const std::string& text, const std::array<int, 3>& dims) {
  // Nine digits at most, so that std::stoi cannot overflow.
  static const std::string n = R"((-?\d{1,9}))";
  static const std::regex re(n + "," + n + "," + n + "," + n + "," + n + "," + n);
  std::smatch m;
  if (!std::regex_match(text, m, re))
    throw Error("--region '" + text +
                "': expected x0,y0,z0,x1,y1,z1, six voxel indices of a half-open box");
  VoxelBox box;
  for (int a = 0; a < 3; ++a) {
    box.min[a] = std::stoi(m[1 + a]);
    box.max[a] = std::stoi(m[4 + a]);
  }
  try {
    checkVoxelBox(box, dims);
  } catch (const Error& e) {
    throw Error("--region '" + text + "': " + e.what());
  }
  return box;
}

std::string histogramTitle(const std::string& what, const Histogram& h, HistogramScale s) {
  return what + " (value, " + histogramScaleName(s) + "-scaled bars, " +
         std::to_string(h.bins.count) + " bins):\n";
}

std::string formatKv(double kvp) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g kV", kvp);
  return buf;
}

void runInfo(const InfoOptions& o) {
  if (o.log && o.linear) throw Error("--log and --linear contradict each other");
  if (o.bins < 1 || o.bins > kMaxHistogramBins)
    throw Error("--bins " + std::to_string(o.bins) + ": must be 1.." +
                std::to_string(kMaxHistogramBins));
  const HistogramScale scale = o.linear ? HistogramScale::Linear : HistogramScale::Log;
  std::vector<DicomSeriesInfo> series;
  if (std::filesystem::is_directory(o.input)) series = listDicomSeries(o.input);
  if (series.size() > 1 && !o.json) {
    std::printf("DICOM directory with %zu series:\n", series.size());
    for (const auto& s : series)
      std::printf("  %-64s %-4s %4d slices  %s%s\n", s.seriesUid.c_str(), s.modality.c_str(),
                  s.sliceCount, s.description.c_str(),
                  std::isnan(s.kvp) ? "" : ("  (" + formatKv(s.kvp) + ")").c_str());
    for (const DualEnergyPair& p : findDualEnergyPairs(o.input))
      std::printf("dual-energy pair: %s (%s) + %s (%s): open both with --dual-energy\n",
                  p.low.seriesUid.c_str(), formatKv(p.low.kvp).c_str(), p.high.seriesUid.c_str(),
                  formatKv(p.high.kvp).c_str());
  }
  Scene scene = sceneForInput(o.input);
  scene.volumes[0].series = o.series;
  if (o.dualEnergy) {
    if (scene.volumes[0].file.empty())
      throw Error("--dual-energy opens a DICOM folder holding a dual-energy pair");
    scene.volumes[0].dualEnergy = true;
  }
  const Volume v = loadSceneVolume(scene.volumes[0]);
  std::optional<JointHistogram> joint;
  if (!o.joint.empty()) {
    const auto [cx, cy] = jointChannels(o.joint, v);
    joint = jointHistogram(v, cx, cy, o.bins, o.bins);
  }

  // Bricks only pay off when a region is asked for; without them no bin count hits their limit.
  const int brickSize = o.region.empty() ? 0 : HistogramOptions{}.brickSize;
  std::optional<VoxelBox> box;
  if (!o.region.empty()) box = parseRegion(o.region, v.dims());
  const auto histograms = v.histograms({o.bins, brickSize});
  const Histogram& global = histograms->global();
  std::optional<InfoRegion> region;
  if (box) region = InfoRegion{*box, histograms->region(v, *box)};
  if (o.json) {
    std::fputs(infoJson(v, series, global, region, joint, scale).c_str(), stdout);
    return;
  }
  std::fputs(describeVolume(v).c_str(), stdout);
  std::fputs((histogramTitle("histogram", global, scale) + formatHistogram(global, scale)).c_str(),
             stdout);
  if (joint) {
    std::printf("joint histogram of '%s' (x) and '%s' (y), %d x %d bins:\n", joint->nameX.c_str(),
                joint->nameY.c_str(), joint->x.count, joint->y.count);
    std::fputs(formatJointHistogram(*joint, scale).c_str(), stdout);
  }
  if (region) {
    const VoxelBox& b = region->box;
    char what[160];
    std::snprintf(what, sizeof what, "region [%d, %d) x [%d, %d) x [%d, %d), %zu voxels", b.min[0],
                  b.max[0], b.min[1], b.max[1], b.min[2], b.max[2], b.voxelCount());
    std::fputs((histogramTitle(what, region->histogram, scale) +
                formatHistogram(region->histogram, scale))
                   .c_str(),
               stdout);
  }
}

}  // namespace

void addInfoCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Print dimensions, voxel type, spacing, bounds, orientation, values, histogram");
  cmd->add_option("input", o->input, "Volume file, DICOM directory or phantom:NAME")->required();
  cmd->add_option("--series", o->series, "DICOM SeriesInstanceUID to load from a directory");
  cmd->add_option("--bins", o->bins,
                  "Histogram bins (default 24; integer data gets at most one per stored value)");
  cmd->add_flag("--log", o->log, "Log-scaled histogram bars (the default)");
  cmd->add_flag("--linear", o->linear, "Linear histogram bars");
  cmd->add_option("--region", o->region,
                  "Also print the histogram of the voxel box x0,y0,z0,x1,y1,z1 (half-open: "
                  "x0 <= i < x1, ...)");
  cmd->add_option("--joint", o->joint,
                  "Also print the joint histogram of two channels A,B (names or indices) of a "
                  "multi-channel volume, --bins per axis");
  cmd->add_flag("--dual-energy", o->dualEnergy,
                "The input is a DICOM folder holding a dual-energy pair: open it as one "
                "two-channel volume");
  cmd->add_flag("--json", o->json, "Print the report as JSON, histogram edges and counts included");
  cmd->callback([o, &exitCode] {
    runInfo(*o);
    exitCode = 0;
  });
}

}  // namespace easel::app
