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

void TfUpload::uploadGroupTables(const ConditionTables& t) {
  if (groups_ && t.rgba == groupContents_) return;
  const glm::ivec2 size(t.n, 2 * t.groups);
  if (!groups_ || size != groupSize_)
    groups_ = gl::Texture::create2D(GL_RGBA32F, size.x, size.y, t.rgba.size() * 16,
                                    "conditioned transfer-function tables (" +
                                        std::to_string(t.groups) + " groups of " +
                                        std::to_string(t.n) + ")");
  glTextureSubImage2D(groups_.id(), 0, 0, 0, size.x, size.y, GL_RGBA, GL_FLOAT, t.rgba.data());
  linearClamped(groups_.id());
  gl::checkError("uploading the conditioned transfer-function tables");
  groupContents_ = t.rgba;
  groupSize_ = size;
}

TfUpload::TableInputs TfUpload::inputsOf(const RenderJob& job) {
  TableInputs in;
  in.tf = job.tf;
  in.lut = job.lut.rgba;
  in.lutLo = job.lut.lo;
  in.lutHi = job.lut.hi;
  in.tableSize = job.settings.tfTableSize;
  in.preIntegrationSize = job.settings.preIntegrationSize;
  in.perSample = job.opacityPerSample();
  in.worldStep = job.worldStep();
  in.unitDistance = job.opacityUnitDistance;
  const ValueRange r = job.volume->valueRange();
  in.valueMin = r.min;
  in.valueMax = r.max;
  return in;
}

void TfUpload::table2D(const RenderJob& job, const TableInputs& inputs) {
  if (table2D_ && inputs == table2DInputs_) return;
  const TfLut2D t = job.classificationTable2D();
  if (!table2D_ || table2DSize_ != glm::ivec2(t.nx, t.ny))
    table2D_ = gl::Texture::create2D(GL_RGBA32F, t.nx, t.ny, t.rgba.size() * 16,
                                     "2D transfer-function table (" + std::to_string(t.nx) + "x" +
                                         std::to_string(t.ny) + ")");
  glTextureSubImage2D(table2D_.id(), 0, 0, 0, t.nx, t.ny, GL_RGBA, GL_FLOAT, t.rgba.data());
  linearClamped(table2D_.id());
  gl::checkError("uploading the 2D transfer-function table");
  table2DInputs_ = inputs;
  table2DSize_ = {t.nx, t.ny};
  table2DRange_ = {t.xlo, t.xhi, t.ylo, t.yhi};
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

void TfUpload::preIntegration(const RenderJob& job, const TableInputs& inputs) {
  if (pre_ && inputs == preInputs_) return;
  const PreIntegrationTable t = job.preIntegrationTable();
  const int n = t.n;
  if (!pre_ || preSize_ != n)
    pre_ = gl::Texture::create2D(GL_RGBA32F, n, n, t.rgba.size() * 16,
                                 "pre-integration table (" + std::to_string(n) + "x" +
                                     std::to_string(n) + ")");
  glTextureSubImage2D(pre_.id(), 0, 0, 0, n, n, GL_RGBA, GL_FLOAT, t.rgba.data());
  linearClamped(pre_.id());
  gl::checkError("uploading the pre-integration table");
  preInputs_ = inputs;
  preSize_ = n;
  preRange_ = {t.lo, t.hi};
}

void TfUpload::prepare(const RenderJob& job, const ShaderKey& key,
                       const ConditionTables& groupTables, RaycastParams& p) {
  p.tfRangeY = glm::vec4(0.0f);
  p.preRange = glm::vec4(0.0f);
  p.tfInfo = glm::ivec4(0);
  const bool cpuTables =
      key.tfSource == TfSource::Table2D || key.classification == Classification::PreIntegrated;
  const TableInputs inputs = cpuTables ? inputsOf(job) : TableInputs{};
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
      table2D(job, inputs);
      const glm::dvec4 r = table2DRange_;
      const glm::ivec2 n = table2DSize_;
      setX(r.x, r.y, n.x);
      p.tfRangeY = glm::vec4(float(r.z), float(r.w), float((n.y - 1) / (r.w - r.z)), 0.0f);
      p.tfInfo.y = n.x;
      p.tfInfo.z = n.y;
      break;
    }
    case TfSource::Analytic:
      widgets(job.tf);
      p.tfInfo.x = int(widgetContents_.size() / 3);  // a lone placeholder record counts 0
      break;
    case TfSource::GroupTables:
      uploadGroupTables(groupTables);
      setX(groupTables.lo, groupTables.hi, groupTables.n);
      break;
    case TfSource::ShiftTables: {
      const ShiftTables t = job.shiftTables();
      uploadGroupTables(t.groups);
      setX(t.groups.lo, t.groups.hi, t.groups.n);
      break;
    }
    case TfSource::FeatureTables: {  // renderer/raycast/boundary_upload.h uploads them
      const BoundaryFeatures& f = job.boundary->features;
      setX(f.lo, f.hi, f.n);
      if (f.twoD()) {
        p.tfRangeY =
            glm::vec4(float(f.ylo), float(f.yhi), float((f.ny - 1) / (f.yhi - f.ylo)), 0.0f);
        p.tfInfo.z = f.ny;
      }
      break;
    }
  }
  if (key.tfSource != TfSource::GroupTables && key.tfSource != TfSource::ShiftTables)
    groups_ = gl::Texture(), groupContents_.clear();
  if (key.tfSource != TfSource::Table1D || key.classification == Classification::PreIntegrated)
    table1D_ = gl::Texture(), table1DContents_.clear();
  if (key.tfSource != TfSource::Table2D) table2D_ = gl::Texture();
  if (key.tfSource != TfSource::Analytic) {
    widgets_ = gl::Buffer();
    points_ = gl::Buffer();
    widgetContents_.clear();
    pointContents_.clear();
  }
  if (key.classification == Classification::PreIntegrated) {
    preIntegration(job, inputs);
    p.preRange = glm::vec4(float(preRange_.x), float((preSize_ - 1) / (preRange_.y - preRange_.x)),
                           0.0f, 0.0f);
    p.tfInfo.w = preSize_;
  } else {
    pre_ = gl::Texture();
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
    case TfSource::GroupTables:
    case TfSource::ShiftTables: glBindTextureUnit(5, groups_.id()); break;
    case TfSource::FeatureTables: break;  // renderer/raycast/boundary_upload.h binds them
  }
  if (key.classification == Classification::PreIntegrated) glBindTextureUnit(6, pre_.id());
}

}  // namespace easel
