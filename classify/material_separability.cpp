#include "classify/material_separability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "data/error.h"
#include "tf/classifiers.h"
#include "tf/labels.h"

namespace easel {

namespace {

std::string dimsText(const Volume& v) {
  const auto& d = v.dims();
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
}

void checkClasses(const std::vector<MaterialLabel>& classes) {
  if (classes.empty()) throw Error("material separability needs at least one material to classify");
  for (std::size_t a = 0; a < classes.size(); ++a)
    for (std::size_t b = a + 1; b < classes.size(); ++b) {
      if (classes[a].material == classes[b].material)
        throw Error(std::string("material separability: ") + materialName(classes[a].material) +
                    " is given twice (as '" + classes[a].label + "' and '" + classes[b].label +
                    "'); give each truth material once");
      if (canonicalLabel(classes[a].label) == canonicalLabel(classes[b].label))
        throw Error("material separability: the label '" + classes[a].label + "' is given for " +
                    materialName(classes[a].material) + " and " +
                    materialName(classes[b].material) + "; give each material its own label");
    }
}

// The truth map must label the values' voxels one for one.
void checkTruth(const Volume& values, const Volume& truth) {
  if (truth.type() != VoxelType::U8 || truth.components() != 1)
    throw Error(std::string("the truth map must be a one-channel U8 label volume (Material "
                            "values), got ") +
                voxelTypeName(truth.type()) + " with " + std::to_string(truth.components()) +
                " channels");
  bool same = truth.dims() == values.dims();
  for (int c = 0; c < 4 && same; ++c)
    for (int r = 0; r < 4 && same; ++r)
      same = std::abs(truth.voxelToWorld[c][r] - values.voxelToWorld[c][r]) <= 1e-6;
  if (!same)
    throw Error("the truth map (" + dimsText(truth) + ") is not on the values' grid (" +
                dimsText(values) +
                "); sample both from the same phantom options, or resample the labels first");
}

void checkChannel(const Volume& values, int channel) {
  if (channel < 0 || channel >= values.components())
    throw Error("channel " + std::to_string(channel) + " does not exist: the volume has " +
                std::to_string(values.components()) + " channel(s)");
}

void checkBinWidth(double w, const char* axis) {
  if (!(w > 0.0) || !std::isfinite(w))
    throw Error(std::string("the bin width") + axis + " must be positive and finite, got " +
                std::to_string(w));
}

SeparabilityReport emptyReport(const std::vector<MaterialLabel>& classes) {
  SeparabilityReport r;
  r.classes = classes;
  r.confusion.assign(classes.size(), std::vector<std::size_t>(classes.size() + 1, 0));
  return r;
}

void record(SeparabilityReport* r, std::size_t truth, std::size_t classified, std::size_t n = 1) {
  r->confusion[truth][classified] += n;
  r->voxels += n;
  if (classified != truth) r->errors += n;
}

// Calls f(i, j, k, t) for every voxel whose truth is classes[t].
template <class F>
void forEachClassVoxel(const Volume& truth, const std::vector<MaterialLabel>& classes, F f) {
  std::array<int, 256> classOf;
  classOf.fill(-1);
  for (std::size_t t = 0; t < classes.size(); ++t)
    classOf[std::size_t(classes[t].material)] = int(t);
  const auto& d = truth.dims();
  const std::uint8_t* labels = truth.as<std::uint8_t>();
  std::size_t n = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i, ++n)
        if (const int t = classOf[labels[n]]; t >= 0) f(i, j, k, std::size_t(t));
}

// Bayes per bin: `key` gives a voxel's bin (nullopt: skip it); each bin goes to its majority
// truth class.
template <class Key>
SeparabilityReport bestBinned(const Volume& truth, const std::vector<MaterialLabel>& classes,
                              Key key) {
  std::map<std::array<long long, 2>, std::vector<std::size_t>> bins;
  forEachClassVoxel(truth, classes, [&](int i, int j, int k, std::size_t t) {
    const std::optional<std::array<long long, 2>> b = key(i, j, k);
    if (!b) return;
    auto& counts = bins[*b];
    if (counts.empty()) counts.assign(classes.size(), 0);
    ++counts[t];
  });
  SeparabilityReport r = emptyReport(classes);
  for (const auto& [bin, counts] : bins) {
    const auto winner =
        std::size_t(std::max_element(counts.begin(), counts.end()) - counts.begin());
    for (std::size_t t = 0; t < counts.size(); ++t) record(&r, t, winner, counts[t]);
  }
  return r;
}

long long binOf(double x, double width) { return (long long)std::floor(x / width); }

}  // namespace

std::size_t SeparabilityReport::truthCount(std::size_t t) const {
  std::size_t n = 0;
  for (std::size_t c : confusion.at(t)) n += c;
  return n;
}

std::string SeparabilityReport::summary() const {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.2f%%", 100.0 * errorRate());
  std::string s = std::string("error ") + rate + " of " + std::to_string(voxels) + " voxels";
  for (std::size_t t = 0; t < classes.size(); ++t) {
    s += "; " + classes[t].label + " " + std::to_string(truthCount(t)) + ":";
    std::string wrong;
    for (std::size_t c = 0; c <= classes.size(); ++c) {
      if (c == t || confusion[t][c] == 0) continue;
      wrong += (wrong.empty() ? " " : ", ") + std::to_string(confusion[t][c]) + " as " +
               (c < classes.size() ? classes[c].label : std::string("other"));
    }
    s += wrong.empty() ? " all right" : wrong;
  }
  return s;
}

SeparabilityReport classifierSeparability(const Volume& values, const Volume& truth,
                                          const TransferFunction& tf,
                                          const std::vector<MaterialLabel>& classes) {
  checkClasses(classes);
  checkTruth(values, truth);
  const std::string tfName = tf.name().empty() ? "the transfer function" : "'" + tf.name() + "'";
  if (tf.axes() == WidgetAxes::ValueGradient)
    throw Error(tfName +
                " is over value and gradient magnitude; separability is measured over "
                "the channels' values (use a 1D or a two-channel function)");
  const bool twoChannels = tf.axes() == WidgetAxes::TwoChannels;
  if (twoChannels && values.components() < 2)
    throw Error(tfName + " is over two channels but the volume has " +
                std::to_string(values.components()) +
                " channel; give it a two-channel volume (e.g. phantom dual-energy)");

  const MaterialClassifiers classifiers(tf);
  // Classifier label index -> class index, classes.size() for labels that are no class's.
  std::vector<std::size_t> classOfLabel(classifiers.labels().size(), classes.size());
  for (std::size_t t = 0; t < classes.size(); ++t) {
    bool found = false;
    for (std::size_t l = 0; l < classifiers.labels().size(); ++l)
      if (canonicalLabel(classifiers.labels()[l]) == canonicalLabel(classes[t].label)) {
        classOfLabel[l] = t;
        found = true;
      }
    if (!found) {
      std::string known;
      for (const auto& l : classifiers.labels()) known += (known.empty() ? "" : ", ") + l;
      throw Error(tfName + " has no widget labelled '" + classes[t].label + "'" +
                  labelSuggestion(classes[t].label) + " to classify " +
                  materialName(classes[t].material) +
                  (known.empty() ? std::string(" (it has no labelled widgets)")
                                 : " (its labels: " + known + ")"));
    }
  }

  SeparabilityReport r = emptyReport(classes);
  forEachClassVoxel(truth, classes, [&](int i, int j, int k, std::size_t t) {
    const double x = values.value(i, j, k, 0);
    const double y = twoChannels ? values.value(i, j, k, 1) : 0.0;
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    const std::vector<double> p = classifiers.probabilities(x, y);
    const auto winner = std::size_t(std::max_element(p.begin(), p.end()) - p.begin());
    record(&r, t, winner == 0 ? classes.size() : classOfLabel[winner - 1]);
  });
  return r;
}

SeparabilityReport bestThresholdSeparability(const Volume& values, int channel, const Volume& truth,
                                             const std::vector<MaterialLabel>& classes,
                                             double binWidth) {
  checkClasses(classes);
  checkTruth(values, truth);
  checkChannel(values, channel);
  checkBinWidth(binWidth, "");
  return bestBinned(truth, classes, [&](int i, int j, int k) {
    const double x = values.value(i, j, k, channel);
    return std::isfinite(x) ? std::optional(std::array<long long, 2>{binOf(x, binWidth), 0})
                            : std::nullopt;
  });
}

SeparabilityReport bestJointSeparability(const Volume& values, std::array<int, 2> channels,
                                         const Volume& truth,
                                         const std::vector<MaterialLabel>& classes,
                                         glm::dvec2 binWidth) {
  checkClasses(classes);
  checkTruth(values, truth);
  checkChannel(values, channels[0]);
  checkChannel(values, channels[1]);
  checkBinWidth(binWidth.x, " along x");
  checkBinWidth(binWidth.y, " along y");
  return bestBinned(truth, classes, [&](int i, int j, int k) {
    const double x = values.value(i, j, k, channels[0]), y = values.value(i, j, k, channels[1]);
    return std::isfinite(x) && std::isfinite(y)
               ? std::optional(std::array<long long, 2>{binOf(x, binWidth.x), binOf(y, binWidth.y)})
               : std::nullopt;
  });
}

}  // namespace easel
