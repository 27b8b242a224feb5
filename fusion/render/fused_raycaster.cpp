#include "fusion/render/fused_raycaster.h"

#include <algorithm>
#include <chrono>
#include <glm/matrix.hpp>
#include <optional>

#include "data/error.h"
#include "fusion/render/fused_params.h"
#include "fusion/render/region_tiles.h"
#include "renderer/gl/context.h"
#include "renderer/raycast/clip_params.h"
#include "renderer/raycast/skip_grid.h"

namespace easel {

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

}  // namespace

FusedRaycaster::FusedRaycaster() {
  const gl::Context* context = gl::currentContext();
  if (!context) throw Error("the fused raycaster needs a current GL context");
  maxSpecialised_ = context->isSoftware() ? kSoftwareSpecialisedCombos : kMaxSpecialisedCombos;
  params_ = gl::Buffer::create(sizeof(FusedParams), nullptr, GL_DYNAMIC_STORAGE_BIT,
                               "fused raycast parameters (uniform block)");
}

FusedRaycaster::~FusedRaycaster() = default;

bool FusedRaycaster::updateTree(const FusedJob& job, const std::vector<TfLut>& tables, double* ms) {
  FusedBoxes boxes;
  for (int i = 0; i < int(job.volumes.size()); ++i) {
    const FusedVolume& v = job.volumes[std::size_t(i)];
    const std::optional<fusion::OrientedBox>& extent =
        volumes_.visibleExtent(v, tables[std::size_t(i)]);
    if (!extent) continue;
    fusion::OrientedBox b = *extent;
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
  requireComputeTextureUnits(n + 3, "fused frame",
                             "one per volume, the TF tables, two for meshes");

  volumes_.sync(job.volumes);  // volumes not in this job are let go (GPU budget)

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
  gl::writeBuffer(tileOffsetsBuffer_, tiles.offsets.data(), tiles.offsets.size() * 4,
                  "fused region tiles (offsets)");
  gl::writeBuffer(tileEntriesBuffer_, tiles.entries.data(), tiles.entries.size() * 4,
                  "fused region tiles (entries)");
  st.tileEntries = tiles.entries.size();
  gl::writeBuffer(regionsBuffer_, regions.data(), regions.size() * sizeof(FusedRegionRecord),
                  "fused BSP regions (front-to-back)");
  gl::writeBuffer(planesBuffer_, planes.data(), planes.size() * sizeof(glm::vec4),
                  "fused BSP region planes");

  const double dt = job.worldStep();
  volumes_.write(job.volumes, tables, dt);

  if (!job.meshes.empty()) {
    if (!meshPass_) meshPass_ = std::make_unique<MeshPass>();
    meshPass_->render(job);
    st.meshMilliseconds = meshPass_->milliseconds();
  }

  FusedParams p{};
  setCameraRays(p, job.camera, s.width, s.height);
  p.background = glm::vec4(s.background);
  p.march =
      glm::vec4(float(dt), float(s.earlyTermination), 0.0f, job.camera.orthographic ? 1.0f : 0.0f);
  const ShadingParams& sp = job.shadingParams;
  p.shadingCoeffs = glm::vec4(sp.ambient, sp.diffuse, sp.specular, sp.shininess);
  p.imageSize = glm::ivec4(s.width, s.height, int(regions.size()), n);
  p.tiles = glm::ivec4(tiles.tileSize, tiles.tilesX, tiles.tilesY, 0);
  setClipParams(s.clipping, p);
  glNamedBufferSubData(params_.id(), 0, sizeof(p), &p);

  glUseProgram(prog.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, params_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, regionsBuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, planesBuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, tileOffsetsBuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, tileEntriesBuffer_.id());
  volumes_.bind(job.volumes);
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
