#include "renderer/raycast/volume_texture.h"

#include <algorithm>
#include <vector>

#include "data/error.h"

namespace easel {

namespace {

struct TexelFormat {
  GLenum internal, format, type;
  double scale;  // stored value = texel * scale
};

TexelFormat texelFormat(VoxelType t) {
  // Normalised integer formats keep 16-bit studies at their size on the GPU; the shader maps
  // texels back to stored values. int16 as SNORM maps -32768 to -32767 (GL clamps to -1).
  // 8-bit data goes up as R16: llvmpipe filters R8 with 8-bit weights (trilinear error 5.6e-3 of
  // the range measured by tests/raycast/probe_test.cpp, against < 1e-4 for R16).
  switch (t) {
    case VoxelType::U8: return {GL_R16, GL_RED, GL_UNSIGNED_SHORT, 255.0};
    case VoxelType::U16: return {GL_R16, GL_RED, GL_UNSIGNED_SHORT, 65535.0};
    case VoxelType::I16: return {GL_R16_SNORM, GL_RED, GL_SHORT, 32767.0};
    case VoxelType::F32: return {GL_R32F, GL_RED, GL_FLOAT, 1.0};
  }
  throw Error("unsupported voxel type");
}

// The first component, tightly packed; 8-bit values widened to 16 bits (x257, exact in unorm).
std::vector<std::byte> texelsOf(const Volume& v) {
  const std::size_t size = voxelTypeSize(v.type());
  const std::size_t n = v.voxelCount(), stride = std::size_t(v.components());
  if (v.type() == VoxelType::U8) {
    std::vector<std::byte> out(n * 2);
    auto* dst = reinterpret_cast<std::uint16_t*>(out.data());
    const std::uint8_t* src = v.as<std::uint8_t>();
    for (std::size_t i = 0; i < n; ++i) dst[i] = std::uint16_t(src[i * stride] * 257u);
    return out;
  }
  std::vector<std::byte> out(n * size);
  for (std::size_t i = 0; i < n; ++i)
    std::copy_n(v.data() + i * stride * size, size, out.data() + i * size);
  return out;
}

std::size_t texelSize(VoxelType t) { return t == VoxelType::U8 ? 2 : voxelTypeSize(t); }

}  // namespace

VolumeTexture uploadVolumeTexture(const Volume& v) {
  const TexelFormat f = texelFormat(v.type());
  const auto& d = v.dims();
  VolumeTexture vt;
  vt.texture = gl::Texture::create3D(
      f.internal, d[0], d[1], d[2], v.voxelCount() * texelSize(v.type()),
      "volume voxels " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
          std::to_string(d[2]) + " " + voxelTypeName(v.type()) +
          (v.source.empty() ? "" : " (" + v.source + ")"));
  std::vector<std::byte> packed;
  const void* pixels = v.data();
  if (v.components() > 1 || v.type() == VoxelType::U8) {
    packed = texelsOf(v);
    pixels = packed.data();
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of odd width (511 columns) are not padded
  glTextureSubImage3D(vt.texture.id(), 0, 0, 0, 0, d[0], d[1], d[2], f.format, f.type, pixels);
  glTextureParameteri(vt.texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(vt.texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTextureParameteri(vt.texture.id(), wrap, GL_CLAMP_TO_EDGE);
  gl::checkError("uploading the volume texture");
  vt.valueMap = glm::vec2(float(f.scale * v.rescaleSlope), float(v.rescaleIntercept));
  return vt;
}

}  // namespace easel
