#include "app/info_json.h"

#include <nlohmann/json.hpp>

#include "data/volume_report.h"

namespace easel::app {

namespace {

using Json = nlohmann::json;

Json vec3(const glm::dvec3& p) { return Json::array({p.x, p.y, p.z}); }

// Edges has one entry more than counts: bin i is [edges[i], edges[i+1]), the last bin closed.
Json histogramJson(const Histogram& h, HistogramScale scale) {
  Json edges = Json::array();
  for (int b = 0; b <= h.bins.count; ++b) edges.push_back(h.bins.lo + b * h.bins.width);
  return {{"bins", h.bins.count},   {"edges", edges},
          {"counts", h.counts},     {"nonFinite", h.nonFinite},
          {"scale", histogramScaleName(scale)}, {"heights", h.heights(scale)}};
}

}  // namespace

std::string infoJson(const Volume& v, const std::vector<DicomSeriesInfo>& series,
                     const Histogram& global, const std::optional<InfoRegion>& region,
                     const std::optional<JointHistogram>& joint, HistogramScale scale) {
  const auto& d = v.dims();
  const ValueRange sr = v.storedRange(), pr = v.valueRange();
  const Bounds b = v.worldBounds();
  const glm::dvec3 s = v.spacing();
  Json axes = Json::array();
  for (int a = 0; a < 3; ++a) axes.push_back(vec3(glm::dvec3(v.voxelToWorld[a]) / s[a]));
  Json j = {
      {"source", v.source},
      {"dimensions", Json::array({d[0], d[1], d[2]})},
      {"components", v.components()},
      {"voxelType", voxelTypeName(v.type())},
      {"spacing", vec3(s)},
      {"origin", vec3(glm::dvec3(v.voxelToWorld[3]))},
      {"orientation", orientationCode(v)},
      {"fileFrame", v.frameNote},
      {"axes", axes},
      {"worldBounds", {{"min", vec3(b.min)}, {"max", vec3(b.max)}}},
      {"storedRange", Json::array({sr.min, sr.max})},
      {"rescale", {{"slope", v.rescaleSlope}, {"intercept", v.rescaleIntercept}}},
      {"valueRange", Json::array({pr.min, pr.max})},
      {"nonFinite", v.nonFiniteCount()},
      {"warnings", v.warnings},
      {"histogram", histogramJson(global, scale)},
  };
  if (v.components() > 1) {
    Json channels = Json::array();
    for (int c = 0; c < v.components(); ++c) {
      const ValueRange r = v.channelRange(c);
      channels.push_back({{"name", v.channelName(c)},
                          {"rescale", {{"slope", v.slopeOf(c)}, {"intercept", v.interceptOf(c)}}},
                          {"valueRange", Json::array({r.min, r.max})}});
    }
    j["channels"] = channels;
  }
  if (joint) {
    auto axis = [](const HistogramBins& bins, int channel, const std::string& name) {
      Json edges = Json::array();
      for (int i = 0; i <= bins.count; ++i) edges.push_back(bins.lo + i * bins.width);
      return Json{{"channel", channel}, {"name", name}, {"bins", bins.count}, {"edges", edges}};
    };
    // counts[iy][ix]: rows along y.
    Json rows = Json::array();
    for (int iy = 0; iy < joint->y.count; ++iy) {
      Json row = Json::array();
      for (int ix = 0; ix < joint->x.count; ++ix) row.push_back(joint->at(ix, iy));
      rows.push_back(row);
    }
    j["jointHistogram"] = {{"x", axis(joint->x, joint->channelX, joint->nameX)},
                           {"y", axis(joint->y, joint->channelY, joint->nameY)},
                           {"counts", rows},
                           {"nonFinite", joint->nonFinite}};
  }
  if (series.size() > 1) {
    Json list = Json::array();
    for (const auto& e : series)
      list.push_back({{"seriesUid", e.seriesUid}, {"modality", e.modality},
                      {"slices", e.sliceCount}, {"description", e.description}});
    j["series"] = list;
  }
  if (region) {
    Json h = histogramJson(region->histogram, scale);
    h["box"] = {{"min", region->box.min}, {"max", region->box.max}};
    j["regionHistogram"] = h;
  }
  return j.dump(1) + "\n";
}

}  // namespace easel::app
