// Opacity correction (tf/opacity_correction.h) swept over steps s in [1e-4, 4] (60 values, log
// spaced) and opacities in [0, 1] (0, 1e-12, 1e-9, 1e-6, 1e-3, 0.01..0.99, 1 - 1e-6, 1): the
// double reference and the float mirror of the GLSL code stay finite, in [0, 1] and monotone,
// and the float one tracks the double one, including the small a*s case that the naive float
// form 1 - powf(1 - a, s) loses entirely.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "tf/opacity_correction.h"
#include "tf/transfer_function.h"

namespace easel {
namespace {

std::vector<double> steps() {
  std::vector<double> s;
  const int n = 60;
  for (int i = 0; i < n; ++i) s.push_back(1e-4 * std::pow(4.0 / 1e-4, double(i) / (n - 1)));
  return s;
}

std::vector<double> alphas() {
  std::vector<double> a = {0.0, 1e-12, 1e-9, 1e-6, 1e-3};
  for (int i = 1; i <= 99; ++i) a.push_back(i / 100.0);
  a.push_back(1.0 - 1e-6);
  a.push_back(1.0);
  return a;
}

// The naive float form the header warns about.
float naiveFloat(float a, float s) { return 1.0f - std::pow(1.0f - a, s); }

// One float ulp above |v| (the tolerance for the float version's monotonicity).
float ulp(float v) {
  const float m = std::fabs(v);
  return std::nextafter(m, std::numeric_limits<float>::infinity()) - m;
}

TEST(OpacityCorrection, KnownAnswers) {
  for (double s : {1e-4, 0.5, 1.0, 2.0, 4.0}) {
    EXPECT_EQ(correctedOpacity(0.0, s), 0.0);
    EXPECT_EQ(correctedOpacity(1.0, s), 1.0);
    EXPECT_EQ(correctedOpacity(-0.5, s), 0.0);  // clamped
    EXPECT_EQ(correctedOpacity(1.5, s), 1.0);
    EXPECT_EQ(correctedOpacityFloat(0.0f, float(s)), 0.0f);
    EXPECT_EQ(correctedOpacityFloat(1.0f, float(s)), 1.0f);
  }
  for (double a : {1e-9, 0.01, 0.3, 0.5, 0.99}) {
    EXPECT_NEAR(correctedOpacity(a, 1.0), a, 1e-15 * a) << a;  // one unit step: unchanged
    EXPECT_NEAR(correctedOpacity(a, 2.0), 2 * a - a * a, 1e-15) << a;   // two unit steps
    EXPECT_NEAR(correctedOpacity(a, 0.5), 1 - std::sqrt(1 - a), 1e-15) << a;
  }
  // Two half steps compose to one full step.
  const double half = correctedOpacity(0.4, 0.5);
  EXPECT_NEAR(1 - (1 - half) * (1 - half), 0.4, 1e-15);
}

TEST(OpacityCorrection, SweepIsFiniteAndInTheUnitInterval) {
  int checked = 0;
  for (double s : steps())
    for (double a : alphas()) {
      const double d = correctedOpacity(a, s);
      const float f = correctedOpacityFloat(float(a), float(s));
      EXPECT_TRUE(std::isfinite(d)) << "a=" << a << " s=" << s;
      EXPECT_TRUE(std::isfinite(f)) << "a=" << a << " s=" << s;
      EXPECT_GE(d, 0.0) << "a=" << a << " s=" << s;
      EXPECT_LE(d, 1.0) << "a=" << a << " s=" << s;
      EXPECT_GE(f, 0.0f) << "a=" << a << " s=" << s;
      EXPECT_LE(f, 1.0f) << "a=" << a << " s=" << s;
      if (a > 0.0) {  // no underflow to 0
        EXPECT_GT(d, 0.0) << "a=" << a << " s=" << s;
        EXPECT_GT(f, 0.0f) << "a=" << a << " s=" << s;
      }
      ++checked;
    }
  EXPECT_EQ(checked, 60 * 106);
}

// The double version must be non-decreasing exactly; the float version may step back by at
// most one float ulp of the larger value (rounding of its last operation), nothing more.
TEST(OpacityCorrection, SweepIsMonotoneInAlphaAndInStep) {
  const std::vector<double> ss = steps(), as = alphas();
  int floatSlips = 0;
  for (double s : ss) {
    for (std::size_t i = 1; i < as.size(); ++i) {
      EXPECT_GE(correctedOpacity(as[i], s), correctedOpacity(as[i - 1], s))
          << "alpha " << as[i - 1] << " -> " << as[i] << " at s=" << s;
      const float f0 = correctedOpacityFloat(float(as[i - 1]), float(s));
      const float f1 = correctedOpacityFloat(float(as[i]), float(s));
      EXPECT_GE(f1, f0 - ulp(f0)) << "alpha " << as[i - 1] << " -> " << as[i] << " at s=" << s;
      floatSlips += f1 < f0;
    }
  }
  for (double a : as) {
    for (std::size_t i = 1; i < ss.size(); ++i) {
      EXPECT_GE(correctedOpacity(a, ss[i]), correctedOpacity(a, ss[i - 1]))
          << "s " << ss[i - 1] << " -> " << ss[i] << " at alpha=" << a;
      const float f0 = correctedOpacityFloat(float(a), float(ss[i - 1]));
      const float f1 = correctedOpacityFloat(float(a), float(ss[i]));
      EXPECT_GE(f1, f0 - ulp(f0)) << "s " << ss[i - 1] << " -> " << ss[i] << " at alpha=" << a;
      floatSlips += f1 < f0;
    }
  }
  RecordProperty("float_monotonicity_slips", floatSlips);
  std::printf("[opacity sweep] float monotonicity: %d steps back (tolerance 1 ulp)\n", floatSlips);
}

// Across the switch between the series and std::exp / std::log (|x| = 1e-3), densely.
TEST(OpacityCorrection, FloatIsMonotoneAcrossItsSeriesSwitch) {
  for (float a : {0.01f, 0.1f, 0.5f, 0.9f, 0.99f}) {
    const float s0 = -1e-3f / std::log(1.0f - a);  // s * log(1 - a) = -1e-3 here
    float prev = correctedOpacityFloat(a, s0 * 0.99f);
    for (float s = s0 * 0.99f; s < s0 * 1.01f; s += s0 * 1e-5f) {
      const float f = correctedOpacityFloat(a, s);
      EXPECT_GE(f, prev - ulp(prev)) << "a=" << a << " s=" << s;
      prev = f;
    }
  }
  float prev = 0.0f;
  for (float a = 9e-4f; a < 1.1e-3f; a = std::nextafter(a, 1.0f)) {
    const float f = correctedOpacityFloat(a, 1.0f);
    ASSERT_GE(f, prev - ulp(prev)) << "a=" << a;
    prev = f;
  }
}

struct SweepError {
  double maxRelative = 0.0;
  double atAlpha = 0.0, atStep = 0.0;
  int compared = 0;          // results >= 1e-30
  int over1e6 = 0;           // of those, relative error >= 1e-6
  double maxRelativeInSeries = 0.0;  // where both log1p and expm1 use the series
  int naiveOff10Percent = 0; // the naive form off by more than 10%
};

// Relative error of the float version against the double one at the same (float) inputs, so
// that only the algorithm is measured, not the rounding of a and s to float.
SweepError sweepError() {
  SweepError e;
  for (double s : steps())
    for (double a : alphas()) {
      const float af = float(a), sf = float(s);
      const double d = correctedOpacity(double(af), double(sf));
      if (d < 1e-30) continue;
      const double rel = std::abs(double(correctedOpacityFloat(af, sf)) - d) / d;
      ++e.compared;
      if (rel >= 1e-6) ++e.over1e6;
      if (a < 1e-3 && std::abs(double(sf) * std::log1p(-double(af))) < 1e-3)
        e.maxRelativeInSeries = std::max(e.maxRelativeInSeries, rel);
      if (rel > e.maxRelative) {
        e.maxRelative = rel;
        e.atAlpha = a;
        e.atStep = s;
      }
      if (std::abs(double(naiveFloat(af, sf)) - d) / d > 0.1) ++e.naiveOff10Percent;
    }
  return e;
}

// Within the series range (|x| < 1e-3 for both log1p and expm1: tiny opacities and steps, where
// the naive form fails) the float version is within 1e-6 of double. Beyond it, log(1 + x) and
// exp(x) - 1 in float round 1 + x and lose up to 3e-5 relative (tf/opacity_correction.h says
// why Kahan's corrected forms are not used on GPUs); that is a hundredth of an 8-bit level.
TEST(OpacityCorrection, FloatMatchesDoubleWithinTheStatedBounds) {
  const SweepError e = sweepError();
  RecordProperty("sweep_points", 60 * 106);
  RecordProperty("sweep_compared", e.compared);
  RecordProperty("sweep_max_relative_error", std::to_string(e.maxRelative));
  RecordProperty("sweep_points_over_1e-6", e.over1e6);
  RecordProperty("naive_points_off_by_10_percent", e.naiveOff10Percent);
  std::printf(
      "[opacity sweep] %d steps x %d alphas: float vs double max relative error %.3g "
      "(at a=%g, s=%.3g) over %d results >= 1e-30; %d of them >= 1e-6; naive 1-powf(1-a,s) "
      "off by >10%% at %d; in the series range max %.3g\n",
      int(steps().size()), int(alphas().size()), e.maxRelative, e.atAlpha, e.atStep, e.compared,
      e.over1e6, e.naiveOff10Percent, e.maxRelativeInSeries);
  EXPECT_EQ(e.compared, 60 * 105);  // every a > 0
  EXPECT_LT(e.maxRelativeInSeries, 1e-6);
  EXPECT_LT(e.maxRelative, 5e-5) << "at a=" << e.atAlpha << " s=" << e.atStep;
}

// The case: s = 1e-4, a = 1e-6 gives 1e-10 (to 5e-7 relative: 1 + a/2 + ...).
TEST(OpacityCorrection, SmallStepAndSmallAlphaMatchesDouble) {
  const double d = correctedOpacity(1e-6, 1e-4);
  EXPECT_NEAR(d, 1e-10, 1e-16);
  EXPECT_NEAR(d, 1.0000005e-10, 1e-18);
  const float f = correctedOpacityFloat(1e-6f, 1e-4f);
  EXPECT_LT(std::abs(double(f) - d) / d, 1e-6) << "float " << f << " vs double " << d;
  // The naive float form is wrong by far more than 10% here (it rounds 1 - a to a float whose
  // power is 1, or close): the sweep above would catch it.
  const float naive = naiveFloat(1e-6f, 1e-4f);
  EXPECT_GT(std::abs(double(naive) - d) / d, 0.1) << "naive " << naive << " vs " << d;
  std::printf("[opacity sweep] s=1e-4 a=1e-6: double %.9g, float %.9g, naive float %.9g\n", d,
              double(f), double(naive));
  // And the sweep itself sees the naive form fail in many places.
  EXPECT_GT(sweepError().naiveOff10Percent, 100);
}

TEST(OpacityCorrection, TablesAreCorrectedEntryByEntryInDouble) {
  TfLut lut;
  lut.lo = -10;
  lut.hi = 10;
  lut.rgba = {{0.1f, 0.2f, 0.3f, 0.0f}, {0.4f, 0.5f, 0.6f, 1e-6f}, {1, 1, 1, 0.5f},
              {0, 0, 0, 1.0f}};
  for (double s : {1e-4, 0.25, 1.0, 3.0}) {
    const TfLut c = lut.withCorrectedOpacity(s);
    EXPECT_EQ(c.lo, lut.lo);
    EXPECT_EQ(c.hi, lut.hi);
    ASSERT_EQ(c.rgba.size(), lut.rgba.size());
    for (std::size_t i = 0; i < lut.rgba.size(); ++i) {
      EXPECT_EQ(c.rgba[i].r, lut.rgba[i].r);
      EXPECT_EQ(c.rgba[i].g, lut.rgba[i].g);
      EXPECT_EQ(c.rgba[i].b, lut.rgba[i].b);
      EXPECT_EQ(c.rgba[i].a, float(correctedOpacity(double(lut.rgba[i].a), s))) << i << " " << s;
    }
  }
  TfLut2D t;
  t.nx = 2;
  t.ny = 2;
  t.rgba = {{1, 0, 0, 0.25f}, {0, 1, 0, 0.5f}, {0, 0, 1, 1e-6f}, {1, 1, 1, 0.0f}};
  const TfLut2D c = t.withCorrectedOpacity(1e-4);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(c.rgba[i].a, float(correctedOpacity(double(t.rgba[i].a), 1e-4))) << i;
  EXPECT_GT(c.rgba[2].a, 0.0f);  // 1e-10, not lost
}

}  // namespace
}  // namespace easel
