#pragma once
// The GPU side of a fused frame's volumes, shared by the BSP raycaster and the A-buffer resolve
// (shaders/fusion/volumes.glsl): one 3D texture per volume, kept while its voxels stay; the
// per-volume records; the TF tables as the rows of one texture, re-uploaded only on change.
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fusion/bsp/oriented_box.h"
#include "fusion/render/fused_job.h"
#include "renderer/gl/objects.h"
#include "renderer/raycast/skip_grid.h"
#include "renderer/raycast/volume_texture.h"

namespace easel {

// Throws LimitError when a compute dispatch needs more texture units than the GPU has:
// `frame` names the renderer's frame, `uses` what the units are for.
void requireComputeTextureUnits(int needed, const std::string& frame, const std::string& uses);

class FusedVolumeUploads {
 public:
  struct Entry {
    const void* bytes = nullptr;
    std::size_t byteSize = 0;
    std::uint64_t revision = 0;
    VolumeTexture gpu;
    MinMaxGrid grid;  // for the visible extent (kExtentBlock)
    // The visible extent in index space, for the table and weight it was found with: finding
    // it reads every brick, so visibleExtent() redoes it only when those change (a TF edit).
    std::vector<glm::vec4> extentTable;
    double extentLo = 0.0, extentHi = 0.0, extentWeight = -1.0;
    std::optional<fusion::OrientedBox> extent;
    bool used = false;
  };

  // Uploads the volumes not on the GPU yet (or edited since) and lets go of the others.
  void sync(const std::vector<FusedVolume>& volumes);
  Entry& at(const Volume* v) { return *entries_.at(v); }
  // The index box of the bricks `table` (with the volume's weight) can give opacity
  // (visibleBox), found again only when the table or weight changed.
  const std::optional<fusion::OrientedBox>& visibleExtent(const FusedVolume& v, const TfLut& table);

  // The records and table texture for these volumes, their tables (one per volume, all the
  // same size) and the common step dt. Throws easel::Error when table sizes differ.
  void write(const std::vector<FusedVolume>& volumes, const std::vector<TfLut>& tables, double dt);
  // Volume i's texture on unit i, the tables on unit n, the records on SSBO binding 4.
  void bind(const std::vector<FusedVolume>& volumes);

 private:
  Entry& upload(const Volume& v);

  std::map<const Volume*, std::unique_ptr<Entry>> entries_;
  gl::Buffer records_;
  gl::Texture tables_;
  std::vector<glm::vec4> tablesContents_;
  glm::ivec2 tablesSize_{0, 0};  // entries per table, tables
};

}  // namespace easel
