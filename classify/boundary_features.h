#pragma once
// The features of boundary-aware reconstruction (classify/boundary_aware.h): one per label that
// has a drawn widget. Each carries its visual table, so that the GPU and the CPU reference read
// the same discretisation: the label's own visual widgets alone, combined by the function's
// rule, opacity per unit distance (not corrected: validity scales it before the correction).
// The domain is the union of every labelled widget's key range (visual or classifier): outside
// it each visual is constant, so clamping to the table's ends is exact there. P(f | y) comes
// from tf/classifiers.h, normalised against every label (classifier-only widgets included), so
// overlapping classifiers share a voxel (VoxelProbabilities in classify/boundary_aware.h).
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "tf/transfer_function.h"

namespace easel {

inline constexpr int kMaxBoundaryFeatures = 8;

struct BoundaryFeatures {
  std::vector<std::string> labels;  // canonical, sorted
  CombineRule rule = CombineRule::MaxOpacity;
  double lo = 0.0, hi = 1.0;
  int n = 0;                  // entries per table
  std::vector<TfLut> visual;  // one per feature
  // Functions over (value, gradient magnitude): each feature's visual is a 2D table over
  // (z_f, |grad z_f|), n by ny entries, y over [ylo, yhi]; `visual` is then empty. Functions
  // over two channels: the same over (z_f, z'_f), z'_f the feature's signal in channel 1.
  bool overGradient = false;
  bool overChannels = false;
  bool twoD() const { return overGradient || overChannels; }
  double ylo = 0.0, yhi = 1.0;
  int ny = 0;
  std::vector<TfLut2D> visual2D;

  // Throws easel::Error naming `where` when a drawn widget has no label (it has no classifier
  // to reconstruct from), when no drawn widget is labelled, or when there are more than
  // kMaxBoundaryFeatures labels with drawn widgets.
  static BoundaryFeatures of(const TransferFunction& tf, int tableSize, const std::string& where);

  int count() const { return int(labels.size()); }
  // Feature f's colour and opacity at signal value z; y is its world gradient's magnitude
  // (functions over gradient magnitude) or its channel-1 signal (over two channels), else unread.
  glm::dvec4 visualAt(int feature, double z, double y) const;
};

}  // namespace easel
