#include "renderer/raycast/boundary_upload.h"

#include "renderer/raycast/condition_upload.h"

namespace easel {

void BoundaryUpload::prepare(const RenderJob& job, const ShaderKey& key, RaycastParams& p) {
  p.boundaryKernel = glm::vec4(0.0f);
  p.boundaryBands = glm::vec4(0.0f);
  if (key.tfSource != TfSource::FeatureTables) {  // nothing of this kind stays on the GPU
    *this = BoundaryUpload();
    return;
  }
  const BoundaryAwareData& data = *job.boundary;
  if (data_ != job.boundary) {
    *this = BoundaryUpload();  // free before allocating (GPU budget)
    const BoundaryFeatures& f = data.features;
    // One row per feature, or ny rows per feature for 2D functions.
    std::vector<glm::vec4> rows;
    for (const TfLut& visual : f.visual)
      rows.insert(rows.end(), visual.rgba.begin(), visual.rgba.end());
    for (const TfLut2D& visual : f.visual2D)
      rows.insert(rows.end(), visual.rgba.begin(), visual.rgba.end());
    const int height = f.count() * (f.twoD() ? f.ny : 1);
    features_ =
        gl::Texture::create2D(GL_RGBA32F, f.n, height, rows.size() * 16,
                              "boundary-aware feature tables (" + std::to_string(f.count()) +
                                  " features of " + std::to_string(f.n) + ")");
    glTextureSubImage2D(features_.id(), 0, 0, 0, f.n, height, GL_RGBA, GL_FLOAT, rows.data());
    // Without mipmaps the default filter leaves the texture incomplete: texelFetch reads 0.
    glTextureParameteri(features_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(features_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl::checkError("uploading the boundary-aware feature tables");
    for (const NmdVolume& s : data.support)
      support_.push_back(nmdTexture(s, "boundary-aware feature support"));
    for (const VoxelProbabilities& v : data.probabilities)
      probabilities_.push_back(
          byteTexture3D(v.dims, v.texelChannels, v.texels, "boundary-aware voxel probabilities"));
    data_ = job.boundary;
  }
  const BoundaryAwareSettings& s = job.settings.boundaryAware;
  p.boundaryKernel = glm::vec4(float(1.0 / (2.0 * s.sigma * s.sigma)), float(s.solidLow),
                               float(s.solidHigh), 0.0f);
  p.boundaryBands = glm::vec4(float(s.validityLow), float(s.validityHigh), 0.0f, 0.0f);
  setNmdGrid(data.support.front().grid, p);
}

void BoundaryUpload::bind(const ShaderKey& key) const {
  if (key.tfSource != TfSource::FeatureTables) return;
  glBindTextureUnit(4, features_.id());
  for (std::size_t i = 0; i < support_.size(); ++i) {
    glBindTextureUnit(GLuint(7 + i), support_[i].id());
    glBindTextureUnit(GLuint(9 + i), probabilities_[i].id());
  }
}

}  // namespace easel
