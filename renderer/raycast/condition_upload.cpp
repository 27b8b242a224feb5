#include "renderer/raycast/condition_upload.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "data/error.h"

namespace easel {

namespace {
// Replaces `buffer` when its contents change (SSBOs must not be empty: one pad entry).
template <class T>
void uploadArray(gl::Buffer& buffer, std::vector<T>& held, std::vector<T> contents,
                 const char* label) {
  if (contents.empty()) contents.push_back(T{});
  if (buffer && contents == held) return;
  buffer = gl::Buffer::create(contents.size() * sizeof(T), contents.data(), 0, label);
  held = std::move(contents);
}
}  // namespace

gl::Texture byteTexture3D(const std::array<int, 3>& dims, int channels,
                          const std::vector<std::uint8_t>& texels, const std::string& what) {
  const GLenum internal = channels == 1 ? GL_R8 : channels == 2 ? GL_RG8 : GL_RGBA8;
  const GLenum format = channels == 1 ? GL_RED : channels == 2 ? GL_RG : GL_RGBA;
  gl::Texture texture = gl::Texture::create3D(
      internal, dims[0], dims[1], dims[2], texels.size(),
      what + " (" + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
          std::to_string(dims[2]) + ")");
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage3D(texture.id(), 0, 0, 0, 0, dims[0], dims[1], dims[2], format,
                      GL_UNSIGNED_BYTE, texels.data());
  glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl::checkError(("uploading the " + what).c_str());
  return texture;
}

gl::Texture nmdTexture(const NmdVolume& nmd, const std::string& what) {
  std::string label = what;
  for (const auto& m : nmd.materials) label += " " + m;
  return byteTexture3D(nmd.grid.dims, nmd.texelChannels, nmd.texels, label);
}

void setNmdGrid(const NmdGrid& g, RaycastParams& p) {
  p.nmdMap.x = 1.0f / float(g.options.stride());
  p.nmdMap.y = float(g.firstCentre());
  p.nmdDims = glm::ivec4(g.dims[0], g.dims[1], g.dims[2], 0);
}

FrameConditions FrameConditions::of(const RenderJob& job, const ShaderKey& key) {
  FrameConditions c;
  if (!job.conditioned()) return c;
  c.program = ConditionProgram::compile(job.tf.conditions);
  if (key.tfSource == TfSource::GroupTables) c.tables = job.conditionTables(c.program);
  return c;
}

void ConditionUpload::prepare(const RenderJob& job, const ShaderKey& key,
                              const FrameConditions& conditions, RaycastParams& p) {
  p.nmdMap = glm::vec4(0.0f);
  p.nmdDims = glm::ivec4(0);
  p.conditionSpan = glm::vec4(0.0f);
  if (key.conditionRules == 0) {  // nothing of this kind stays on the GPU
    *this = ConditionUpload();
    return;
  }
  if (!job.nmd) throw Error("spatial conditions without neighbourhood meta-data");
  if (!texture_ || nmd_ != job.nmd) {
    texture_ = gl::Texture();  // free before allocating (GPU budget)
    texture_ = nmdTexture(*job.nmd, "neighbourhood meta-data");
    nmd_ = job.nmd;
  }
  const ConditionProgram& program = conditions.program;
  std::vector<glm::vec4> terms;
  for (const ConditionTermCode& t : program.terms)
    terms.push_back(glm::vec4(float(t.lo), float(t.hi), float(t.channel), t.negated ? 1.0f : 0.0f));
  std::vector<glm::ivec2> spans;
  for (const ConditionSpan& r : program.rules) spans.push_back({r.first, r.count});
  for (const ConditionSpan& c : program.clauses) spans.push_back({c.first, c.count});
  // In the order tf_upload packs the widgets: enabled visual ones.
  std::vector<int> rules;
  for (const Widget& w : job.tf.widgets())
    if (w.enabled && w.role == WidgetRole::Visual) rules.push_back(program.ruleOf(w));
  uploadArray(terms_, termContents_, std::move(terms), "spatial condition terms");
  uploadArray(spans_, spanContents_, std::move(spans), "spatial condition rules and clauses");
  uploadArray(widgetRules_, widgetRuleContents_, std::move(rules),
              "spatial condition widget rules");

  setNmdGrid(job.nmd->grid, p);
  p.nmdMap.z = float(program.minOpacity);
  if (key.tfSource == TfSource::GroupTables) {
    // Widened a little at each end: the shader compares float values.
    const glm::dvec2 span = conditions.tables.conditionedSpan();
    const double m = std::numeric_limits<float>::max();
    auto widen = [&](double v, double dir) {
      if (!std::isfinite(v)) return float(dir * m);
      return float(std::clamp(v + dir * (1e-6 * std::abs(v) + 1e-6), -m, m));
    };
    p.conditionSpan = glm::vec4(widen(span.x, -1.0), widen(span.y, 1.0), 0.0f, 0.0f);
  }
}

void ConditionUpload::bind(const ShaderKey& key) const {
  if (key.conditionRules == 0) return;
  glBindTextureUnit(3, texture_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, terms_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, spans_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 9, widgetRules_.id());
}

}  // namespace easel
