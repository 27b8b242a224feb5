#pragma once
// Material classifiers P(C_m | y) from a transfer function's labelled widgets.
//
// Each label m has a likelihood L_m(y) in [0, 1]: the largest shape (peak 1) of its classifier
// widgets if it has any, else of its visual widgets. The set is normalised only where it
// over-commits: with S = sum_m L_m(y),
//     P_m = L_m            where S <= 1,
//     P_m = L_m / S        where S > 1  (relative magnitudes kept, the sum becomes 1),
// and completed by the null class P_0 = 1 - sum_m P_m >= 0 ("none of the labelled materials").
// Dividing by max(1, S) rather than always by S + P_0 is what makes adding the null class leave
// likelihoods that already sum to at most 1 unchanged (the equivalence the thesis notes); it is
// tested in tests/tf/classifiers_test.cpp.
#include <string>
#include <vector>

#include "tf/transfer_function.h"

namespace easel {

class MaterialClassifiers {
 public:
  explicit MaterialClassifiers(const TransferFunction& tf);

  // Labels in the order of likelihoods() / probabilities() (index i <-> class i + 1).
  const std::vector<std::string>& labels() const { return labels_; }
  // Whether a likelihood depends on the second attribute (a labelled 2D widget).
  bool usesGradient() const;
  // -1 when the function has no widget with this label.
  int indexOf(const std::string& label) const;

  // L_m(x, y), one per label, unnormalised.
  std::vector<double> likelihoods(double x, double y = 0.0) const;
  // {P_0, P_1, ..., P_M}: the null class first, then one per label; they sum to 1.
  std::vector<double> probabilities(double x, double y = 0.0) const;

 private:
  struct Member {
    std::size_t widget;  // index into widgets_ (not a pointer: copies must stay valid)
    int label;
  };
  std::vector<std::string> labels_;
  std::vector<Member> members_;
  std::vector<Widget> widgets_;  // a copy: classifiers outlive the function they came from
};

// The normalisation alone, on any likelihood vector: returns {P_0, P_1..P_M}.
std::vector<double> normaliseWithNullClass(const std::vector<double>& likelihoods);

}  // namespace easel
