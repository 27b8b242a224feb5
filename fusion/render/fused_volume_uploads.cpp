#include "fusion/render/fused_volume_uploads.h"

#include <glm/matrix.hpp>

#include "data/error.h"
#include "fusion/render/fused_params.h"
#include "fusion/render/visible_boxes.h"
#include "renderer/gl/context.h"

namespace easel {

void requireComputeTextureUnits(int needed, const std::string& frame, const std::string& uses) {
  GLint units = 0;
  glGetIntegerv(GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS, &units);
  if (needed > units)
    throw LimitError("the " + frame + " needs " + std::to_string(needed) + " texture units (" +
                     uses + "); this GPU has GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS = " +
                     std::to_string(units));
}

FusedVolumeUploads::Entry& FusedVolumeUploads::upload(const Volume& v) {
  auto& slot = entries_[&v];
  // The revision catches voxels edited in place (same buffer, same size).
  if (slot && slot->bytes == v.data() && slot->byteSize == v.byteSize() &&
      slot->revision == v.revision()) {
    slot->used = true;
    return *slot;
  }
  slot.reset();  // free the old texture before allocating the new one (GPU budget)
  auto e = std::make_unique<Entry>();
  e->bytes = v.data();
  e->byteSize = v.byteSize();
  e->revision = v.revision();
  e->gpu = uploadVolumeTexture(v);
  e->grid = computeMinMaxGrid(v, kExtentBlock);
  e->used = true;
  slot = std::move(e);
  return *slot;
}

const std::optional<fusion::OrientedBox>& FusedVolumeUploads::visibleExtent(const FusedVolume& v,
                                                                            const TfLut& table) {
  Entry& e = at(v.volume);
  if (e.extentWeight != v.weight || e.extentLo != table.lo || e.extentHi != table.hi ||
      e.extentTable != table.rgba) {
    e.extent = visibleBox(*v.volume, e.grid, table, v.weight);
    e.extentTable = table.rgba;
    e.extentLo = table.lo;
    e.extentHi = table.hi;
    e.extentWeight = v.weight;
  }
  return e.extent;
}

void FusedVolumeUploads::sync(const std::vector<FusedVolume>& volumes) {
  for (auto& [v, e] : entries_) e->used = false;
  for (const FusedVolume& v : volumes) upload(*v.volume);
  std::erase_if(entries_, [](const auto& e) { return !e.second->used; });
}

void FusedVolumeUploads::write(const std::vector<FusedVolume>& volumes,
                               const std::vector<TfLut>& tables, double dt) {
  const int n = int(volumes.size());
  if (n == 0) return;
  const int tableSize = int(tables[0].rgba.size());
  std::vector<FusedVolumeRecord> records;
  std::vector<glm::vec4> tableTexels;
  for (int i = 0; i < n; ++i) {
    const FusedVolume& fv = volumes[std::size_t(i)];
    const TfLut& t = tables[std::size_t(i)];
    if (int(t.rgba.size()) != tableSize)
      throw Error(fv.name + ": its TF table has " + std::to_string(t.rgba.size()) +
                  " entries, the first volume's " + std::to_string(tableSize) +
                  "; fused tables must share one size");
    tableTexels.insert(tableTexels.end(), t.rgba.begin(), t.rgba.end());
    FusedVolumeRecord rec{};
    const glm::dmat4 w2i = glm::inverse(fv.volume->voxelToWorld);
    rec.worldToIndex = glm::mat4(w2i);
    rec.gradientToWorld = glm::mat4(glm::dmat4(glm::transpose(glm::dmat3(w2i))));
    const auto& d = fv.volume->dims();
    rec.dims = glm::ivec4(d[0], d[1], d[2], 0);
    rec.valueMap = at(fv.volume).gpu.valueMap;
    const double scale = double(tableSize - 1) / (t.hi - t.lo);
    rec.table = glm::vec4(float(t.lo), float(scale), float(tableSize), float(i));
    rec.sampling = glm::vec4(float(fv.weight), float(dt / fv.opacityUnitDistance), 0.0f, 0.0f);
    records.push_back(rec);
  }
  gl::writeBuffer(records_, records.data(), records.size() * sizeof(FusedVolumeRecord),
                  "fused volume records");
  if (tables_ && tableTexels == tablesContents_) return;
  if (!tables_ || tablesSize_ != glm::ivec2(tableSize, n)) {
    tables_ = gl::Texture();
    tablesSize_ = glm::ivec2(tableSize, n);
    tables_ = gl::Texture::create2D(
        GL_RGBA32F, tableSize, n, tableTexels.size() * 16,
        "fused TF tables (" + std::to_string(n) + " x " + std::to_string(tableSize) + ")");
  }
  glTextureSubImage2D(tables_.id(), 0, 0, 0, tableSize, n, GL_RGBA, GL_FLOAT, tableTexels.data());
  glTextureParameteri(tables_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(tables_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl::checkError("uploading the fused TF tables");
  tablesContents_ = std::move(tableTexels);
}

void FusedVolumeUploads::bind(const std::vector<FusedVolume>& volumes) {
  const int n = int(volumes.size());
  if (n == 0) return;
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, records_.id());
  for (int i = 0; i < n; ++i)
    glBindTextureUnit(GLuint(i), at(volumes[std::size_t(i)].volume).gpu.texture.id());
  glBindTextureUnit(GLuint(n), tables_.id());
}

}  // namespace easel
