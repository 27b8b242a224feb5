#include "tf/classifiers.h"

#include <algorithm>
#include <map>

namespace easel {

std::vector<double> normaliseWithNullClass(const std::vector<double>& likelihoods) {
  double sum = 0.0;
  for (double l : likelihoods) sum += l;
  const double scale = sum > 1.0 ? 1.0 / sum : 1.0;
  std::vector<double> p(likelihoods.size() + 1);
  double total = 0.0;
  for (std::size_t i = 0; i < likelihoods.size(); ++i) {
    p[i + 1] = likelihoods[i] * scale;
    total += p[i + 1];
  }
  p[0] = std::max(0.0, 1.0 - total);  // rounding may leave -1e-17 after a division
  return p;
}

MaterialClassifiers::MaterialClassifiers(const TransferFunction& tf)
    : labels_(tf.labels()), widgets_(tf.widgets()) {
  // A label with classifier widgets is defined by them alone: they exist to say what the
  // material is independently of how it is drawn.
  std::map<std::string, bool> hasClassifier;
  for (const Widget& w : widgets_)
    if (w.enabled && !w.label.empty() && w.role == WidgetRole::Classifier)
      hasClassifier[w.label] = true;
  for (std::size_t i = 0; i < widgets_.size(); ++i) {
    const Widget& w = widgets_[i];
    if (!w.enabled || w.label.empty()) continue;
    if (hasClassifier[w.label] && w.role != WidgetRole::Classifier) continue;
    members_.push_back({i, indexOf(w.label)});
  }
}

bool MaterialClassifiers::usesGradient() const {
  for (const Member& m : members_)
    if (widgets_[m.widget].is2D()) return true;
  return false;
}

int MaterialClassifiers::indexOf(const std::string& label) const {
  const auto it = std::lower_bound(labels_.begin(), labels_.end(), label);
  return (it != labels_.end() && *it == label) ? int(it - labels_.begin()) : -1;
}

std::vector<double> MaterialClassifiers::likelihoods(double x, double y) const {
  std::vector<double> l(labels_.size(), 0.0);
  for (const Member& m : members_)
    l[std::size_t(m.label)] =
        std::max(l[std::size_t(m.label)], widgets_[m.widget].shapeAt(x, y));
  return l;
}

std::vector<double> MaterialClassifiers::probabilities(double x, double y) const {
  return normaliseWithNullClass(likelihoods(x, y));
}

}  // namespace easel
