#pragma once
// Helpers shared by the transfer-function tests (and the raycaster tests that build widgets).
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "data/error.h"
#include "tf/widget.h"

namespace easel::test {

// The message of the easel::Error `f` throws ("" and a failure when it throws none).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no easel::Error thrown";
  return "";
}

inline Widget makeWidget(WidgetShape shape, std::array<double, 4> p, glm::dvec3 colour = {1, 1, 1},
                         double opacity = 1.0, WidgetAxes axes = WidgetAxes::Value) {
  Widget w;
  w.shape = shape;
  w.axes = axes;
  w.p = p;
  w.colour = colour;
  w.opacity = opacity;
  return w;
}

}  // namespace easel::test

#define EXPECT_HAS(message, fragment)                               \
  EXPECT_NE(std::string(message).find(fragment), std::string::npos) \
      << "message: " << (message) << "\nexpected to contain: " << (fragment)
