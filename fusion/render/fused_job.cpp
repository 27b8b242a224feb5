#include "fusion/render/fused_job.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "data/error.h"

namespace easel {

double FusedJob::worldStep() const {
  double spacing = std::numeric_limits<double>::infinity();
  for (const FusedVolume& v : volumes)
    if (v.volume) spacing = std::min(spacing, v.volume->minSpacing());
  return settings.step * spacing;
}

RenderJob FusedJob::volumeJob(int i) const {
  const FusedVolume& v = volumes.at(std::size_t(i));
  RenderJob job;
  job.volume = v.volume;
  job.tf = v.tf;
  job.lut = v.lut;
  job.opacityUnitDistance = v.opacityUnitDistance;
  job.camera = camera;
  job.settings = settings;
  // The same world step for every volume: the job's step is in its own smallest spacing.
  job.settings.step = worldStep() / v.volume->minSpacing();
  job.shadingParams = shadingParams;
  return job;
}

void FusedJob::checkSupported() const {
  if (volumes.empty()) throw Error("a fused frame needs at least one volume");
  checkVolumesAndSettings();
  for (const OpaqueMesh& m : meshes) {
    if (!m.mesh || m.mesh->triangles.empty())
      throw Error(m.name + ": the mesh has no triangles to draw (polylines are drawn by the "
                           "hybrid A-buffer renderer)");
    for (int c = 0; c < 3; ++c)
      if (!(m.colour[c] >= 0.0 && m.colour[c] <= 1.0))
        throw Error(m.name + ": colour components must lie in [0, 1]");
  }
}

void FusedJob::checkVolumesAndSettings() const {
  if (int(volumes.size()) > kMaxFusedVolumes)
    throw Error("the scene has " + std::to_string(volumes.size()) +
                " visible volumes; a fused frame samples at most " +
                std::to_string(kMaxFusedVolumes) +
                " (one texture unit each); hide some with \"visible\": false");
  const RenderSettings& s = settings;
  if (s.tfEvaluation == TfEvaluation::Analytic)
    throw Error("fused rendering evaluates transfer functions through their tables; use "
                "tf_evaluation \"table\" (analytic evaluation is single-volume only)");
  if (s.classification != Classification::Post)
    throw Error(std::string("fused rendering classifies after reconstruction; classification \"") +
                classificationName(s.classification) +
                "\" is single-volume only (use classification \"post\")");
  if (s.reconstruction != Reconstruction::Standard)
    throw Error(std::string("fused rendering reconstructs each volume's value; reconstruction \"") +
                reconstructionName(s.reconstruction) +
                "\" is single-volume only (use reconstruction \"standard\" or render the volume "
                "alone)");
  if (!(s.step > 0.0)) throw Error("render step must be positive");
  s.clipping.validate("render settings");
  for (const FusedVolume& v : volumes) {
    if (!v.volume) throw Error(v.name + ": no volume loaded");
    if (v.tf.is2D())
      throw Error(v.name + ": its transfer function '" + v.tf.name() +
                  "' is 2D; fused rendering takes 1D functions");
    if (v.lut.rgba.size() < 2) throw Error(v.name + ": no transfer-function table");
    if (!v.tf.conditions.empty())
      throw Error(v.name + ": its transfer function '" + v.tf.name() +
                  "' has spatial conditions, which the single-volume renderer draws; fused "
                  "rendering samples the functions' tables (remove \"spatial_conditions\" or "
                  "render this volume alone)");
    if (!(v.weight >= 0.0 && v.weight <= 1.0))
      throw Error(v.name + ": weight " + std::to_string(v.weight) + " is outside [0, 1]");
    if (!(v.opacityUnitDistance > 0.0))
      throw Error(v.name + ": opacity unit distance must be positive");
  }
}

void setTransferFunction(FusedJob& job, int i, const TransferFunction& tf) {
  FusedVolume& v = job.volumes.at(std::size_t(i));
  v.tf = tf;
  v.opacityUnitDistance = tf.opacityUnitDistance;
  v.lut = tf.is2D() ? TfLut{} : tf.bake(job.settings.tfTableSize);
}

}  // namespace easel
