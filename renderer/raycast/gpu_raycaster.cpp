#include "renderer/raycast/gpu_raycaster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "data/error.h"
#include "renderer/raycast/clip_params.h"
#include "renderer/raycast/raycast_params.h"
#include "renderer/raycast/volume_texture.h"
#include "tf/condition_program.h"

namespace easel {

struct GpuRaycaster::VolumeUpload {
  const Volume* volume = nullptr;
  const void* bytes = nullptr;
  std::size_t byteSize = 0;
  std::uint64_t revision = 0;
  ChannelLayout layout = ChannelLayout::Packed;
  VolumeTexture gpu;
  // Empty-space skipping: the min/max grid for one block size, its occupancy for one TF.
  MinMaxGrid grid;
  gl::Texture occupancy;
  std::vector<std::uint8_t> occupancyContents;
};

GpuRaycaster::GpuRaycaster() {
  params_ = gl::Buffer::create(sizeof(RaycastParams), nullptr, GL_DYNAMIC_STORAGE_BIT,
                               "raycast parameters (uniform block)");
}

GpuRaycaster::~GpuRaycaster() = default;

GpuRaycaster::VolumeUpload& GpuRaycaster::upload(const Volume& v, ChannelLayout layout) {
  if (v.components() != 2) layout = ChannelLayout::Packed;  // one texture whatever is asked
  // The revision catches voxels edited in place (same buffer, same size).
  if (volume_ && volume_->volume == &v && volume_->bytes == v.data() &&
      volume_->byteSize == v.byteSize() && volume_->revision == v.revision() &&
      volume_->layout == layout)
    return *volume_;
  volume_.reset();  // free the old texture before allocating the new one (GPU budget)
  auto vu = std::make_unique<VolumeUpload>();
  vu->volume = &v;
  vu->bytes = v.data();
  vu->byteSize = v.byteSize();
  vu->revision = v.revision();
  vu->layout = layout;
  vu->gpu = uploadVolumeTexture(v, layout);
  volume_ = std::move(vu);
  return *volume_;
}

double GpuRaycaster::uploadOccupancy(VolumeUpload& vu, const RenderJob& job, int block,
                                     const FrameConditions& conditions) {
  if (vu.grid.dims[0] == 0 || vu.grid.block != block) {
    vu.grid = computeMinMaxGrid(*vu.volume, block);
    vu.occupancy = gl::Texture();
    vu.occupancyContents.clear();
  }
  std::vector<std::uint8_t> occ;
  if (job.conditioned()) {
    // Where the NMD shows a rule cannot be met, its widgets are (nearly) transparent: outer air
    // under "air near blood" is then skipped like empty space.
    const ConditionProgram& program = conditions.program;
    occ = occupancyInRegions(vu.grid, [&](double a, double b, const glm::dvec3& lo,
                                          const glm::dvec3& hi) {
      double nmdMin[kMaxConditionMaterials], nmdMax[kMaxConditionMaterials];
      double bounds[kMaxConditionRules];
      // One voxel more on each side: float error at a brick face can keep a neighbour's sample.
      job.nmd->range(lo - 1.0, hi + 1.0, nmdMin, nmdMax);
      program.factorBounds(nmdMin, nmdMax, bounds);
      // The tables' bound covers their interpolation, as the 1D table's does.
      return job.groupTables()
                 ? conditions.tables.maxOpacity(a, b, program, bounds, job.tf.combineRule())
                 : conditionedMaxOpacity(job.tf, program, bounds, a, b);
    });
  } else {
    occ = occupancy(vu.grid, [&](double a, double b) { return job.maxOpacity(a, b); });
  }
  std::size_t occupied = 0;
  for (std::uint8_t o : occ) occupied += o;
  const double fraction = double(occupied) / double(std::max<std::size_t>(occ.size(), 1));
  if (fraction > kSkippingPaysBelow) {  // the frame will not skip: nothing to keep on the GPU
    vu.occupancy = gl::Texture();
    vu.occupancyContents.clear();
    return fraction;
  }
  if (vu.occupancy && occ == vu.occupancyContents) return fraction;
  const auto& g = vu.grid.dims;
  if (!vu.occupancy)
    vu.occupancy = gl::Texture::create3D(GL_R8UI, g[0], g[1], g[2], occ.size(),
                                         "empty-space skipping occupancy " +
                                             std::to_string(g[0]) + "x" + std::to_string(g[1]) +
                                             "x" + std::to_string(g[2]));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage3D(vu.occupancy.id(), 0, 0, 0, 0, g[0], g[1], g[2], GL_RED_INTEGER,
                      GL_UNSIGNED_BYTE, occ.data());
  // Integer textures read 0 under LINEAR filtering on llvmpipe: they must be NEAREST.
  glTextureParameteri(vu.occupancy.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(vu.occupancy.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl::checkError("uploading the occupancy grid");
  vu.occupancyContents = std::move(occ);
  return fraction;
}

Image GpuRaycaster::render(const RenderJob& job, RaycastStats* stats) {
  if (!job.volume) throw Error("render job has no volume");
  const Volume& vol = *job.volume;
  const RenderSettings& s = job.settings;
  if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
    throw Error("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                " is outside 1..16384");
  if (!(s.step > 0.0)) throw Error("render step must be positive");

  ShaderKey key = shaderKeyFor(job);
  const FrameConditions conditions = FrameConditions::of(job, key);
  VolumeUpload& vu = upload(vol, s.channelLayout);
  double occupiedFraction = -1.0;
  if (key.emptySpaceSkipping) {
    occupiedFraction = uploadOccupancy(vu, job, s.skipBlock, conditions);
    // Skipping costs every ray a brick test at each brick face, and on SIMD hardware a group of
    // rays only gains where all of them skip: with nearly every brick occupied it loses (CTA
    // crop, 95% occupied: 150 ms with it, 120 ms without). Then the frame uses the variant
    // without it, and the occupancy texture is let go.
    if (occupiedFraction > kSkippingPaysBelow) key.emptySpaceSkipping = false;
  }
  const gl::Program& prog = programs_.get(key);

  // Parameters (float on the GPU; the camera frame is built in double first).
  RaycastParams p{};
  const glm::dmat4 worldToIndex = glm::inverse(vol.voxelToWorld);
  p.worldToIndex = glm::mat4(worldToIndex);
  p.gradientToWorld = glm::mat4(glm::dmat4(glm::transpose(glm::dmat3(worldToIndex))));
  setCameraRays(p, job.camera, s.width, s.height);
  p.background = glm::vec4(s.background);
  tf_.prepare(job, key, conditions.tables, p);
  conditions_.prepare(job, key, conditions, p);
  boundary_.prepare(job, key, p);  // after the conditions: both use the NMD grid fields
  shift_.prepare(job, key, p);
  roi_.prepare(job, key, p);
  p.valueMap = vu.gpu.valueMap;
  const double dt = job.worldStep();
  p.march = glm::vec4(float(dt), float(job.stepInUnits()), float(s.earlyTermination),
                      job.camera.orthographic ? 1.0f : 0.0f);
  const ShadingParams& sp = job.shadingParams;
  p.shadingCoeffs = glm::vec4(sp.ambient, sp.diffuse, sp.specular, sp.shininess);
  const auto& d = vol.dims();
  p.dims = glm::ivec4(d[0], d[1], d[2], s.skipBlock);
  p.imageSize = glm::ivec4(s.width, s.height, 0, 0);
  p.skipDims = glm::ivec4(vu.grid.dims[0], vu.grid.dims[1], vu.grid.dims[2], 0);
  setClipParams(s.clipping, p);
  glNamedBufferSubData(params_.id(), 0, sizeof(p), &p);

  glUseProgram(prog.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, params_.id());
  glBindTextureUnit(0, vu.gpu.texture.id());
  if (key.separateChannels) glBindTextureUnit(12, vu.gpu.second.id());
  tf_.bind(key);
  conditions_.bind(key);
  boundary_.bind(key);
  shift_.bind(key);
  roi_.bind(key);
  if (key.emptySpaceSkipping) glBindTextureUnit(2, vu.occupancy.id());
  output_.bind(s.width, s.height);
  const double dispatchMs = output_.dispatch();
  Image img = output_.readBack();
  const std::uint32_t samples = output_.samples();
  gl::checkError("raycasting");
  if (stats) {
    stats->samples = samples;
    stats->dispatchMilliseconds = dispatchMs;
    stats->key = key;
    stats->occupiedBrickFraction = occupiedFraction;
  }
  return img;
}

}  // namespace easel
