#pragma once
// Rendering options shared by `render` and `view`.
#include <optional>
#include <string>
#include <vector>

#include "data/scene/scene.h"
#include "renderer/gl/context.h"

namespace CLI {
class App;
}

namespace easel::app {

struct CommonRenderOptions {
  std::string size;                  // "WxH"
  std::optional<double> step;
  std::string kernel;
  bool shading = false;    // --shading / --no-shading override the scene when given
  bool noShading = false;
  bool noSkip = false;
  std::optional<int> skipBlock;
  std::optional<double> earlyTermination;
  std::string opacityCorrection;
  std::string tfEvaluation;
  std::optional<int> tfTableSize;
  std::string classification;
  std::optional<int> preIntegrationSize;
  std::string reconstruction;        // standard, boundary-aware
  std::string wideKernel;            // boundary-aware: gaussian, tent
  std::optional<double> wideSigma;   // boundary-aware: Gaussian sigma in voxels
  std::optional<int> wideFootprint;  // boundary-aware: 3 or 4 voxels per axis
  std::string tfFile;                // a TF file (Easel, ParaView or Slicer) for every volume
  std::string tfChannels;            // "80 kV,140 kV": the channels the TF reads
  bool dualEnergy = false;           // the input directory holds a dual-energy pair
  std::string backend;
  std::optional<double> gpuBudgetMiB;
  std::string cropBox;                  // "x0,y0,z0,x1,y1,z1" (world mm): replaces the scene's
  std::vector<std::string> clipPlanes;  // "px,py,pz,nx,ny,nz", repeatable: replace the scene's
  bool noClip = false;                  // drop the scene's crop box and clip planes
};

void addCommonRenderOptions(CLI::App& cmd, CommonRenderOptions& o);
// Options given on the command line override the scene's render settings.
void applyCommonOptions(const CommonRenderOptions& o, RenderSettings& s);
// --tf FILE: that function (loaded and checked now) for every volume of the scene.
void applyTransferFunctionFile(const CommonRenderOptions& o, Scene& scene);
// --tf-channels A[,B] and --dual-energy for every volume of the scene.
void applyChannelOptions(const CommonRenderOptions& o, Scene& scene);
gl::Backend backendFromOptions(const CommonRenderOptions& o);
void applyGpuBudget(const CommonRenderOptions& o);

}  // namespace easel::app
