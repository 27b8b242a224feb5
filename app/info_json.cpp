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
                     HistogramScale scale) {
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
