#pragma once
// The fused multi-volume GPU raycaster (shaders/fusion/fused.comp.glsl): the BSP of the volumes'
// visible boxes gives convex regions of known occupancy; each frame orders them front to back
// for the eye and one compute dispatch marches every pixel's ray through them, each region's
// segment with a case specialised to its volumes. The tree is rebuilt only when a box changes
// (transform, dims, or the visible extent under the TF), never because the camera moved.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "data/image.h"
#include "fusion/bsp/bsp_tree.h"
#include "fusion/render/fused_job.h"
#include "fusion/render/fused_shader_key.h"
#include "fusion/render/fused_volume_uploads.h"
#include "fusion/render/mesh_pass.h"
#include "fusion/render/visible_boxes.h"
#include "renderer/gl/objects.h"
#include "renderer/raycast/frame_output.h"
#include "renderer/raycast/volume_texture.h"
#include "renderer/shader/program_cache.h"

namespace easel {

enum class FusionMode {
  Bsp,         // regions front to back, specialised per occupancy combination
  BruteForce,  // the baseline: one span over all boxes, every volume's box tested per sample
};

struct FusedStats {
  std::uint64_t samples = 0;      // lattice positions visited (32-bit counter on the GPU)
  double dispatchMilliseconds = 0.0;
  double meshMilliseconds = 0.0;  // the opaque-mesh pass, 0 without meshes
  double bspMilliseconds = 0.0;   // tree build of this frame, 0 when it was reused
  bool bspRebuilt = false;
  int regions = 0;                // regions of the tree (visible boxes' partition)
  std::size_t tileEntries = 0;    // (tile, region) pairs the pixels walk
  int visibleVolumes = 0;         // volumes whose TF can show anything
  FusedShaderKey key;
};

class FusedRaycaster {
 public:
  // A GL 4.5 context must be current for the lifetime of this object.
  FusedRaycaster();
  ~FusedRaycaster();
  FusedRaycaster(const FusedRaycaster&) = delete;
  FusedRaycaster& operator=(const FusedRaycaster&) = delete;

  // Throws easel::Error for jobs fusion cannot draw (FusedJob::checkSupported), LimitError when
  // the GPU's texture units or memory budget do not suffice.
  Image render(const FusedJob& job, FusedStats* stats = nullptr, FusionMode mode = FusionMode::Bsp);

  const fusion::BspTree& tree() const { return tree_; }
  const FusedBoxes& boxes() const { return boxes_; }
  std::vector<std::string> compiledVariants() const { return programs_.names(); }
  void setShaderDumpDir(std::string dir) { programs_.setDumpDir(std::move(dir)); }
  // How many occupancy combinations get a specialised case (fused_shader_key.h); the default
  // depends on the device: kSoftwareSpecialisedCombos on software GL, else all.
  void setMaxSpecialisedCombos(int n) { maxSpecialised_ = n; }
  int maxSpecialisedCombos() const { return maxSpecialised_; }

 private:
  // Rebuilds the tree if the boxes (from each volume's table, `tables`) differ from the last
  // frame's; returns whether it did.
  bool updateTree(const FusedJob& job, const std::vector<TfLut>& tables, double* ms);

  FusedVolumeUploads volumes_;
  shader::ProgramCache<FusedShaderKey> programs_{"fusion/fused.comp.glsl"};
  FusedBoxes boxes_;
  fusion::BspTree tree_;
  bool treeBuilt_ = false;
  std::vector<std::uint32_t> regionMasks_;  // per region of tree_: volume mask ...
  std::vector<double> regionShares_;        // ... and cell volume
  std::unique_ptr<MeshPass> meshPass_;
  gl::Buffer params_, regionsBuffer_, planesBuffer_;
  gl::Buffer tileOffsetsBuffer_, tileEntriesBuffer_;
  FrameOutput output_{"fused"};
  int maxSpecialised_ = kMaxSpecialisedCombos;
};

}  // namespace easel
