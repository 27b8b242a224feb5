#include "renderer/raycast/field_texture.h"

#include <glm/gtc/matrix_transform.hpp>

namespace easel {

void FieldTexture::update(const std::shared_ptr<const ScalarGrid>& field, const std::string& what) {
  if (texture_ && field_ == field) return;
  const ScalarGrid& f = *field;
  texture_ = gl::Texture();  // free before allocating (GPU budget)
  texture_ =
      gl::Texture::create3D(GL_R32F, f.dims[0], f.dims[1], f.dims[2], f.v.size() * sizeof(float),
                            what + " (" + std::to_string(f.dims[0]) + "x" +
                                std::to_string(f.dims[1]) + "x" + std::to_string(f.dims[2]) + ")");
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage3D(texture_.id(), 0, 0, 0, 0, f.dims[0], f.dims[1], f.dims[2], GL_RED, GL_FLOAT,
                      f.v.data());
  glTextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTextureParameteri(texture_.id(), wrap, GL_CLAMP_TO_EDGE);
  gl::checkError(("uploading the " + what).c_str());
  field_ = field;
}

glm::dmat4 FieldTexture::indexToTexture() const {
  const glm::dvec3 dims(field_->dims[0], field_->dims[1], field_->dims[2]);
  return glm::scale(glm::dmat4(1.0), 1.0 / dims) * glm::translate(glm::dmat4(1.0), glm::dvec3(0.5));
}

}  // namespace easel
