#pragma once
// Runs the VTK peer (tests/peers/vtk_raycast.py) on the same volume, TF, camera and step as an
// Easel render job, and reads back its timing and image.
#include <filesystem>
#include <string>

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

}  // namespace easel::bench
