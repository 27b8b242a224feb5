#include "fusion/render/fused_raycaster.h"

#include <algorithm>
#include <chrono>
#include <optional>

#include <glm/matrix.hpp>

#include "data/error.h"
#include "fusion/render/fused_params.h"
#include "fusion/render/region_tiles.h"
#include "renderer/gl/context.h"
#include "renderer/raycast/skip_grid.h"

namespace easel {

struct FusedRaycaster::VolumeUpload {
  const void* bytes = nullptr;
  std::size_t byteSize = 0;
  std::uint64_t revision = 0;
  VolumeTexture gpu;
  MinMaxGrid grid;  // for the visible extent (kExtentBlock)
  // The visible extent in index space, for the table and weight it was found with: finding it
  // reads every brick, so it is redone only when those change (a TF edit), not per frame.
  std::vector<glm::vec4> extentTable;
  double extentLo = 0.0, extentHi = 0.0, extentWeight = -1.0;
  std::optional<fusion::OrientedBox> extent;
  bool used = false;
};

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool sameBoxes(const std::vector<fusion::OrientedBox>& a,
               const std::vector<fusion::OrientedBox>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].indexToWorld != b[i].indexToWorld || a[i].lo != b[i].lo || a[i].hi != b[i].hi)
      return false;
  return true;
}

// A buffer that grows to fit and is rewritten each frame (regions change order with the eye).
void writeBuffer(gl::Buffer& buffer, const void* data, std::size_t bytes, const char* label) {
  bytes = std::max<std::size_t>(bytes, 16);  // SSBOs must not be empty
  if (!buffer || buffer.size() < bytes) {
    buffer = gl::Buffer();
    buffer = gl::Buffer::create(bytes, nullptr, GL_DYNAMIC_STORAGE_BIT, label);
  }
  if (data) glNamedBufferSubData(buffer.id(), 0, GLsizeiptr(bytes), data);
}

}  // namespace

FusedRaycaster::FusedRaycaster() {
  const gl::Context* context = gl::currentContext();
  if (!context) throw Error("the fused raycaster needs a current GL context");
  maxSpecialised_ =
      context->isSoftware() ? kSoftwareSpecialisedCombos : kMaxSpecialisedCombos;
  params_ = gl::Buffer::create(sizeof(FusedParams), nullptr, GL_DYNAMIC_STORAGE_BIT,
                               "fused raycast parameters (uniform block)");
}

FusedRaycaster::~FusedRaycaster() = default;

FusedRaycaster::VolumeUpload& FusedRaycaster::upload(const Volume& v) {
  auto& slot = uploads_[&v];
  // The revision catches voxels edited in place (same buffer, same size).
  if (slot && slot->bytes == v.data() && slot->byteSize == v.byteSize() &&
      slot->revision == v.revision()) {
    slot->used = true;
    return *slot;
  }
  slot.reset();  // free the old texture before allocating the new one (GPU budget)
  auto vu = std::make_unique<VolumeUpload>();
  vu->bytes = v.data();
  vu->byteSize = v.byteSize();
  vu->revision = v.revision();
  vu->gpu = uploadVolumeTexture(v);
  vu->grid = computeMinMaxGrid(v, kExtentBlock);
  vu->used = true;
  slot = std::move(vu);
  return *slot;
}

bool FusedRaycaster::updateTree(const FusedJob& job, const std::vector<TfLut>& tables,
                                double* ms) {
  FusedBoxes boxes;
  for (int i = 0; i < int(job.volumes.size()); ++i) {
    const FusedVolume& v = job.volumes[std::size_t(i)];
    VolumeUpload& vu = *uploads_.at(v.volume);
    const TfLut& table = tables[std::size_t(i)];
    if (vu.extentWeight != v.weight || vu.extentLo != table.lo || vu.extentHi != table.hi ||
        vu.extentTable != table.rgba) {
      vu.extent = visibleBox(*v.volume, vu.grid, table, v.weight);
      vu.extentTable = table.rgba;
      vu.extentLo = table.lo;
      vu.extentHi = table.hi;
      vu.extentWeight = v.weight;
    }
    if (!vu.extent) continue;
    fusion::OrientedBox b = *vu.extent;
    b.indexToWorld = v.volume->voxelToWorld;  // the transform may change without the TF
    boxes.boxes.push_back(b);
    boxes.volumeOf.push_back(i);
  }
  if (treeBuilt_ && sameBoxes(boxes.boxes, boxes_.boxes) && boxes.volumeOf == boxes_.volumeOf)
    return false;
  const auto t0 = Clock::now();
  tree_ = fusion::BspTree::build(boxes.boxes);
  *ms = msSince(t0);
  boxes_ = std::move(boxes);
  treeBuilt_ = true;
  // Each region's mask over volume indices, and its share of the work (its volume): what the
  // shader key is made from, fixed until the next rebuild.
  regionMasks_.clear();
  regionShares_.clear();
  for (const fusion::Region& r : tree_.regions()) {
    std::uint32_t m = 0;
    for (int b = 0; b < int(boxes_.volumeOf.size()); ++b)
      if (r.mask & (fusion::VolumeMask(1) << b)) m |= 1u << boxes_.volumeOf[std::size_t(b)];
    regionMasks_.push_back(m);
    regionShares_.push_back(r.cell.volume());
  }
  return true;
}

Image FusedRaycaster::render(const FusedJob& job, FusedStats* stats, FusionMode mode) {
  job.checkSupported();
  const RenderSettings& s = job.settings;
  if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
    throw Error("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                " is outside 1..16384");
  const int n = int(job.volumes.size());
  GLint units = 0;
  glGetIntegerv(GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS, &units);
  if (n + 3 > units)
    throw LimitError("the fused frame needs " + std::to_string(n + 3) +
                     " texture units (one per volume, the TF tables, two for meshes); this GPU "
                     "has GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS = " + std::to_string(units));

  // Uploads: volumes not in this job are let go (GPU budget).
  for (auto& [v, u] : uploads_) u->used = false;
  for (const FusedVolume& v : job.volumes) upload(*v.volume);
  std::erase_if(uploads_, [](const auto& e) { return !e.second->used; });

  // Each volume's table for this step, used by the extents and uploaded below.
  std::vector<TfLut> tables;
  for (int i = 0; i < n; ++i) tables.push_back(job.classificationTable(i));

  FusedStats st;
  st.bspRebuilt = updateTree(job, tables, &st.bspMilliseconds);
  st.regions = int(tree_.regions().size());
  st.visibleVolumes = int(boxes_.boxes.size());

  // Regions in front-to-back order.
  std::vector<int> order = job.camera.orthographic
                               ? tree_.frontToBackOrthographic(cameraBasis(job.camera).forward)
                               : tree_.frontToBack(job.camera.eye);
  std::map<std::uint32_t, std::uint32_t> caseOf;
  FusedShaderKey key = fusedShaderKey(s, n, !job.meshes.empty(), regionMasks_, regionShares_,
                                      maxSpecialised_, &caseOf);
  if (mode == FusionMode::BruteForce) {
    key.bruteForce = true;
    key.combos.clear();
    key.generic = false;
  }
  const gl::Program& prog = programs_.get(key);

  std::vector<FusedRegionRecord> regions;
  std::vector<glm::vec4> planes;
  std::vector<ScreenRect> rects;
  if (mode == FusionMode::Bsp)
    for (int idx : order) {
      const fusion::Region& r = tree_.regions()[std::size_t(idx)];
      const std::uint32_t mask = regionMasks_[std::size_t(idx)];
      FusedRegionRecord rec{caseOf.at(mask), std::uint32_t(planes.size()),
                            std::uint32_t(r.cell.planes.size()), mask};
      for (const fusion::Plane& p : r.cell.planes)
        planes.push_back(glm::vec4(glm::vec3(p.normal), float(p.offset)));
      regions.push_back(rec);
      rects.push_back(projectedRect(r.cell.vertices, job.camera, s.width, s.height));
    }
  const RegionTiles tiles = binRegions(rects, s.width, s.height);
  writeBuffer(tileOffsetsBuffer_, tiles.offsets.data(), tiles.offsets.size() * 4,
              "fused region tiles (offsets)");
  writeBuffer(tileEntriesBuffer_, tiles.entries.data(), tiles.entries.size() * 4,
              "fused region tiles (entries)");
  st.tileEntries = tiles.entries.size();
  writeBuffer(regionsBuffer_, regions.data(), regions.size() * sizeof(FusedRegionRecord),
              "fused BSP regions (front-to-back)");
  writeBuffer(planesBuffer_, planes.data(), planes.size() * sizeof(glm::vec4),
              "fused BSP region planes");

  // Per-volume records and TF tables (one row each, all settings.tfTableSize wide).
  const double dt = job.worldStep();
  const int tableSize = int(tables[0].rgba.size());
  std::vector<FusedVolumeRecord> records;
  std::vector<glm::vec4> tableTexels;
  for (int i = 0; i < n; ++i) {
    const FusedVolume& fv = job.volumes[std::size_t(i)];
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
    rec.valueMap = uploads_.at(fv.volume)->gpu.valueMap;
    const double scale = double(tableSize - 1) / (t.hi - t.lo);
    rec.table = glm::vec4(float(t.lo), float(scale), float(tableSize), float(i));
    rec.sampling = glm::vec4(float(fv.weight), float(dt / fv.opacityUnitDistance), 0.0f, 0.0f);
    records.push_back(rec);
  }
  writeBuffer(volumesBuffer_, records.data(), records.size() * sizeof(FusedVolumeRecord),
              "fused volume records");
  if (!tables_ || tableTexels != tablesContents_) {
    if (!tables_ || tablesSize_ != glm::ivec2(tableSize, n)) {
      tables_ = gl::Texture();
      tablesSize_ = glm::ivec2(tableSize, n);
      tables_ = gl::Texture::create2D(GL_RGBA32F, tableSize, n, tableTexels.size() * 16,
                                      "fused TF tables (" + std::to_string(n) + " x " +
                                          std::to_string(tableSize) + ")");
    }
    glTextureSubImage2D(tables_.id(), 0, 0, 0, tableSize, n, GL_RGBA, GL_FLOAT,
                        tableTexels.data());
    glTextureParameteri(tables_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(tables_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl::checkError("uploading the fused TF tables");
    tablesContents_ = std::move(tableTexels);
  }

  if (!job.meshes.empty()) {
    if (!meshPass_) meshPass_ = std::make_unique<MeshPass>();
    meshPass_->render(job);
    st.meshMilliseconds = meshPass_->milliseconds();
  }

  FusedParams p{};
  setCameraRays(p, job.camera, s.width, s.height);
  p.background = glm::vec4(s.background);
  p.march = glm::vec4(float(dt), float(s.earlyTermination), 0.0f,
                      job.camera.orthographic ? 1.0f : 0.0f);
  const ShadingParams& sp = job.shadingParams;
  p.shadingCoeffs = glm::vec4(sp.ambient, sp.diffuse, sp.specular, sp.shininess);
  p.imageSize = glm::ivec4(s.width, s.height, int(regions.size()), n);
  p.tiles = glm::ivec4(tiles.tileSize, tiles.tilesX, tiles.tilesY, 0);
  glNamedBufferSubData(params_.id(), 0, sizeof(p), &p);

  glUseProgram(prog.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, params_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, volumesBuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, regionsBuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, planesBuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, tileOffsetsBuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, tileEntriesBuffer_.id());
  for (int i = 0; i < n; ++i)
    glBindTextureUnit(GLuint(i), uploads_.at(job.volumes[std::size_t(i)].volume)->gpu.texture.id());
  glBindTextureUnit(GLuint(n), tables_.id());
  if (meshPass_ && !job.meshes.empty()) {
    glBindTextureUnit(GLuint(n + 1), meshPass_->colour().id());
    glBindTextureUnit(GLuint(n + 2), meshPass_->rayT().id());
  }
  output_.bind(s.width, s.height);
  st.dispatchMilliseconds = output_.dispatch();
  Image img = output_.readBack();
  const std::uint32_t samples = output_.samples();
  gl::checkError("fused raycasting");
  st.samples = samples;
  st.key = key;
  if (stats) *stats = st;
  return img;
}

}  // namespace easel
