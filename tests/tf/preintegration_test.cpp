// Pre-integrated classification tables (tf/preintegration.h): known answers (constant TF, a box,
// a linear extinction ramp, constant extinction under a colour ramp), the table against the
// adaptive reference, the composition property, symmetry, monotonicity in the segment length,
// numerical extremes, errors and the cost of building.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "data/error.h"
#include "tf/opacity_correction.h"
#include "tf/preintegration.h"
#include "tests/tf/tf_test_util.h"

namespace easel {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

using test::errorOf;

// A table of m entries over [lo, hi] from f(value) -> rgba (rgb not premultiplied).
template <class F>
TfLut makeLut(int m, double lo, double hi, F&& f) {
  TfLut lut;
  lut.lo = lo;
  lut.hi = hi;
  lut.rgba.resize(std::size_t(m));
  for (int i = 0; i < m; ++i) lut.rgba[std::size_t(i)] = glm::vec4(f(lo + (hi - lo) * i / (m - 1)));
  return lut;
}

// Smooth opacity bump over a floor, every colour channel varying.
TfLut smoothLut(int m = 1024) {
  return makeLut(m, 0.0, 1000.0, [](double v) {
    const double a = 0.8 * std::exp(-std::pow((v - 500.0) / 150.0, 2.0)) + 0.05;
    return glm::dvec4(v / 1000.0, 0.5 + 0.5 * std::sin(v / 100.0), 1.0 - v / 1000.0, a);
  });
}

// Transparent black except a red slab [300, 400] of opacity `top` and a thin blue shell
// [600, 620] of opacity 0.5: opacity and colour jump within one table spacing.
TfLut sharpLut(double top, int m = 1024) {
  return makeLut(m, 0.0, 1000.0, [top](double v) {
    if (v >= 300.0 && v <= 400.0) return glm::dvec4(1.0, 0.2, 0.1, top);
    if (v >= 600.0 && v <= 620.0) return glm::dvec4(0.1, 0.3, 1.0, 0.5);
    return glm::dvec4(0.0);
  });
}

double valueAt(const PreIntegrationTable& t, int i) { return t.lo + (t.hi - t.lo) * i / (t.n - 1); }

glm::dvec4 entry(const PreIntegrationTable& t, int front, int back) {
  return glm::dvec4(t.rgba[std::size_t(back) * std::size_t(t.n) + std::size_t(front)]);
}

glm::dvec4 over(const glm::dvec4& front, const glm::dvec4& back) {
  return front + (1.0 - front.a) * back;
}

double maxAbs(const glm::dvec4& d) {
  return std::max({std::fabs(d.r), std::fabs(d.g), std::fabs(d.b), std::fabs(d.a)});
}

// int_0^1 s K e^{-K s} ds: the weight of a colour ramp under constant extinction K.
double rampMoment(double k) { return -std::expm1(-k) / k - std::exp(-k); }

void expectValid(const PreIntegrationTable& t, const std::string& where) {
  ASSERT_EQ(t.rgba.size(), std::size_t(t.n) * std::size_t(t.n)) << where;
  int bad = 0;
  for (std::size_t i = 0; i < t.rgba.size() && bad < 5; ++i) {
    const glm::vec4 e = t.rgba[i];
    const bool ok = std::isfinite(e.a) && e.a >= 0.0f && e.a <= 1.0f && e.r >= 0.0f &&
                    e.g >= 0.0f && e.b >= 0.0f && e.r <= e.a && e.g <= e.a && e.b <= e.a;
    if (!ok) {
      ++bad;
      ADD_FAILURE() << where << ": entry " << i << " (front " << i % std::size_t(t.n) << ", back "
                    << i / std::size_t(t.n) << ") = " << e.r << " " << e.g << " " << e.b << " "
                    << e.a;
    }
  }
}

// Max |table - reference| over entries on a stride grid plus the band |front - back| <= band,
// where segments are shortest in value and so most sensitive to sharp features.
double maxErrorVsReference(const TfLut& lut, const PreIntegrationTable& t, double unit, int stride,
                           int band) {
  double worst = 0.0;
  for (int b = 0; b < t.n; ++b) {
    for (int f = 0; f < t.n; ++f) {
      if (!((b % stride == 0 && f % stride == 0) || std::abs(f - b) <= band)) continue;
      const glm::dvec4 ref = integrateSegment(lut, valueAt(t, f), valueAt(t, b), t.segmentLength, unit);
      worst = std::max(worst, maxAbs(entry(t, f, b) - ref));
    }
  }
  return worst;
}

// ---------------------------------------------------------------------------------------------
// Known answers

TEST(PreIntegrationTable, ConstantTfIsPostClassifiedEverywhere) {
  const glm::dvec3 rgb(glm::vec3(0.8f, 0.4f, 0.2f));
  const double alpha = double(0.3f), unit = 2.0;  // as the float table holds it
  const TfLut lut = makeLut(16, -100.0, 100.0, [&](double) { return glm::dvec4(rgb, alpha); });
  for (double d : {0.01, 1.0, 7.5}) {
    const PreIntegrationTable t = buildPreIntegrationTable(lut, 33, d, unit);
    const double a = correctedOpacity(alpha, d / unit);
    for (int b = 0; b < t.n; ++b) {
      for (int f = 0; f < t.n; ++f) {
        const glm::dvec4 e = entry(t, f, b);
        ASSERT_FLOAT_EQ(float(e.a), float(a)) << "d " << d << " front " << f << " back " << b;
        ASSERT_FLOAT_EQ(float(e.r), float(rgb.r * a)) << "d " << d << " front " << f << " back " << b;
        ASSERT_FLOAT_EQ(float(e.g), float(rgb.g * a));
        ASSERT_FLOAT_EQ(float(e.b), float(rgb.b * a));
      }
    }
    const glm::dvec4 ref = integrateSegment(lut, -100.0, 100.0, d, unit);
    EXPECT_NEAR(ref.a, a, 1e-13);
    EXPECT_NEAR(ref.r, rgb.r * a, 1e-13);
  }
}

TEST(PreIntegrationTable, EqualEndsArePostClassified) {
  const TfLut lut = smoothLut();
  for (double d : {1e-4, 0.5, 3.0, 100.0}) {
    const PreIntegrationTable t = buildPreIntegrationTable(lut, 256, d, 1.5);
    for (int i = 0; i < t.n; ++i) {
      const glm::dvec4 s = lut.sample(valueAt(t, i));
      const double a = correctedOpacity(s.a, d / 1.5);
      const glm::dvec4 e = entry(t, i, i);
      ASSERT_FLOAT_EQ(float(e.a), float(a)) << "d " << d << " value " << valueAt(t, i);
      ASSERT_NEAR(e.r, s.r * a, 2e-7 * std::max(1.0, a)) << "d " << d << " value " << valueAt(t, i);
      ASSERT_NEAR(e.g, s.g * a, 2e-7);
      ASSERT_NEAR(e.b, s.b * a, 2e-7);
    }
  }
}

// Transparent except a box [100, 200] on [0, 300]: a segment from 0 to 300 spends a third of its
// length inside, so an ideal box gives 1 - (1-alpha)^(d/3/unit). The table is linear between its
// entries 1 HU apart, so each edge adds a ramp [99, 100] and [200, 201] whose alpha rises linearly
// from 0: mean extinction over a ramp = mean of -ln(1 - alpha s), s in [0, 1] =
// 1 + (1-alpha) ln(1-alpha) / alpha, over 1/300 of the segment each.
TEST(PreIntegrationTable, BoxMatchesAnalyticOpacity) {
  const double alpha = double(0.6f), unit = 1.5;  // as the float table holds it
  const glm::dvec3 rgb(glm::vec3(0.9f, 0.6f, 0.3f));
  const TfLut lut = makeLut(301, 0.0, 300.0, [&](double v) {
    return glm::dvec4(rgb, v >= 99.5 && v <= 200.5 ? alpha : 0.0);
  });
  const double boxTau = -std::log1p(-alpha);
  const double rampTau = 1.0 + (1.0 - alpha) * std::log1p(-alpha) / alpha;
  for (double d : {1.0, 3.0, 30.0}) {
    const double depth = d / unit * (boxTau / 3.0 + 2.0 * rampTau / 300.0);
    const double want = -std::expm1(-depth);
    const PreIntegrationTable t = buildPreIntegrationTable(lut, 64, d, unit);
    for (const auto& [f, b] : {std::pair{0, t.n - 1}, std::pair{t.n - 1, 0}}) {
      const glm::dvec4 e = entry(t, f, b);
      EXPECT_NEAR(e.a, want, 1e-6) << "d " << d << " front " << f;
      // Colour is constant, so premultiplied colour is that colour times the opacity.
      EXPECT_NEAR(e.g, rgb.g * want, 1e-6) << "d " << d << " front " << f;
      const glm::dvec4 ref = integrateSegment(lut, valueAt(t, f), valueAt(t, b), d, unit);
      EXPECT_NEAR(ref.a, want, 1e-12) << "d " << d << " front " << f;
      EXPECT_NEAR(ref.g, rgb.g * want, 1e-12) << "d " << d << " front " << f;
    }
    // The ideal box, within the ramps' share of the optical depth.
    EXPECT_NEAR(entry(t, 0, t.n - 1).a, 1.0 - std::pow(1.0 - alpha, d / 3.0 / unit),
                2.0 * d / unit * rampTau / 300.0);
  }
}

// Extinction linear in value: along a segment it is linear in t, so the optical depth is the
// length times the mean of the end extinctions. The table approximates tau = tau0 + g v by
// alpha linear between 4097 entries, within 2.2e-8/mm of tau.
TEST(PreIntegrationTable, LinearExtinctionRampMatchesClosedForm) {
  const double tau0 = 0.1, slope = 1.0, unit = 1.0;  // per mm, per mm per unit value
  const glm::dvec3 rgb(0.2, 0.7, 0.5);
  const TfLut lut = makeLut(4097, 0.0, 1.0, [&](double v) {
    return glm::dvec4(rgb, -std::expm1(-(tau0 + slope * v) * unit));
  });
  for (double d : {0.25, 1.0, 5.0}) {
    const PreIntegrationTable t = buildPreIntegrationTable(lut, 33, d, unit);
    for (int b = 0; b < t.n; b += 4) {
      for (int f = 0; f < t.n; f += 4) {
        const double vf = valueAt(t, f), vb = valueAt(t, b);
        const double want = -std::expm1(-d * (tau0 + slope * 0.5 * (vf + vb)));
        EXPECT_NEAR(entry(t, f, b).a, want, 1e-6) << "d " << d << " " << vf << " -> " << vb;
        EXPECT_NEAR(entry(t, f, b).r, rgb.r * want, 1e-6);
        EXPECT_NEAR(integrateSegment(lut, vf, vb, d, unit).a, want, 2e-7) << vf << " -> " << vb;
      }
    }
  }
}

// Constant extinction K over the segment and colour linear from c_front to c_back:
// C = c_front (1 - e^-K) + (c_back - c_front) int_0^1 s K e^{-K s} ds. Exact in the table (its
// sub-pieces have constant extinction), and front-to-back order shows: the front colour wins.
TEST(PreIntegrationTable, ColourRampUnderConstantExtinctionMatchesClosedForm) {
  const double alpha = 0.4, unit = 1.0;
  TfLut lut;
  lut.lo = 0.0;
  lut.hi = 1.0;
  lut.rgba = {glm::vec4(1.0f, 0.0f, 0.0f, float(alpha)), glm::vec4(0.0f, 0.0f, 1.0f, float(alpha))};
  const auto colourAt = [](double v) { return glm::dvec3(1.0 - v, 0.0, v); };
  for (double d : {0.1, 2.0, 20.0}) {
    const double k = -std::log1p(-double(float(alpha))) * d / unit;
    const double a = -std::expm1(-k);
    const PreIntegrationTable t = buildPreIntegrationTable(lut, 17, d, unit);
    for (const auto& [f, b] : {std::pair{0, 16}, std::pair{16, 0}, std::pair{3, 11}, std::pair{12, 5}}) {
      const glm::dvec3 cf = colourAt(valueAt(t, f)), cb = colourAt(valueAt(t, b));
      const glm::dvec3 want = cf * a + (cb - cf) * rampMoment(k);
      const glm::dvec4 e = entry(t, f, b);
      EXPECT_NEAR(e.a, a, 1e-6) << "d " << d << " front " << f << " back " << b;
      EXPECT_NEAR(e.r, want.r, 1e-6) << "d " << d << " front " << f << " back " << b;
      EXPECT_NEAR(e.b, want.b, 1e-6) << "d " << d << " front " << f << " back " << b;
      const glm::dvec4 ref = integrateSegment(lut, valueAt(t, f), valueAt(t, b), d, unit);
      EXPECT_NEAR(ref.r, want.r, 1e-12);
      EXPECT_NEAR(ref.b, want.b, 1e-12);
    }
    // Red in front: red dominates, and more so the thicker the segment.
    EXPECT_GT(entry(t, 0, 16).r, entry(t, 0, 16).b);
    EXPECT_GT(entry(t, 16, 0).b, entry(t, 16, 0).r);
  }
}

// ---------------------------------------------------------------------------------------------
// Properties

TEST(PreIntegrationTable, OpacityIsSymmetricColourIsNot) {
  const TfLut lut = smoothLut();
  const PreIntegrationTable t = buildPreIntegrationTable(lut, 128, 4.0, 1.0);
  double colourAsymmetry = 0.0;
  for (int b = 0; b < t.n; ++b) {
    for (int f = 0; f < b; ++f) {
      ASSERT_EQ(entry(t, f, b).a, entry(t, b, f).a) << "front " << f << " back " << b;
      colourAsymmetry = std::max(colourAsymmetry, std::fabs(entry(t, f, b).r - entry(t, b, f).r));
    }
  }
  EXPECT_GT(colourAsymmetry, 0.05);
  const glm::dvec4 up = integrateSegment(lut, 100.0, 700.0, 4.0, 1.0);
  const glm::dvec4 down = integrateSegment(lut, 700.0, 100.0, 4.0, 1.0);
  EXPECT_NEAR(up.a, down.a, 1e-12);
  EXPECT_GT(std::fabs(up.r - down.r), 0.05);
}

// Measured over whole n = 256 tables from a 1024-entry lut, d from 1 to 100 mm: smooth <= 4e-6,
// sharp <= 1.6e-5 (colour; opacity is exact up to float storage, 3e-8). The tolerances leave
// room for sampling only a subset here (the reference is slow).
TEST(PreIntegrationTable, MatchesAdaptiveReference) {
  struct Case {
    const char* name;
    TfLut lut;
    double tolerance;
  };
  const Case cases[] = {{"smooth", smoothLut(), 2e-5}, {"sharp", sharpLut(0.9), 5e-5},
                        {"sharp-opaque", sharpLut(1.0), 5e-5}};
  for (const Case& c : cases) {
    for (double d : {0.5, 10.0, 100.0}) {
      const PreIntegrationTable t = buildPreIntegrationTable(c.lut, 256, d, 1.0);
      const double err = maxErrorVsReference(c.lut, t, 1.0, 15, 2);
      std::printf("[ preint  ] %s TF, n=256, d=%g mm: max |table - reference| = %.3g\n", c.name, d, err);
      EXPECT_LT(err, c.tolerance) << c.name << " d " << d;
    }
  }
}

// A segment of length d is N segments of length d/N over the same linear values composited
// front to back: the property that makes pre-integration exact for piecewise-linear values.
TEST(PreIntegrationTable, SubSegmentsCompositeToTheWholeSegment) {
  const double unit = 1.0;
  for (const TfLut& lut : {smoothLut(), sharpLut(0.9)}) {
    const double d = 8.0;
    // Reference: exact to its quadrature tolerance.
    for (const auto& [vf, vb] : {std::pair{150.0, 850.0}, std::pair{640.0, 280.0}}) {
      const glm::dvec4 whole = integrateSegment(lut, vf, vb, d, unit);
      for (int parts : {2, 5, 16}) {
        glm::dvec4 acc(0.0);
        for (int i = 0; i < parts; ++i) {
          acc = over(acc, integrateSegment(lut, vf + (vb - vf) * i / parts,
                                           vf + (vb - vf) * (i + 1) / parts, d / parts, unit));
        }
        EXPECT_LT(maxAbs(acc - whole), 1e-10) << vf << " -> " << vb << " in " << parts;
      }
    }
    // Table: entries 48 apart composited from the table for d/4 against the one for d.
    const PreIntegrationTable whole = buildPreIntegrationTable(lut, 257, d, unit);
    const PreIntegrationTable quarter = buildPreIntegrationTable(lut, 257, d / 4.0, unit);
    for (const auto& [f, b] : {std::pair{32, 224}, std::pair{240, 48}, std::pair{60, 108}}) {
      glm::dvec4 acc(0.0);
      const int step = (b - f) / 4;
      for (int i = 0; i < 4; ++i) acc = over(acc, entry(quarter, f + i * step, f + (i + 1) * step));
      EXPECT_LT(maxAbs(acc - entry(whole, f, b)), 2e-4) << "front " << f << " back " << b;
    }
  }
}

TEST(PreIntegrationTable, LongerSegmentsAreNotLessOpaque) {
  for (const TfLut& lut : {smoothLut(), sharpLut(1.0)}) {
    std::vector<PreIntegrationTable> tables;
    for (double d : {1e-3, 0.1, 0.5, 1.0, 4.0, 20.0, 100.0})
      tables.push_back(buildPreIntegrationTable(lut, 96, d, 1.0));
    for (std::size_t k = 1; k < tables.size(); ++k) {
      for (std::size_t i = 0; i < tables[k].rgba.size(); ++i) {
        ASSERT_GE(tables[k].rgba[i].a, tables[k - 1].rgba[i].a)
            << "d " << tables[k].segmentLength << " entry " << i;
      }
    }
  }
}

TEST(PreIntegrationTable, SampleIsBilinearInFrontAndBack) {
  const TfLut lut = smoothLut(256);
  const PreIntegrationTable t = buildPreIntegrationTable(lut, 64, 2.0, 1.0);
  // Orientation: [back * n + front].
  EXPECT_LT(maxAbs(t.sample(valueAt(t, 10), valueAt(t, 40)) - entry(t, 10, 40)), 1e-9);
  EXPECT_GT(maxAbs(entry(t, 10, 40) - entry(t, 40, 10)), 1e-3);
  const double h = (t.hi - t.lo) / (t.n - 1);
  const glm::dvec4 mid = t.sample(valueAt(t, 10) + 0.5 * h, valueAt(t, 40) + 0.25 * h);
  const glm::dvec4 want = 0.75 * (0.5 * entry(t, 10, 40) + 0.5 * entry(t, 11, 40)) +
                          0.25 * (0.5 * entry(t, 10, 41) + 0.5 * entry(t, 11, 41));
  EXPECT_LT(maxAbs(mid - want), 1e-12);
  // Clamped outside the range.
  EXPECT_EQ(maxAbs(t.sample(t.lo - 50.0, t.hi + 50.0) - entry(t, 0, t.n - 1)), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Numerical extremes

TEST(PreIntegrationTable, ExtremesStayFiniteAndBounded) {
  std::vector<std::pair<std::string, TfLut>> luts = {
      {"tiny", makeLut(512, 0.0, 1.0, [](double v) { return glm::dvec4(1.0, v, 0.5, 1e-7); })},
      {"tiny-box", makeLut(512, 0.0, 1.0, [](double v) {
         return v > 0.4 && v < 0.6 ? glm::dvec4(0.3, 1.0, v, 1e-7) : glm::dvec4(0.0);
       })},
      {"opaque", makeLut(512, 0.0, 1.0, [](double v) { return glm::dvec4(v, 1.0 - v, 1.0, 1.0); })},
      {"opaque-box", sharpLut(1.0, 512)},
      {"zigzag", makeLut(512, 0.0, 1.0, [](double v) {
         const bool odd = int(v * 511.0 + 0.5) % 2 == 1;
         return odd ? glm::dvec4(1.0, 0.0, 0.0, 1.0) : glm::dvec4(0.0, 0.0, 1.0, 0.0);
       })},
      {"smooth", smoothLut()},
  };
  for (const auto& [name, lut] : luts) {
    for (double d : {1e-4, 1e-2, 1.0, 100.0}) {
      for (int n : {2, 3, 64}) {
        expectValid(buildPreIntegrationTable(lut, n, d, 1.0),
                    name + " d " + std::to_string(d) + " n " + std::to_string(n));
      }
    }
  }
  // Tiny opacity keeps its relative precision even for the shortest segments.
  const PreIntegrationTable tiny = buildPreIntegrationTable(luts[0].second, 16, 1e-4, 1.0);
  const double want = correctedOpacity(double(float(1e-7)), 1e-4);
  for (int f : {0, 5, 15}) EXPECT_NEAR(entry(tiny, f, 15 - f).a / want, 1.0, 1e-5);
  // Opaque stays opaque for any length, as post-classification makes it.
  const PreIntegrationTable opaque = buildPreIntegrationTable(luts[2].second, 16, 1e-4, 1.0);
  for (const glm::vec4& e : opaque.rgba) EXPECT_EQ(e.a, 1.0f);
  // Entering an opaque slab (alpha = 1 in [300, 400]) from its inside is opaque at any length,
  // and takes the slab's colour; the reference agrees.
  const TfLut& slab = luts[3].second;
  const PreIntegrationTable s = buildPreIntegrationTable(slab, 101, 1e-4, 1.0);
  for (const auto& [f, b] : {std::pair{35, 35}, std::pair{35, 36}, std::pair{35, 90}, std::pair{35, 0}}) {
    EXPECT_EQ(entry(s, f, b).a, 1.0) << "front " << f << " back " << b;
    EXPECT_NEAR(entry(s, f, b).r, 1.0, 1e-6) << "front " << f << " back " << b;
    const glm::dvec4 ref = integrateSegment(slab, valueAt(s, f), valueAt(s, b), 1e-4, 1.0);
    EXPECT_EQ(ref.a, 1.0);
    EXPECT_NEAR(ref.r, 1.0, 1e-9);
  }
  for (double d : {1e-4, 100.0}) {
    const glm::dvec4 r = integrateSegment(slab, 250.0, 450.0, d, 1.0);
    EXPECT_TRUE(r.a >= 0.0 && r.a <= 1.0 && r.r <= r.a && r.r >= 0.0) << d;
  }
}

TEST(PreIntegrationTable, RejectsBadArguments) {
  const TfLut lut = smoothLut(64);
  std::string m = errorOf([&] { buildPreIntegrationTable(lut, 4097, 1.0, 1.0); });
  EXPECT_HAS(m, "4097");
  EXPECT_HAS(m, "4096");
  EXPECT_HAS(m, "n*n*16 bytes");
  EXPECT_THROW(buildPreIntegrationTable(lut, 100000, 1.0, 1.0), LimitError);
  EXPECT_HAS(errorOf([&] { buildPreIntegrationTable(lut, 1, 1.0, 1.0); }), "at least 2");
  for (double d : {0.0, -1.0, std::nan(""), double(INFINITY)}) {
    EXPECT_HAS(errorOf([&] { buildPreIntegrationTable(lut, 16, d, 1.0); }), "segment length");
    EXPECT_HAS(errorOf([&] { integrateSegment(lut, 0.0, 1.0, d, 1.0); }), "segment length");
  }
  EXPECT_HAS(errorOf([&] { buildPreIntegrationTable(lut, 16, 1.0, 0.0); }), "unit distance");
  TfLut one = lut;
  one.rgba.resize(1);
  EXPECT_HAS(errorOf([&] { buildPreIntegrationTable(one, 16, 1.0, 1.0); }), "at least 2 entries");
  TfLut empty = lut;
  empty.hi = empty.lo;
  EXPECT_HAS(errorOf([&] { buildPreIntegrationTable(empty, 16, 1.0, 1.0); }), "range");
}

// ---------------------------------------------------------------------------------------------
// Cost: rebuilt whenever the TF or the step changes, while the user drags a widget.

TEST(PreIntegrationTable, BuildTime) {
  const TfLut lut = smoothLut(1024);
  for (int n : {256, 1024}) {
    double best = 1e30;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      const PreIntegrationTable t = buildPreIntegrationTable(lut, n, 1.0, 1.0);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      best = std::min(best, ms);
      ASSERT_EQ(t.rgba.size(), std::size_t(n) * std::size_t(n));
    }
    std::printf("[ preint  ] build n=%d from a 1024-entry TF table: %.1f ms (best of 3)\n", n, best);
    EXPECT_LT(best, 5000.0);
  }
}

}  // namespace
}  // namespace easel
