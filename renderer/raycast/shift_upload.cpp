#include "renderer/raycast/shift_upload.h"

namespace easel {

void ShiftUpload::prepare(const RenderJob& job, const ShaderKey& key, RaycastParams& p) {
  p.shiftMap = glm::mat4(0.0f);
  p.shiftParams = glm::vec4(0.0f);
  if (key.tfSource != TfSource::ShiftTables) {  // nothing of this kind stays on the GPU
    texture_.release();
    return;
  }
  texture_.update(job.vesselShift.field, "vessel shift field");
  p.shiftMap = glm::mat4(texture_.indexToTexture() * job.vesselShift.volumeToField(*job.volume));
  p.shiftParams = glm::vec4(float(job.vesselShift.strength),
                            float(1.0 / job.vesselShift.colourRange), 0.0f, 0.0f);
}

void ShiftUpload::bind(const ShaderKey& key) const {
  if (key.tfSource == TfSource::ShiftTables) glBindTextureUnit(11, texture_.id());
}

}  // namespace easel
