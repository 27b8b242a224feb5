#pragma once
// A scene as the user wrote it: volumes, meshes, transfer functions, camera, render settings and
// output. Plain data carrying where each entity came from (file, JSON path) so that later errors
// can point back into the scene file. Loading the referenced files is data/io's job.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "data/camera.h"
#include "data/control_point.h"
#include "data/error.h"
#include "data/json/json_error.h"
#include "data/json/json_locator.h"
#include "data/phantom/phantom_options.h"
#include "data/scene/reconstruction.h"
#include "data/scene/atlas_settings.h"
#include "data/scene/clipping.h"
#include "data/scene/vessel_settings.h"

namespace easel {

enum class Kernel { Nearest, Trilinear, TricubicBSpline };
// The scene-file names: "nearest", "trilinear", "tricubic".
const char* kernelName(Kernel k);
std::optional<Kernel> kernelFromName(const std::string& name);

// Where the opacity correction for the step happens: once per TF table entry, in double
// precision on the CPU (fast: what VTK does), or per sample after interpolation with the GLSL
// log1p/expm1 series (exact for any TF shape, one log and one exp per sample).
enum class OpacityCorrection { Table, PerSample };
// The scene-file names: "table", "per-sample".
const char* opacityCorrectionName(OpacityCorrection c);
std::optional<OpacityCorrection> opacityCorrectionFromName(const std::string& name);

// How the renderers evaluate the transfer function per sample: through a baked table (one
// fetch, the table's resolution limits accuracy) or analytically from the widgets (exact,
// cost grows with the widget count).
enum class TfEvaluation { Table, Analytic };
const char* tfEvaluationName(TfEvaluation e);  // "table", "analytic"
std::optional<TfEvaluation> tfEvaluationFromName(const std::string& name);

// Where classification happens relative to reconstruction: after it (post, the default), before
// it at the voxels (pre: the blurry baseline, trilinear/nearest only), or per ray segment
// between samples with the TF integrated along the segment (pre-integrated, 1D TFs only).
enum class Classification { Post, Pre, PreIntegrated };
const char* classificationName(Classification c);  // "post", "pre", "pre-integrated"
std::optional<Classification> classificationFromName(const std::string& name);

// How a two-channel volume goes onto the GPU: one two-channel texture (one fetch per tap reads
// both) or one texture per channel (two fetches). docs/dual-energy.md has the measured costs.
enum class ChannelLayout { Packed, Separate };
const char* channelLayoutName(ChannelLayout l);  // "packed", "separate"
std::optional<ChannelLayout> channelLayoutFromName(const std::string& name);

// Default table resolution: chosen from the measured error/cost figures (docs/benchmarks.md).
inline constexpr int kDefaultTfTableSize = 1024;

struct RenderSettings {
  int width = 512;
  int height = 512;
  double step = 0.5;                    // in units of the volume's smallest voxel spacing
  Kernel kernel = Kernel::Trilinear;
  bool shading = false;                 // Blinn-Phong from central-difference gradients
  bool emptySpaceSkipping = true;
  int skipBlock = 8;                    // voxels per min/max cell edge
  OpacityCorrection opacityCorrection = OpacityCorrection::Table;
  TfEvaluation tfEvaluation = TfEvaluation::Table;
  int tfTableSize = kDefaultTfTableSize;  // entries of the 1D table (per axis for 2D: a quarter)
  Classification classification = Classification::Post;
  int preIntegrationSize = 256;         // entries per axis of the pre-integration table
  Reconstruction reconstruction = Reconstruction::Standard;
  BoundaryAwareSettings boundaryAware;  // read when reconstruction is boundary-aware
  ChannelLayout channelLayout = ChannelLayout::Packed;  // two-channel volumes only
  glm::dvec4 background{0.0, 0.0, 0.0, 1.0};
  // Stop a ray when its opacity reaches this (1: never). 1 - 1/255: what is left behind cannot
  // change an 8-bit pixel by more than one level (VTK uses the same threshold).
  double earlyTermination = 1.0 - 1.0 / 255.0;
  // "crop_box", "clip_planes": what of the volumes is cut away (docs/clipping.md).
  Clipping clipping;
};

// A transfer function as a scene gives it: inline, as a TF document (tf/tf_file.h, with widgets,
// points or a preset), or as {"file": ...} naming a TF file (Easel, ParaView or 3D Slicer).
// Documents are parsed by easel_tf, which easel_data must not link, so the entry keeps its JSON
// and the locator of the scene text: the TF layer then names the scene's lines in its errors.
struct TransferFunctionSpec {
  std::string name;
  std::string json;                     // the entry's JSON as written (compact dump)
  std::string file;                     // {"file": ...} entries, resolved against the scene dir
  std::string preset;                   // {"preset": ...} entries
  std::string where;                    // e.g. "scene.json:12 (/transfer_functions/bone)"
  std::string source;                   // the scene file
  std::string pointer;                  // the entry's JSON pointer in it
  std::shared_ptr<const JsonLocator> locator;  // lines of the scene text
};

// One channel of a multi-channel volume entry: a file or DICOM folder (with an optional series)
// on the grid of the entry's first channel.
struct ChannelEntry {
  std::string file;
  std::string series;
  std::string name;                     // empty: the file's stem
  std::string where;
  bool operator==(const ChannelEntry& o) const {
    return file == o.file && series == o.series && name == o.name;
  }
};

struct VolumeEntry {
  std::string file;                     // file or DICOM directory (resolved against the scene dir)
  std::string phantom;                  // or a built-in phantom: "torso", "vessels",
                                        // "partial-volume", "air-pockets", "sinus"
  std::string series;                   // optional DICOM SeriesInstanceUID to pick
  glm::dmat4 transform{1.0};            // applied after the file's own voxel-to-world
  std::string transferFunction;         // name in Scene::transferFunctions, or a preset name;
                                        // empty: the renderer's default for the data
  PhantomOptions phantomOptions;        // phantoms only (dims, spacing, seed, noise...)
  bool visible = true;                  // hidden volumes are not loaded or drawn
  double weight = 1.0;                  // fused scenes: scales the volume's sample opacity, [0, 1]
  VesselShiftSettings vesselShift;      // "vessel_shift": local shifts of its vessel widget
  AtlasRoiSettings atlas;               // "atlas": regions of interest from a registered atlas
  // Multi-channel volumes (docs/dual-energy.md). "channels": files on one grid, instead of
  // "file"/"phantom"; "dual_energy": "file" is a DICOM folder holding a dual-energy pair (the
  // two series found by kV and frame of reference, or named by low_series / high_series).
  std::vector<ChannelEntry> channels;
  bool dualEnergy = false;
  std::string lowSeries, highSeries;
  // "tf_channels": the channel (1D function) or channels (2D function over two channels) the
  // transfer function reads, by name or index; empty: the first one or two.
  std::vector<std::string> tfChannels;
  std::string tfChannelsWhere;
  std::string where;
  std::string transferFunctionWhere;    // of the "transfer_function" value, for resolver errors
};

struct MeshEntry {
  std::string file;       // a surface mesh, streamlines (.trx, .vtk lines) or a label volume
  glm::dmat4 transform{1.0};
  glm::dvec4 color{1.0, 1.0, 1.0, 1.0};  // alpha < 1: translucent, drawn through the A-buffer
  bool visible = true;                   // hidden meshes are not loaded or drawn
  // "tube": streamlines are drawn as tubes of this radius (mm) and this many sides.
  double tubeRadius = 0.5;
  int tubeSides = 8;
  // "labels": `file` is a label volume and the mesh is the surface of these label values
  // (discrete flying edges), smoothed by "smoothing" windowed-sinc iterations.
  std::vector<int> labels;
  int smoothing = 0;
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
  std::string output;                   // default output file as written (not resolved against
                                        // the scene dir: rendering a checked-in scene must not
                                        // write into the repository), may be empty
  std::string description;              // free text; JSON has no comments
  std::string path;                     // the scene file itself, for messages and relative paths
  std::string cameraWhere;
  std::string renderWhere;
};

// Scene files report errors as JsonError (data/json/json_error.h) with file, line and pointer.
using SceneError = JsonError;

// Parses a scene from JSON text. `sourceName` names the text in messages and `where` strings,
// and relative volume/mesh paths resolve against its directory (lexically; nothing is opened).
//
// Transfer-function presets live in easel_tf, which easel_data must not link. Pass
// presetNames() from tf/transfer_function.h to have preset references (a volume's
// "transfer_function" that is not a scene TF, and {"preset": ...} entries) checked here with the
// exact path and line; with an empty list they are accepted unchecked and the resolver must
// report unknown ones using VolumeEntry::transferFunctionWhere / TransferFunctionSpec::where.
// Throws SceneError.
Scene parseScene(const std::string& text, const std::string& sourceName,
                 const std::vector<std::string>& presetNames = {});
// Reads and parses a scene file; InputError if it cannot be read, SceneError if it is invalid.
Scene loadScene(const std::filesystem::path& path,
                const std::vector<std::string>& presetNames = {});

// JSON text of a scene. Volume/mesh paths are written relative to `baseDir` where possible
// (the overload without it uses the directory of scene.path, i.e. where they were read from).
std::string sceneToJson(const Scene& scene);
std::string sceneToJson(const Scene& scene, const std::filesystem::path& baseDir);
// Writes sceneToJson (paths relative to the target's directory) to a temporary file beside
// `path` and renames it over `path`, so a crash never leaves a half-written scene. Refuses
// (InputError) to replace an existing file that is not a scene (not a JSON object with a
// "version" key), so a mistyped target cannot destroy a volume or an image.
void saveScene(const Scene& scene, const std::filesystem::path& path);

// Empty if the two scenes say the same thing, else the first difference ("volumes[0].transform").
// Provenance (path, where strings) is ignored, as are camera parameters of the other projection
// (fov_y of an orthographic camera), which the scene format does not store.
std::string sceneDifference(const Scene& a, const Scene& b);

}  // namespace easel
