// Opacity correction: exactness of the double form, stability of the float (GPU) form.
#include <gtest/gtest.h>

#include <cmath>

#include "tf/opacity_correction.h"

namespace easel {
namespace {

TEST(Opacity, KnownAnswers) {
  EXPECT_DOUBLE_EQ(correctedOpacity(0.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(correctedOpacity(1.0, 0.5), 1.0);
  EXPECT_NEAR(correctedOpacity(0.5, 2.0), 0.75, 1e-15);
  EXPECT_NEAR(correctedOpacity(0.75, 0.5), 0.5, 1e-15);
}

TEST(Opacity, FloatFormMatchesDoubleAtTinySteps) {
  // The naive float 1 - pow(1 - a, s) returns ~6e-8 here; the answer is 1e-10.
  const double exact = correctedOpacity(1e-6, 1e-4);
  EXPECT_NEAR(exact, 1e-10, 1e-15);
  EXPECT_NEAR(correctedOpacityFloat(1e-6f, 1e-4f), exact, 1e-3 * exact);
}

TEST(Opacity, FloatFormIsFiniteMonotoneAndBoundedOverTheSweep) {
  for (float s : {1e-4f, 1e-3f, 0.01f, 0.1f, 0.5f, 1.0f, 2.0f, 4.0f, 8.0f}) {
    float prev = 0.0f;
    for (int i = 0; i <= 1000; ++i) {
      const float a = float(i) / 1000.0f;
      const float c = correctedOpacityFloat(a, s);
      ASSERT_TRUE(std::isfinite(c)) << "a=" << a << " s=" << s;
      ASSERT_GE(c, 0.0f);
      ASSERT_LE(c, 1.0f);
      ASSERT_GE(c, prev) << "not monotone at a=" << a << " s=" << s;
      const double exact = correctedOpacity(a, s);
      ASSERT_NEAR(c, exact, 2e-6 + 1e-5 * exact) << "a=" << a << " s=" << s;
      prev = c;
    }
  }
}

}  // namespace
}  // namespace easel
