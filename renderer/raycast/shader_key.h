#pragma once
// What one raycast frame needs, and nothing more: each field becomes #defines, and programs are
// compiled and cached per key, so a scene only ever compiles the variants it uses.
#include <cstdint>
#include <map>
#include <string>
#include <tuple>

#include "data/scene/scene.h"
#include "renderer/raycast/clip_params.h"
#include "tf/spatial_conditions.h"

namespace easel {

struct RenderJob;

// Where a sample's colour and opacity come from.
// GroupTables: a conditioned 1D function through per-group tables (tf/condition_tables.h).
// FeatureTables: boundary-aware reconstruction, per feature (classify/boundary_features.h).
// ShiftTables: a vessel widget shifted locally (tf/vessel_shift_tables.h).
enum class TfSource { Table1D, Table2D, Analytic, GroupTables, FeatureTables, ShiftTables };

struct ShaderKey {
  Kernel kernel = Kernel::Trilinear;
  bool shading = false;
  bool emptySpaceSkipping = false;
  bool opacityPerSample = false;
  TfSource tfSource = TfSource::Table1D;
  Classification classification = Classification::Post;
  bool tfUsesGradient = false;  // a 2D function over (value, gradient magnitude)
  bool twoChannels = false;     // a 2D function over the two channels of the volume
  bool separateChannels = false;  // two channels: one texture each (else one RG texture)
  bool additive = false;        // analytic only: the TF's combination rule
  std::uint8_t widgetShapes = 0;  // analytic only: bit i set when WidgetShape(i) occurs
  // Spatial conditions (group tables or analytic; 0 rules: none of their code is compiled).
  int conditionRules = 0;
  int nmdChannels = 0;          // materials the rules read, one NMD channel each
  DeEmphasis deEmphasis = DeEmphasis::Opacity;
  bool conditionProduct = false;  // `and` as a product (else the minimum)
  // Boundary-aware reconstruction (feature tables): features reconstructed, 0 for none.
  int boundaryFeatures = 0;
  bool wideTent = false;  // the wide kernel is the tent (else the Gaussian)
  bool wideFootprint4 = false;  // over 4^3 voxels (else the 3^3 nearest)
  bool shiftColour = false;     // shift tables: the vessel widget coloured by the local shift
  // Regions of interest: samples de-emphasised by their distance to them (any TF source).
  bool roi = false;
  DeEmphasis roiDeEmphasis = DeEmphasis::Opacity;
  ClipKey clip;  // clipping (data/scene/clipping.h): a crop box, and this many clip planes

  std::map<std::string, std::string> defines() const;
  std::string name() const;  // "raycast-trilinear-shaded-skip"
  auto tie() const {
    return std::tie(kernel, shading, emptySpaceSkipping, opacityPerSample, tfSource,
                    classification, tfUsesGradient, twoChannels, separateChannels, additive,
                    widgetShapes, conditionRules, nmdChannels, deEmphasis, conditionProduct,
                    boundaryFeatures, wideTent, wideFootprint4, shiftColour, roi,
                    roiDeEmphasis, clip);
  }
};

inline bool operator<(const ShaderKey& a, const ShaderKey& b) { return a.tie() < b.tie(); }
inline bool operator==(const ShaderKey& a, const ShaderKey& b) { return a.tie() == b.tie(); }

// The key for a 1D table frame with these settings (no transfer function needed).
ShaderKey shaderKeyFor(const RenderSettings& settings);
// The key for a job: its settings and what its transfer function contains. Throws Error for
// combinations that do not exist (see RenderJob::checkSupported).
ShaderKey shaderKeyFor(const RenderJob& job);

}  // namespace easel
