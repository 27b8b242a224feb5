#include "renderer/raycast/tf_upload.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>

#include "tf/preintegration.h"

namespace easel {

namespace {
void linearClamped(GLuint tex) {
  glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

// Widgets as the shader's TfWidget records (p, colour + opacity, info as floats' bits) and the
// Points widgets' points after them.
void packWidgets(const TransferFunction& tf, std::vector<glm::vec4>& records,
                 std::vector<glm::vec4>& points) {
  records.clear();
  points.clear();
  for (const Widget& w : tf.widgets()) {
    if (!w.enabled || w.role != WidgetRole::Visual) continue;
    records.push_back(glm::vec4(float(w.p[0]), float(w.p[1]), float(w.p[2]), float(w.p[3])));
    records.push_back(glm::vec4(glm::vec3(w.colour), float(w.opacity)));
    const int first = int(points.size());
    for (const auto& q : w.opacityPoints)
      points.push_back(glm::vec4(float(q.value), float(q.opacity), 0.0f, 0.0f));
    for (const auto& q : w.colourPoints)
      points.push_back(glm::vec4(float(q.value), glm::vec3(q.rgb)));
    const glm::ivec4 info(int(w.shape), first, int(w.opacityPoints.size()),
                          int(w.colourPoints.size()));
    glm::vec4 bits;
    std::memcpy(&bits, &info, sizeof(bits));  // the ivec4 member of the std430 record
    records.push_back(bits);
  }
  if (points.empty()) points.push_back(glm::vec4(0.0f));  // SSBOs must not be empty
}
}  // namespace

void TfUpload::table1D(const TfLut& lut) {
  if (table1D_ && lut.rgba == table1DContents_) return;
  const int n = int(lut.rgba.size());
  if (!table1D_ || table1DContents_.size() != lut.rgba.size())
    table1D_ = gl::Texture::create1D(GL_RGBA32F, n, std::size_t(n) * 16,
                                     "transfer-function table (" + std::to_string(n) + " entries)");
  glTextureSubImage1D(table1D_.id(), 0, 0, n, GL_RGBA, GL_FLOAT, lut.rgba.data());
  linearClamped(table1D_.id());
  gl::checkError("uploading the transfer-function table");
  table1DContents_ = lut.rgba;
}

void TfUpload::table2D(const TfLut2D& t) {
  if (table2D_ && t.rgba == table2DContents_ && table2DWidth_ == t.nx) return;
  if (!table2D_ || table2DContents_.size() != t.rgba.size() || table2DWidth_ != t.nx)
    table2D_ = gl::Texture::create2D(GL_RGBA32F, t.nx, t.ny, t.rgba.size() * 16,
                                     "2D transfer-function table (" + std::to_string(t.nx) + "x" +
                                         std::to_string(t.ny) + ")");
  glTextureSubImage2D(table2D_.id(), 0, 0, 0, t.nx, t.ny, GL_RGBA, GL_FLOAT, t.rgba.data());
  linearClamped(table2D_.id());
  gl::checkError("uploading the 2D transfer-function table");
  table2DContents_ = t.rgba;
  table2DWidth_ = t.nx;
}

void TfUpload::widgets(const TransferFunction& tf) {
  std::vector<glm::vec4> records, points;
  packWidgets(tf, records, points);
  if (records.empty()) records.push_back(glm::vec4(0.0f));
  if (widgets_ && records == widgetContents_ && points == pointContents_) return;
  widgets_ = gl::Buffer::create(records.size() * 16, records.data(), 0,
                                "transfer-function widgets (" +
                                    std::to_string(records.size() / 3) + ")");
  points_ = gl::Buffer::create(points.size() * 16, points.data(), 0,
                               "transfer-function widget points (" +
                                   std::to_string(points.size()) + ")");
  widgetContents_ = std::move(records);
  pointContents_ = std::move(points);
}

void TfUpload::preIntegration(const std::vector<glm::vec4>& rgba, int n) {
  if (pre_ && rgba == preContents_) return;
  if (!pre_ || preContents_.size() != rgba.size())
    pre_ = gl::Texture::create2D(GL_RGBA32F, n, n, rgba.size() * 16,
                                 "pre-integration table (" + std::to_string(n) + "x" +
                                     std::to_string(n) + ")");
  glTextureSubImage2D(pre_.id(), 0, 0, 0, n, n, GL_RGBA, GL_FLOAT, rgba.data());
  linearClamped(pre_.id());
  gl::checkError("uploading the pre-integration table");
  preContents_ = rgba;
}

void TfUpload::prepare(const RenderJob& job, const ShaderKey& key, RaycastParams& p) {
  p.tfRangeY = glm::vec4(0.0f);
  p.tfInfo = glm::ivec4(0);
  auto setX = [&](double lo, double hi, int n) {
    // Padded table ends may pass FLT_MAX for float data at its limits; the scale stays exact.
    const double m = std::numeric_limits<float>::max();
    p.tfRange = glm::vec4(float(std::clamp(lo, -m, m)), float(std::clamp(hi, -m, m)),
                          float((n - 1) / (hi - lo)), float(n));
  };
  switch (key.tfSource) {
    case TfSource::Table1D:
      // A pre-integrated frame reads only its segment table.
      if (key.classification != Classification::PreIntegrated) table1D(job.classificationTable());
      setX(job.lut.lo, job.lut.hi, int(job.lut.rgba.size()));
      break;
    case TfSource::Table2D: {
      const TfLut2D t = job.classificationTable2D();
      table2D(t);
      setX(t.xlo, t.xhi, t.nx);
      p.tfRangeY = glm::vec4(float(t.ylo), float(t.yhi), float((t.ny - 1) / (t.yhi - t.ylo)), 0.0f);
      p.tfInfo.y = t.nx;
      p.tfInfo.z = t.ny;
      break;
    }
    case TfSource::Analytic:
      widgets(job.tf);
      p.tfInfo.x = int(widgetContents_.size() / 3);  // a lone placeholder record counts 0
      break;
  }
  if (key.tfSource != TfSource::Table1D || key.classification == Classification::PreIntegrated)
    table1D_ = gl::Texture(), table1DContents_.clear();
  if (key.tfSource != TfSource::Table2D) table2D_ = gl::Texture(), table2DContents_.clear();
  if (key.tfSource != TfSource::Analytic) {
    widgets_ = gl::Buffer();
    points_ = gl::Buffer();
    widgetContents_.clear();
    pointContents_.clear();
  }
  if (key.classification == Classification::PreIntegrated) {
    const int n = job.settings.preIntegrationSize;
    const PreIntegrationTable t = job.preIntegrationTable();
    preIntegration(t.rgba, n);
    p.tfRangeY.w = float((n - 1) / (t.hi - t.lo));
    p.tfInfo.w = n;
    p.tfRange.x = float(t.lo);  // pre-integrated frames read no other table: x is the segment table's
  } else {
    pre_ = gl::Texture();
    preContents_.clear();
  }
}

void TfUpload::bind(const ShaderKey& key) const {
  switch (key.tfSource) {
    case TfSource::Table1D: glBindTextureUnit(1, table1D_.id()); break;
    case TfSource::Table2D: glBindTextureUnit(1, table2D_.id()); break;
    case TfSource::Analytic:
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, widgets_.id());
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, points_.id());
      break;
  }
  if (key.classification == Classification::PreIntegrated) glBindTextureUnit(6, pre_.id());
}

}  // namespace easel
