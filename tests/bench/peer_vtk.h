#pragma once
// Runs the VTK peer (tests/peers/vtk_raycast.py) on the same volume, TF, camera and step as an
// Easel render job, and reads back its timing and image.
#include <filesystem>
#include <string>
#include <vector>

#include "data/image.h"
#include "renderer/render_job.h"

namespace easel::bench {

struct PeerResult {
  bool ran = false;
  std::string error;       // why it did not run
  double medianMs = 0.0;
  double minMs = 0.0;
  std::string renderer;
  Image image;
};

// Writes spec + raw voxels under workDir and runs the peer under xvfb-run with Debian's python.
PeerResult runVtkPeer(const RenderJob& job,
                      const std::filesystem::path& workDir, const std::string& name, int frames,
                      int warmup);

// Several volumes in one frame through VTK's vtkMultiVolume. Every job must have the same
// camera, size, background, kernel, shading and worldStep(); each job's volume, voxelToWorld,
// lut and opacityUnitDistance give one entry of the spec's "volumes", in order (the order is
// VTK's compositing order where volumes overlap). Shading is refused: VTK 9.1 cannot light
// several volumes correctly (tests/peers/README.md, "Multi-volume specs"). A precondition
// that fails comes back in PeerResult::error, with ran false.
PeerResult runVtkMultiPeer(const std::vector<const RenderJob*>& jobs,
                           const std::filesystem::path& workDir, const std::string& name,
                           int frames, int warmup);

}  // namespace easel::bench
