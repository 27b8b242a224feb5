#include "data/json/json_locator.h"

#include <string>

#include <gtest/gtest.h>

namespace easel {
namespace {

TEST(JsonLocator, LinesOfNestedValues) {
  const std::string text =
      "{\n"                          // 1
      "  \"a\": 1,\n"                // 2
      "  \"b\": {\n"                 // 3
      "    \"c\": [10,\n"            // 4
      "      20,\n"                  // 5
      "      {\"d\": \"x,]}\"}],\n"  // 6: punctuation inside a string
      "    \"e\": null\n"            // 7
      "  },\n"                       // 8
      "  \"f\":\n"                   // 9
      "    true\n"                   // 10: a value on the line after its key
      "}\n";
  const JsonLocator loc(text);
  EXPECT_EQ(loc.line(""), 1);
  EXPECT_EQ(loc.line("/a"), 2);
  EXPECT_EQ(loc.line("/b"), 3);
  EXPECT_EQ(loc.line("/b/c"), 4);
  EXPECT_EQ(loc.line("/b/c/0"), 4);
  EXPECT_EQ(loc.line("/b/c/1"), 5);
  EXPECT_EQ(loc.line("/b/c/2/d"), 6);
  EXPECT_EQ(loc.line("/b/e"), 7);
  EXPECT_EQ(loc.line("/f"), 10);
  EXPECT_TRUE(loc.duplicateKeys().empty());
  EXPECT_EQ(loc.tooDeepLine(), 0);
}

TEST(JsonLocator, UnknownPointersFallBackToTheNearestAncestor) {
  const JsonLocator loc("{\n\"a\":\n{\n\"b\": 1}}");
  EXPECT_EQ(loc.line("/a/zzz"), 3);
  EXPECT_EQ(loc.line("/a/b/0/1"), 4);
  EXPECT_EQ(loc.line("/nothing"), 1);
}

TEST(JsonLocator, KeysAreDecodedAndEscapedAsRfc6901Pointers) {
  const std::string text =
      "{\"a/b\": 1,\n \"m~n\": 2,\n \"\\u00e9\\\"q\": 3,\n \"\\ud83d\\ude00\": 4}";
  const JsonLocator loc(text);
  EXPECT_EQ(loc.line("/a~1b"), 1);
  EXPECT_EQ(loc.line("/m~0n"), 2);
  EXPECT_EQ(loc.line("/\xC3\xA9\"q"), 3);
  EXPECT_EQ(loc.line("/\xF0\x9F\x98\x80"), 4);  // U+1F600 from a surrogate pair
  EXPECT_EQ(JsonLocator::child("/x", "a/b~"), "/x/a~1b~0");
  EXPECT_EQ(JsonLocator::child("", 3), "/3");
}

TEST(JsonLocator, ReportsDuplicateKeysWithTheirLine) {
  const JsonLocator loc("{\"a\": 1,\n \"b\": {\"c\": 1,\n\n \"c\": 2}, \"a\": 3}");
  ASSERT_EQ(loc.duplicateKeys().size(), 2u);
  EXPECT_EQ(loc.duplicateKeys()[0].pointer, "/b/c");
  EXPECT_EQ(loc.duplicateKeys()[0].line, 4);
  EXPECT_EQ(loc.duplicateKeys()[1].pointer, "/a");
  EXPECT_EQ(loc.duplicateKeys()[1].line, 4);
}

TEST(JsonLocator, SkipsAByteOrderMark) {
  const JsonLocator loc("\xEF\xBB\xBF{\n\"a\": 1}");
  EXPECT_EQ(loc.line("/a"), 2);
}

TEST(JsonLocator, StopsDescendingBelowTheDepthLimitButKeepsCounting) {
  std::string deep = "{\"x\": ";
  for (int i = 0; i < 200; ++i) deep += "[";
  deep += "\n\"s]\"";
  for (int i = 0; i < 200; ++i) deep += "]";
  deep += ",\n\"after\": [1,\n 2]}";
  const JsonLocator loc(deep);
  EXPECT_EQ(loc.tooDeepLine(), 1);
  EXPECT_EQ(loc.line("/after"), 3);
  EXPECT_EQ(loc.line("/after/1"), 4);
}

}  // namespace
}  // namespace easel
