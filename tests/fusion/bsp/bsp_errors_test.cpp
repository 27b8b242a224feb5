// Refusals: each names the offending box and what is wrong with it.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "data/error.h"
#include "fusion/bsp/bsp_tree.h"
#include "tests/fusion/bsp/bsp_test_util.h"

namespace easel::fusion {
namespace {

using testing::aabb;

// The message of the easel::Error that building throws (fails the test if none is thrown).
std::string buildError(const std::vector<OrientedBox>& boxes) {
  try {
    BspTree::build(boxes);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no easel::Error thrown";
  return {};
}

std::vector<OrientedBox> fine(int n) {
  std::vector<OrientedBox> v;
  for (int i = 0; i < n; ++i) v.push_back(aabb({double(i), 0, 0}, {i + 2.0, 1, 1}));
  return v;
}

TEST(BspErrors, ThirtyThreeBoxesAreRefusedNamingTheFirstOneTooMany) {
  const std::string msg = buildError(fine(33));
  EXPECT_NE(msg.find("33 boxes"), std::string::npos) << msg;
  EXPECT_NE(msg.find("box 32"), std::string::npos) << msg;
  EXPECT_NO_THROW(BspTree::build(fine(32)));
}

TEST(BspErrors, NonFiniteMatrixNamesTheBox) {
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    auto boxes = fine(4);
    boxes[2].indexToWorld[1][2] = bad;
    const std::string msg = buildError(boxes);
    EXPECT_NE(msg.find("box 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
  }
}

TEST(BspErrors, SingularMatrixNamesTheBox) {
  auto boxes = fine(3);
  boxes[1].indexToWorld[2] = boxes[1].indexToWorld[0] + boxes[1].indexToWorld[1];  // dependent axes
  std::string msg = buildError(boxes);
  EXPECT_NE(msg.find("box 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("singular"), std::string::npos) << msg;
  boxes = fine(3);
  boxes[0].indexToWorld[1] = glm::dvec4(0.0);  // a zero axis
  msg = buildError(boxes);
  EXPECT_NE(msg.find("box 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("singular"), std::string::npos) << msg;
}

TEST(BspErrors, ProjectiveMatrixNamesTheBox) {
  auto boxes = fine(2);
  boxes[1].indexToWorld[0][3] = 0.1;
  const std::string msg = buildError(boxes);
  EXPECT_NE(msg.find("box 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("affine"), std::string::npos) << msg;
}

TEST(BspErrors, EmptyIndexRangeNamesTheBoxAndAxis) {
  auto boxes = fine(5);
  boxes[3].hi.y = boxes[3].lo.y;  // lo == hi
  std::string msg = buildError(boxes);
  EXPECT_NE(msg.find("box 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lo >= hi on axis y"), std::string::npos) << msg;
  boxes = fine(5);
  std::swap(boxes[4].lo.z, boxes[4].hi.z);  // lo > hi
  msg = buildError(boxes);
  EXPECT_NE(msg.find("box 4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("axis z"), std::string::npos) << msg;
  boxes = fine(2);
  boxes[0].lo.x = std::nan("");
  msg = buildError(boxes);
  EXPECT_NE(msg.find("box 0"), std::string::npos) << msg;
}

TEST(BspErrors, NoBoxesGiveAnEmptyTree) {
  const BspTree t = BspTree::build({});
  EXPECT_TRUE(t.regions().empty());
  EXPECT_EQ(t.stats().nodes, 0);
  EXPECT_EQ(t.containing({0, 0, 0}), 0u);
  EXPECT_TRUE(t.frontToBack({0, 0, 0}).empty());
  EXPECT_TRUE(t.frontToBackOrthographic({0, 0, 1}).empty());
}

}  // namespace
}  // namespace easel::fusion
