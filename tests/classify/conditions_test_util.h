#pragma once
// Transfer functions with labelled widgets for the spatial-condition tests.
#include <string>
#include <vector>

#include "tests/tf/tf_test_util.h"
#include "tf/spatial_rules.h"
#include "tf/transfer_function.h"

namespace easel::test {

inline Widget labelled(WidgetShape shape, std::array<double, 4> p, glm::dvec3 colour,
                       double opacity, const std::string& label) {
  Widget w = makeWidget(shape, p, colour, opacity);
  w.label = label;
  return w;
}

// Air (< -900 HU), blood (contrast, 150..450 HU) and bone (> 600 HU) as trapezoids that do not
// overlap, so each material's classifier is 0 or 1 away from its edges.
inline TransferFunction airBloodBoneTf() {
  return TransferFunction(
      {labelled(WidgetShape::Trapezoid, {-1100, -1050, -950, -900}, {0.4, 0.7, 1.0}, 0.05, "air"),
       labelled(WidgetShape::Trapezoid, {150, 200, 400, 450}, {0.9, 0.2, 0.2}, 0.3, "blood"),
       labelled(WidgetShape::Ramp, {600, 800, 0, 0}, {1.0, 1.0, 0.9}, 0.6, "bone")},
      CombineRule::MaxOpacity, "air-blood-bone");
}

// Air, soft tissue and contrast-filled blood, as the pocket scenes have them.
inline TransferFunction airTissueBloodTf() {
  return TransferFunction(
      {labelled(WidgetShape::Trapezoid, {-1100, -1050, -900, -700}, {0.3, 0.7, 1.0}, 0.08, "air"),
       labelled(WidgetShape::Gaussian, {40, 30, 0, 0}, {0.9, 0.6, 0.5}, 0.02, "soft-tissue"),
       labelled(WidgetShape::Trapezoid, {150, 250, 400, 500}, {0.9, 0.1, 0.1}, 0.15, "blood")},
      CombineRule::MaxOpacity, "air-tissue-blood");
}

// `tf` with these rules (parsed against its labels) and default settings otherwise.
inline TransferFunction withRules(TransferFunction tf, const std::vector<std::string>& rules,
                                  DeEmphasis mode = DeEmphasis::Opacity) {
  for (const std::string& r : rules)
    tf.conditions.rules.push_back(parseSpatialRule(r, tf.labels(), "test"));
  tf.conditions.mode = mode;
  return tf;
}

}  // namespace easel::test
