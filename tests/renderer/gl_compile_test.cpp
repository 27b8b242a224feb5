// Compiling compute programs: driver errors come back as file(line) of the .glsl sources.
#include <string>

#include "data/error.h"
#include "tests/renderer/gl_test_support.h"

namespace easel::shader {
namespace {

TEST(GlCompile, CompileErrorIsMappedToTheIncludedFile) {
  const auto ctx = gl::createHeadlessContext();
  try {
    buildCompute("test/broken.comp.glsl", {{"UNUSED", "1"}});
    FAIL() << "test/broken.comp.glsl compiled";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("compute program 'test/broken.comp.glsl' failed to compile"),
              std::string::npos) << msg;
    EXPECT_NE(msg.find("test/broken_lib.glsl(5)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("undeclaredThing"), std::string::npos) << msg;
  }
}

TEST(GlCompile, ErrorInTheEntryFileAfterAnInclude) {
  const auto ctx = gl::createHeadlessContext();
  const AssembledSource src = assemble(
      "entry.glsl", {{"A", "1"}, {"B", "2"}},
      [](const std::string& name) -> std::optional<std::string> {
        if (name == "entry.glsl") {
          return "#version 450\n#include \"lib.glsl\"\nlayout(local_size_x = 1) in;\n"
                 "void main() { float f = helper() + missing; }\n";
        }
        if (name == "lib.glsl") return "// lib\nfloat helper() { return 1.0; }\n";
        return std::nullopt;
      });
  try {
    compileCompute(src, "inline test");
    FAIL() << "compiled";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'inline test'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("entry.glsl(4)"), std::string::npos) << msg;
  }
}

TEST(GlCompile, DefinesReachTheShader) {
  const auto ctx = gl::createHeadlessContext();
  // Without WIDTH/PATTERN_SALT the pattern shader cannot compile.
  EXPECT_THROW(buildCompute("test/pattern.comp.glsl"), Error);
  EXPECT_EQ(gl::test::runPatternAndCountMismatches(), 0);
}

}  // namespace
}  // namespace easel::shader
