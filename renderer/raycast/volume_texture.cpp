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

TexelFormat texelFormat(VoxelType t, int channels) {
  // Normalised integer formats keep 16-bit studies at their size on the GPU; the shader maps
  // texels back to stored values. int16 as SNORM maps -32768 to -32767 (GL clamps to -1).
  // 8-bit data goes up as R16: llvmpipe filters R8 with 8-bit weights (trilinear error 5.6e-3 of
  // the range measured by tests/raycast/probe_test.cpp, against < 1e-4 for R16).
  const bool rg = channels == 2;
  // GL's enumerants are ints in its headers: each choice is made a GLenum before it is picked.
  auto pick = [rg](GLenum two, GLenum one) { return rg ? two : one; };
  const GLenum format = pick(GL_RG, GL_RED);
  switch (t) {
    case VoxelType::U8: return {pick(GL_RG16, GL_R16), format, GL_UNSIGNED_SHORT, 255.0};
    case VoxelType::U16: return {pick(GL_RG16, GL_R16), format, GL_UNSIGNED_SHORT, 65535.0};
    case VoxelType::I16: return {pick(GL_RG16_SNORM, GL_R16_SNORM), format, GL_SHORT, 32767.0};
    case VoxelType::F32: return {pick(GL_RG32F, GL_R32F), format, GL_FLOAT, 1.0};
  }
  throw Error("unsupported voxel type");
}

// Channels [first, first + count) of every voxel, tightly packed; 8-bit values widened to 16
// bits (x257, exact in unorm).
std::vector<std::byte> texelsOf(const Volume& v, int first, int count) {
  const std::size_t size = voxelTypeSize(v.type());
  const std::size_t n = v.voxelCount(), stride = std::size_t(v.components());
  const std::size_t c0 = std::size_t(first), cn = std::size_t(count);
  if (v.type() == VoxelType::U8) {
    std::vector<std::byte> out(n * cn * 2);
    auto* dst = reinterpret_cast<std::uint16_t*>(out.data());
    const std::uint8_t* src = v.as<std::uint8_t>();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t c = 0; c < cn; ++c)
        dst[i * cn + c] = std::uint16_t(src[i * stride + c0 + c] * 257u);
    return out;
  }
  std::vector<std::byte> out(n * cn * size);
  for (std::size_t i = 0; i < n; ++i)
    std::copy_n(v.data() + (i * stride + c0) * size, cn * size, out.data() + i * cn * size);
  return out;
}

std::size_t texelSize(VoxelType t) { return t == VoxelType::U8 ? 2 : voxelTypeSize(t); }

// Channels [first, first + count) as one texture (count 1 or 2).
gl::Texture channelTexture(const Volume& v, int first, int count, const std::string& what) {
  const TexelFormat f = texelFormat(v.type(), count);
  const auto& d = v.dims();
  gl::Texture tex = gl::Texture::create3D(
      f.internal, d[0], d[1], d[2], v.voxelCount() * texelSize(v.type()) * std::size_t(count),
      what + " " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
          std::to_string(d[2]) + " " + voxelTypeName(v.type()) +
          (v.source.empty() ? "" : " (" + v.source + ")"));
  std::vector<std::byte> packed;
  const void* pixels = v.data();
  if (v.components() != count || v.type() == VoxelType::U8) {
    packed = texelsOf(v, first, count);
    pixels = packed.data();
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of odd width (511 columns) are not padded
  glTextureSubImage3D(tex.id(), 0, 0, 0, 0, d[0], d[1], d[2], f.format, f.type, pixels);
  glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTextureParameteri(tex.id(), wrap, GL_CLAMP_TO_EDGE);
  gl::checkError(("uploading the " + what + " texture").c_str());
  return tex;
}

}  // namespace

VolumeTexture uploadVolumeTexture(const Volume& v, ChannelLayout layout) {
  const double scale = texelFormat(v.type(), 1).scale;
  VolumeTexture vt;
  if (v.components() == 2 && layout == ChannelLayout::Packed) {
    vt.texture = channelTexture(v, 0, 2, "volume voxels (2 channels)");
  } else {
    vt.texture = channelTexture(v, 0, 1, "volume voxels");
    if (v.components() == 2) vt.second = channelTexture(v, 1, 1, "volume voxels (channel 1)");
  }
  const int second = v.components() >= 2 ? 1 : 0;
  vt.valueMap = glm::vec4(float(scale * v.slopeOf(0)), float(v.interceptOf(0)),
                          float(scale * v.slopeOf(second)), float(v.interceptOf(second)));
  return vt;
}

}  // namespace easel
