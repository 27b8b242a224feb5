#pragma once
// A scene as the user wrote it: volumes, meshes, transfer functions, camera, render settings and
// output. Plain data carrying where each entity came from (file, JSON path) so that later errors
// can point back into the scene file. Loading the referenced files is data/io's job.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "data/camera.h"
#include "data/control_point.h"

namespace easel {

enum class Kernel { Nearest, Trilinear, TricubicBSpline };
const char* kernelName(Kernel k);

struct RenderSettings {
  int width = 512;
  int height = 512;
  double step = 0.5;                    // in units of the volume's smallest voxel spacing
  Kernel kernel = Kernel::Trilinear;
  bool shading = false;                 // Blinn-Phong from central-difference gradients
  bool emptySpaceSkipping = true;
  int skipBlock = 8;                    // voxels per min/max cell edge
  glm::dvec4 background{0.0, 0.0, 0.0, 1.0};
  double earlyTermination = 0.99;       // stop when accumulated opacity reaches this (1: never)
};

struct TransferFunctionSpec {
  std::string name;
  std::string preset;                   // one of presetNames(), or empty
  std::vector<ControlPoint> points;     // used when preset is empty
  double opacityUnitDistance = 1.0;     // mm
  std::string where;                    // e.g. "scene.json:12 (/transfer_functions/bone)"
};

struct VolumeEntry {
  std::string file;                     // file or DICOM directory (resolved against the scene dir)
  std::string phantom;                  // or a built-in phantom: "torso", "vessels", "partial-volume"
  std::string series;                   // optional DICOM SeriesInstanceUID to pick
  glm::dmat4 transform{1.0};            // applied after the file's own voxel-to-world
  std::string transferFunction;         // name in Scene::transferFunctions, or a preset name
  std::string where;
};

struct MeshEntry {
  std::string file;
  glm::dmat4 transform{1.0};
  glm::dvec4 color{1.0, 1.0, 1.0, 1.0};
  std::string where;
};

struct Scene {
  static constexpr int kVersion = 1;
  int version = kVersion;
  std::vector<VolumeEntry> volumes;
  std::vector<MeshEntry> meshes;
  std::map<std::string, TransferFunctionSpec> transferFunctions;
  std::optional<Camera> camera;         // absent: frame the first volume from the front (anterior)
  RenderSettings render;
  std::string output;                   // default output file, may be empty
  std::string path;                     // the scene file itself, for messages and relative paths
};

}  // namespace easel
