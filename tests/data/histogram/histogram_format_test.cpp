// The text bars of `easel info`.
#include "data/histogram_format.h"

#include <sstream>

#include <gtest/gtest.h>

namespace easel {
namespace {

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::size_t bar(const std::string& line) {
  const auto from = line.find('#');
  return from == std::string::npos ? 0 : line.size() - from;
}

TEST(HistogramFormat, OneLinePerBinWithLogOrLinearBars) {
  Histogram h;
  h.bins = {-0.5, 1.0, 3};
  h.counts = {0, 10, 1000};
  const auto log = lines(formatHistogram(h, HistogramScale::Log, 40));
  const auto lin = lines(formatHistogram(h, HistogramScale::Linear, 40));
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(bar(log[0]), 0u);
  EXPECT_EQ(bar(log[1]), std::size_t(40 * std::log1p(10.0) / std::log1p(1000.0)));
  EXPECT_EQ(bar(log[2]), 40u);
  EXPECT_EQ(bar(lin[1]), 1u);  // 0.4 characters, shown as one: the bin is not empty
  EXPECT_EQ(bar(lin[2]), 40u);
  EXPECT_NE(log[2].find("1.5 ..         2.5"), std::string::npos) << log[2];
  EXPECT_NE(log[2].find(" 1000 "), std::string::npos) << log[2];
}

TEST(HistogramFormat, NonFiniteVoxelsGetALineOfTheirOwn) {
  Histogram h;
  h.counts = {5};
  h.nonFinite = 3;
  const auto l = lines(formatHistogram(h));
  ASSERT_EQ(l.size(), 2u);
  EXPECT_NE(l[1].find("non-finite"), std::string::npos);
  EXPECT_NE(l[1].find("3"), std::string::npos);
}

}  // namespace
}  // namespace easel
