#include "renderer/raycast/shift_upload.h"

#include <glm/gtc/matrix_transform.hpp>

#include "data/error.h"

namespace easel {

void ShiftUpload::prepare(const RenderJob& job, const ShaderKey& key, RaycastParams& p) {
  p.shiftMap = glm::mat4(0.0f);
  p.shiftParams = glm::vec4(0.0f);
  if (key.tfSource != TfSource::ShiftTables) {  // nothing of this kind stays on the GPU
    *this = ShiftUpload();
    return;
  }
  const ScalarGrid& f = *job.vesselShift.field;
  if (!texture_ || field_ != job.vesselShift.field) {
    texture_ = gl::Texture();  // free before allocating (GPU budget)
    texture_ = gl::Texture::create3D(
        GL_R32F, f.dims[0], f.dims[1], f.dims[2], f.v.size() * sizeof(float),
        "vessel shift field (" + std::to_string(f.dims[0]) + "x" + std::to_string(f.dims[1]) + "x" +
            std::to_string(f.dims[2]) + ")");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage3D(texture_.id(), 0, 0, 0, 0, f.dims[0], f.dims[1], f.dims[2], GL_RED,
                        GL_FLOAT, f.v.data());
    // The field is smooth (a Gaussian of at least a voxel): the sampler's interpolation
    // weights, which may have as few as 8 fractional bits, cost a fraction of an HU (the GPU
    // tests bound it); one fetch instead of eight.
    glTextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
      glTextureParameteri(texture_.id(), wrap, GL_CLAMP_TO_EDGE);
    gl::checkError("uploading the vessel shift field");
    field_ = job.vesselShift.field;
  }
  // Field index q -> texture coordinate (q + 0.5) / dims.
  const glm::dvec3 dims(f.dims[0], f.dims[1], f.dims[2]);
  const glm::dmat4 toTexture =
      glm::scale(glm::dmat4(1.0), 1.0 / dims) * glm::translate(glm::dmat4(1.0), glm::dvec3(0.5));
  p.shiftMap = glm::mat4(toTexture * job.vesselShift.volumeToField(*job.volume));
  p.shiftParams = glm::vec4(float(job.vesselShift.strength),
                            float(1.0 / job.vesselShift.colourRange), 0.0f, 0.0f);
}

void ShiftUpload::bind(const ShaderKey& key) const {
  if (key.tfSource == TfSource::ShiftTables) glBindTextureUnit(11, texture_.id());
}

}  // namespace easel
