#include "renderer/raycast/roi_upload.h"

namespace easel {

void RoiUpload::prepare(const RenderJob& job, const ShaderKey& key, RaycastParams& p) {
  p.roiMap = glm::mat4(0.0f);
  p.roiParams = glm::vec4(0.0f);
  if (!key.roi) {
    texture_.release();
    return;
  }
  texture_.update(job.roi.distance, "region-of-interest distances");
  p.roiMap = glm::mat4(texture_.indexToTexture() * job.roi.volumeToDistance(*job.volume));
  p.roiParams =
      glm::vec4(float(job.roi.deEmphasis.margin), float(job.roi.deEmphasis.floor), 0.0f, 0.0f);
}

void RoiUpload::bind(const ShaderKey& key) const {
  if (key.roi) glBindTextureUnit(13, texture_.id());
}

}  // namespace easel
