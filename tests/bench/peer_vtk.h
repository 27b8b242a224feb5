#pragma once
// Runs the VTK peer (tests/peers/vtk_raycast.py) on the same volume, TF, camera and step as an
// Easel render job, and reads back its timing and image. Other peers that take its spec keys
// (tests/peers/vtk_depth_peeling.py) build their specs from the same pieces.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "data/image.h"
#include "renderer/render_job.h"

namespace easel::bench {

struct PeerResult {
  bool ran = false;
  std::string error;  // why it did not run
  double medianMs = 0.0;
  double minMs = 0.0;
  std::string renderer;
  Image image;
  nlohmann::json result;  // the peer's whole result JSON
};

// Writes spec + raw voxels under workDir and runs the peer under xvfb-run with Debian's python.
PeerResult runVtkPeer(const RenderJob& job, const std::filesystem::path& workDir,
                      const std::string& name, int frames, int warmup);

// Several volumes in one frame through VTK's vtkMultiVolume. Every job must have the same
// camera, size, background, kernel, shading and worldStep(); each job's volume, voxelToWorld,
// lut and opacityUnitDistance give one entry of the spec's "volumes", in order (the order is
// VTK's compositing order where volumes overlap). Shading is refused: VTK 9.1 cannot light
// several volumes correctly (tests/peers/README.md, "Multi-volume specs"). A precondition
// that fails comes back in PeerResult::error, with ran false.
PeerResult runVtkMultiPeer(const std::vector<const RenderJob*>& jobs,
                           const std::filesystem::path& workDir, const std::string& name,
                           int frames, int warmup);

// The pieces of vtk_raycast.py's spec, for peers that share its keys and volume mapping: the
// view keys (camera, size, sample distance, shading, background, interpolation) of a job, a
// camera object, and the "volume" + "transfer_function" keys of the job's volume with its
// voxels at `raw` (written by writeRawVoxels: x fastest, native little-endian).
nlohmann::json peerViewSpec(const RenderJob& job);
nlohmann::json peerCameraSpec(const Camera& camera);
void addPeerVolumeSpec(nlohmann::json& spec, const RenderJob& job, const std::string& raw);
void writeRawVoxels(const Volume& v, const std::filesystem::path& path);

// Runs tests/peers/<script> under xvfb-run with Debian's python on workDir/name.spec.json
// (already written), removes `raws`, and reads back its result (name.vtk.json, name.vtk.png;
// the peer's output goes to name.vtk.log). The script takes --spec, --out-json, --out-png,
// --frames and --warmup, and writes median_ms, min_ms and renderer.
PeerResult runPeerScript(const std::string& script, const std::filesystem::path& workDir,
                         const std::string& name, const std::vector<std::filesystem::path>& raws,
                         int frames, int warmup);

}  // namespace easel::bench
