#include "app/viewer/tf_editor_base.h"

#include <algorithm>

#include "data/error.h"
#include "tf/labels.h"
#include "tf/presets.h"
#include "tf/tf_file.h"

namespace easel {

namespace {

// Colours for new widgets, by index: distinct and light enough to read over the histogram.
const glm::dvec3 kNewColours[] = {{0.95, 0.75, 0.55}, {0.85, 0.25, 0.2}, {0.95, 0.95, 0.9},
                                  {0.35, 0.6, 0.95},  {0.5, 0.85, 0.45}, {0.9, 0.8, 0.3}};

}  // namespace

TfEditorBase::TfEditorBase(TransferFunction tf, std::size_t undoDepth)
    : tf_(std::move(tf)), saved_(tf_), depth_(std::max<std::size_t>(undoDepth, 1)) {}

void TfEditorBase::checkIndex(int i) const {
  if (i < 0 || std::size_t(i) >= tf_.widgets().size())
    throw Error("no widget " + std::to_string(i) + " (the function has " +
                std::to_string(tf_.widgets().size()) + ")");
}

void TfEditorBase::snapshot() {
  if (dragging_) {
    if (dragRecorded_) return;
    dragRecorded_ = true;
  }
  undo_.push_back(tf_);
  while (undo_.size() > depth_) undo_.pop_front();
  redo_.clear();
}

void TfEditorBase::commit(std::vector<Widget> widgets) {
  TransferFunction next(std::move(widgets), tf_.combineRule(), tf_.name());
  next.opacityUnitDistance = tf_.opacityUnitDistance;
  next.conditions = tf_.conditions;
  replace(std::move(next));
}

void TfEditorBase::replace(TransferFunction tf) {
  if (tf == tf_) return;
  snapshot();
  tf_ = std::move(tf);
  ++revision_;
}

glm::dvec3 TfEditorBase::newColour() const {
  return kNewColours[tf_.widgets().size() % std::size(kNewColours)];
}

int TfEditorBase::newZ() const {
  int z = 0;
  for (const Widget& o : tf_.widgets()) z = std::max(z, o.z + 1);
  return z;
}

int TfEditorBase::appendWidget(Widget w, double opacity) {
  w.opacity = std::clamp(opacity, 0.0, 1.0);
  w.colour = newColour();
  w.z = newZ();
  std::vector<Widget> widgets = tf_.widgets();
  widgets.push_back(std::move(w));
  commit(std::move(widgets));
  return int(tf_.widgets().size()) - 1;
}

std::vector<int> TfEditorBase::topmostFirst() const {
  const auto& w = tf_.widgets();
  std::vector<int> order(w.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = int(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return w[std::size_t(a)].z > w[std::size_t(b)].z ||
           (w[std::size_t(a)].z == w[std::size_t(b)].z && a > b);
  });
  return order;
}

void TfEditorBase::remove(int i) {
  checkIndex(i);
  std::vector<Widget> widgets = tf_.widgets();
  widgets.erase(widgets.begin() + i);
  commit(std::move(widgets));
}

void TfEditorBase::setColour(int i, const glm::dvec3& rgb) {
  checkIndex(i);
  std::vector<Widget> widgets = tf_.widgets();
  widgets[std::size_t(i)].colour = glm::clamp(rgb, glm::dvec3(0.0), glm::dvec3(1.0));
  widgets[std::size_t(i)].colourPoints.clear();  // a points widget becomes one colour
  commit(std::move(widgets));
}

void TfEditorBase::setOpacity(int i, double opacity) {
  checkIndex(i);
  std::vector<Widget> widgets = tf_.widgets();
  widgets[std::size_t(i)].opacity = std::clamp(opacity, 0.0, 1.0);
  commit(std::move(widgets));
}

void TfEditorBase::setLabel(int i, const std::string& label) {
  checkIndex(i);
  std::vector<Widget> widgets = tf_.widgets();
  const std::string canonical = canonicalLabel(label);
  widgets[std::size_t(i)].label = isVocabularyLabel(canonical) ? canonical : label;
  commit(std::move(widgets));
}

void TfEditorBase::setConditions(SpatialConditions conditions) {
  conditions.validate("spatial conditions");
  TransferFunction next = tf_;
  next.conditions = std::move(conditions);
  replace(std::move(next));
}

void TfEditorBase::setCombineRule(CombineRule rule) {
  TransferFunction next(tf_.widgets(), rule, tf_.name());
  next.opacityUnitDistance = tf_.opacityUnitDistance;
  next.conditions = tf_.conditions;
  replace(std::move(next));
}

void TfEditorBase::applyPreset(const std::string& name) {
  TransferFunction p = presetTransferFunction(name);
  if (const std::string why = whyNot(p); !why.empty())
    throw Error("preset '" + name + "' " + why);
  replace(std::move(p));
}

void TfEditorBase::load(const std::filesystem::path& path) {
  TransferFunction t = loadTransferFunction(path);
  if (const std::string why = whyNot(t); !why.empty()) throw Error(path.string() + " " + why);
  replace(t);
  saved_ = std::move(t);
  lastFile_ = path.string();
}

void TfEditorBase::save(const std::filesystem::path& path) {
  saveTransferFunction(tf_, path);
  saved_ = tf_;
  lastFile_ = path.string();
}

void TfEditorBase::beginDrag() {
  dragging_ = true;
  dragRecorded_ = false;
}

void TfEditorBase::endDrag() {
  dragging_ = false;
  dragRecorded_ = false;
}

bool TfEditorBase::undo() {
  if (undo_.empty()) return false;
  endDrag();
  redo_.push_back(std::move(tf_));
  tf_ = std::move(undo_.back());
  undo_.pop_back();
  ++revision_;
  return true;
}

bool TfEditorBase::redo() {
  if (redo_.empty()) return false;
  endDrag();
  undo_.push_back(std::move(tf_));
  tf_ = std::move(redo_.back());
  redo_.pop_back();
  ++revision_;
  return true;
}

}  // namespace easel
