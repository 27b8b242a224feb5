#include "fusion/abuffer/proxy_boxes.h"

#include "fusion/render/visible_boxes.h"

namespace easel {

ProxyBox proxyBox(const FusedJob& job, int i, const MinMaxGrid& grid, const TfLut& table) {
  const FusedVolume& v = job.volumes[std::size_t(i)];
  const auto box = visibleBox(*v.volume, grid, table, v.weight);
  if (!box) return {};
  return {box->lo, box->hi};
}

std::vector<ProxyBox> proxyBoxes(const FusedJob& job) {
  std::vector<ProxyBox> boxes;
  for (int i = 0; i < int(job.volumes.size()); ++i)
    boxes.push_back(proxyBox(job, i,
                             computeMinMaxGrid(*job.volumes[std::size_t(i)].volume, kExtentBlock),
                             job.classificationTable(i)));
  return boxes;
}

}  // namespace easel
