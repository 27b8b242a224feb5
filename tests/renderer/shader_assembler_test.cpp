// The pure GLSL assembler: no GL context involved.
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "data/error.h"
#include "renderer/shader/assembler.h"
#include "tests/support/data_root.h"

namespace easel::shader {
namespace {

FileLoader mapLoader(std::map<std::string, std::string> files) {
  return [files = std::move(files)](const std::string& name) -> std::optional<std::string> {
    auto it = files.find(name);
    if (it == files.end()) return std::nullopt;
    return it->second;
  };
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct Reported {
  int source = 0;
  int line = 0;
};

// What a GLSL compiler following `#line <n> <source>` (GLSL >= 3.30: the next line is n) reports
// for the unique line containing `marker`.
Reported report(const AssembledSource& src, const std::string& marker) {
  int file = 0, line = 1, found = 0;
  Reported at;
  for (const std::string& l : lines(src.text)) {
    int n = 0, s = 0;
    if (std::sscanf(l.c_str(), "#line %d %d", &n, &s) == 2) {
      line = n;
      file = s;
      continue;
    }
    if (l.find(marker) != std::string::npos) {
      ++found;
      at = {file, line};
    }
    ++line;
  }
  EXPECT_EQ(found, 1) << "marker " << marker << " in\n" << src.text;
  return at;
}

// Where the assembler says that line came from; also checks that Mesa's habit of reporting
// source string 0 maps to the same place.
SourceLocation locate(const AssembledSource& src, const std::string& marker) {
  const Reported r = report(src, marker);
  const auto honest = sourceLocation(src, r.source, r.line);
  const auto mesa = sourceLocation(src, 0, r.line);
  EXPECT_TRUE(honest && mesa);
  if (!honest || !mesa) return {};
  EXPECT_EQ(honest->file, mesa->file);
  EXPECT_EQ(honest->line, mesa->line);
  return *honest;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected easel::Error";
  return {};
}

TEST(ShaderAssembler, VersionStaysFirstAndDefinesFollowSorted) {
  const auto src = assemble("main.glsl", {{"ZETA", "2"}, {"ALPHA", ""}, {"MID", "1.5"}},
                            mapLoader({{"main.glsl", "#version 450\nvoid main() {} // BODY\n"}}));
  const auto l = lines(src.text);
  ASSERT_GE(l.size(), 5u);
  EXPECT_EQ(l[0], "#version 450");
  EXPECT_EQ(l[1], "#define ALPHA");
  EXPECT_EQ(l[2], "#define MID 1.5");
  EXPECT_EQ(l[3], "#define ZETA 2");
  EXPECT_EQ(l[4], "#line 2 0");
  EXPECT_EQ(src.files, std::vector<std::string>{"main.glsl"});
  const SourceLocation body = locate(src, "BODY");
  EXPECT_EQ(body.file, "main.glsl");
  EXPECT_EQ(body.line, 2);
}

TEST(ShaderAssembler, NestedIncludesMapBackToFileAndLine) {
  const auto src = assemble(
      "main.glsl", {{"N", "3"}},
      mapLoader({{"main.glsl", "#version 450\n#include \"lib/a.glsl\"\n\nfloat m; // MAIN4\n"},
                 {"lib/a.glsl", "// a\n#include \"lib/b.glsl\"\nfloat a; // A3\n"},
                 {"lib/b.glsl", "// b\nfloat b; // B2\n"}}));
  EXPECT_EQ(src.files, (std::vector<std::string>{"main.glsl", "lib/a.glsl", "lib/b.glsl"}));
  const SourceLocation b = locate(src, "B2"), a = locate(src, "A3"), m = locate(src, "MAIN4");
  EXPECT_EQ(b.file, "lib/b.glsl");
  EXPECT_EQ(b.line, 2);
  EXPECT_EQ(a.file, "lib/a.glsl");
  EXPECT_EQ(a.line, 3);
  EXPECT_EQ(m.file, "main.glsl");
  EXPECT_EQ(m.line, 4);
  EXPECT_EQ(src.text.find("#include"), std::string::npos);
}

TEST(ShaderAssembler, IncludesResolveFromTheShaderRootNotTheIncludingFile) {
  // lib/a.glsl includes "common.glsl": the root's, not lib/common.glsl.
  const auto src = assemble("main.glsl", {},
                            mapLoader({{"main.glsl", "#version 450\n#include \"lib/a.glsl\"\n"},
                                       {"lib/a.glsl", "#include \"common.glsl\"\n"},
                                       {"common.glsl", "// ROOT_COMMON\n"},
                                       {"lib/common.glsl", "// LIB_COMMON\n"}}));
  EXPECT_NE(src.text.find("ROOT_COMMON"), std::string::npos);
  EXPECT_EQ(src.text.find("LIB_COMMON"), std::string::npos);
}

TEST(ShaderAssembler, EachFileIsIncludedOncePerProgram) {
  const auto src = assemble(
      "main.glsl", {},
      mapLoader({{"main.glsl",
                  "#version 450\n#include \"a.glsl\"\n#include \"b.glsl\"\n// AFTER_B\n"},
                 {"a.glsl", "#include \"common.glsl\"\n// IN_A\n"},
                 {"b.glsl", "#include \"./common.glsl\"\n// IN_B2\n"},
                 {"common.glsl", "// COMMON_ONCE\n"}}));
  EXPECT_EQ(src.files, (std::vector<std::string>{"main.glsl", "a.glsl", "common.glsl", "b.glsl"}));
  locate(src, "COMMON_ONCE");  // expects exactly one occurrence
  EXPECT_EQ(locate(src, "IN_B2").line, 2);
  EXPECT_EQ(locate(src, "IN_B2").file, "b.glsl");
  EXPECT_EQ(locate(src, "AFTER_B").line, 4);
}

TEST(ShaderAssembler, MissingIncludeNamesTheIncludingFileAndLine) {
  const std::string msg = errorOf([] {
    assemble("raycast.glsl", {},
             mapLoader({{"raycast.glsl", "#version 450\n\n\n\n\n\n\n\n\n\n\n#include \"foo.glsl\"\n"}}));
  });
  EXPECT_NE(msg.find("raycast.glsl(12): cannot find include 'foo.glsl'"), std::string::npos)
      << msg;
}

TEST(ShaderAssembler, MissingIncludeInsideAnIncludedFile) {
  const std::string msg = errorOf([] {
    assemble("main.glsl", {},
             mapLoader({{"main.glsl", "#version 450\n#include \"a.glsl\"\n"},
                        {"a.glsl", "// a\n// a\n#include \"gone.glsl\"\n"}}));
  });
  EXPECT_NE(msg.find("a.glsl(3): cannot find include 'gone.glsl'"), std::string::npos) << msg;
}

TEST(ShaderAssembler, IncludeCycleIsAnError) {
  const std::string msg = errorOf([] {
    assemble("main.glsl", {},
             mapLoader({{"main.glsl", "#version 450\n#include \"a.glsl\"\n"},
                        {"a.glsl", "#include \"b.glsl\"\n"},
                        {"b.glsl", "// b\n#include \"a.glsl\"\n"}}));
  });
  EXPECT_NE(msg.find("b.glsl(2): include cycle"), std::string::npos) << msg;
  EXPECT_NE(msg.find("a.glsl -> b.glsl -> a.glsl"), std::string::npos) << msg;
}

TEST(ShaderAssembler, SelfIncludeIsACycle) {
  const std::string msg = errorOf([] {
    assemble("main.glsl", {}, mapLoader({{"main.glsl", "#version 450\n#include \"main.glsl\"\n"}}));
  });
  EXPECT_NE(msg.find("include cycle main.glsl -> main.glsl"), std::string::npos) << msg;
}

TEST(ShaderAssembler, RejectsBadInput) {
  EXPECT_NE(errorOf([] { assemble("none.glsl", {}, mapLoader({})); })
                .find("cannot find shader 'none.glsl'"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              assemble("main.glsl", {}, mapLoader({{"main.glsl", "// no version\n#version 450\n"}}));
            }).find("main.glsl(1): the entry shader must start with a #version line"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              assemble("main.glsl", {},
                       mapLoader({{"main.glsl", "#version 450\n#include \"a.glsl\"\n"},
                                  {"a.glsl", "// a\n#version 450\n"}}));
            }).find("a.glsl(2): #version is only allowed"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              assemble("main.glsl", {}, mapLoader({{"main.glsl", "#version 450\n#include <a.glsl>\n"}}));
            }).find("main.glsl(2): malformed #include"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              assemble("main.glsl", {{"1BAD", "1"}}, mapLoader({{"main.glsl", "#version 450\n"}}));
            }).find("invalid #define name '1BAD'"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              assemble("main.glsl", {{"X", "1\n#version 100"}},
                       mapLoader({{"main.glsl", "#version 450\n"}}));
            }).find("#define X has a line break"),
            std::string::npos);
}

TEST(ShaderAssembler, WindowsLineEndingsAreAccepted) {
  const auto src = assemble("main.glsl", {},
                            mapLoader({{"main.glsl", "#version 450\r\n#include \"a.glsl\"\r\n"},
                                       {"a.glsl", "// x\r\n// A2\r\n"}}));
  EXPECT_EQ(src.text.find('\r'), std::string::npos);
  EXPECT_EQ(locate(src, "A2").line, 2);
}

TEST(ShaderAssembler, MapLogRewritesSourceIndicesToFiles) {
  AssembledSource src;
  src.files = {"raycast.glsl", "lib/sample.glsl"};
  // Mesa
  EXPECT_EQ(mapLog("0:12(5): error: `x' undeclared\n", src), "raycast.glsl(12): error: `x' undeclared\n");
  EXPECT_EQ(mapLog("1:40(17): warning: unused\n", src), "lib/sample.glsl(40): warning: unused\n");
  // Intel / AMD
  EXPECT_EQ(mapLog("ERROR: 1:40: 'foo' : undeclared identifier\n", src),
            "ERROR: lib/sample.glsl(40): 'foo' : undeclared identifier\n");
  // NVIDIA
  EXPECT_EQ(mapLog("0(7) : error C1008: undefined variable \"y\"\n", src),
            "raycast.glsl(7) : error C1008: undefined variable \"y\"\n");
  // An index that is not ours, and text without locations, are left alone.
  // Line numbers carrying the file index (see kLineStride), as Mesa reports them.
  EXPECT_EQ(mapLog("0:100005(6): error: y\n", src), "lib/sample.glsl(5): error: y\n");
  EXPECT_EQ(mapLog("0:200005(6): error: y\n", src), "0:200005(6): error: y\n");
  EXPECT_EQ(mapLog("5:3(1): error: far\n", src), "5:3(1): error: far\n");
  EXPECT_EQ(mapLog("0:99999999999999999999(1): e\n", src), "0:99999999999999999999(1): e\n");
  EXPECT_EQ(mapLog("Link failed.\n", src), "Link failed.\n");
  EXPECT_EQ(mapLog("0:1(1): a\n1:2(1): b\n", src), "raycast.glsl(1): a\nlib/sample.glsl(2): b\n");
}

TEST(ShaderAssembler, MapLogAgreesWithTheLineDirectives) {
  const auto src = assemble("main.glsl", {{"A", "1"}},
                            mapLoader({{"main.glsl", "#version 450\n#include \"lib.glsl\"\n"},
                                       {"lib.glsl", "// 1\n// 2\nBROKEN\n"}}));
  const Reported r = report(src, "BROKEN");
  const std::string line = std::to_string(r.line);
  EXPECT_EQ(mapLog(std::to_string(r.source) + ":" + line + "(1): error: x", src),
            "lib.glsl(3): error: x\n");
  // Mesa: source string 0 whatever #line said.
  EXPECT_EQ(mapLog("0:" + line + "(1): error: x", src), "lib.glsl(3): error: x\n");
  EXPECT_EQ(mapLog("ERROR: 1:" + line + ": x", src), "ERROR: lib.glsl(3): x\n");
}

TEST(ShaderAssembler, DirectoryLoaderReadsTheShaderTree) {
  const FileLoader load = directoryLoader((test::sourceRoot() / "shaders").string());
  const auto text = load("test/pattern.comp.glsl");
  ASSERT_TRUE(text.has_value());
  EXPECT_EQ(text->rfind("#version 450", 0), 0u);
  EXPECT_FALSE(load("test/does-not-exist.glsl").has_value());
  EXPECT_FALSE(load("test").has_value());  // a directory is not a file
  const auto src = assemble("test/pattern.comp.glsl", {{"WIDTH", "4"}, {"PATTERN_SALT", "1"}}, load);
  EXPECT_EQ(src.files, (std::vector<std::string>{"test/pattern.comp.glsl", "test/pattern_lib.glsl"}));
}

TEST(ShaderAssembler, DefaultShaderDirHonoursTheEnvironment) {
  const char* old = std::getenv("EASEL_SHADER_DIR");
  const std::string saved = old ? old : "";
  ::unsetenv("EASEL_SHADER_DIR");
  EXPECT_EQ(std::filesystem::path(defaultShaderDir()), test::sourceRoot() / "shaders");
  ::setenv("EASEL_SHADER_DIR", "/opt/easel/shaders", 1);
  EXPECT_EQ(defaultShaderDir(), "/opt/easel/shaders");
  if (old) {
    ::setenv("EASEL_SHADER_DIR", saved.c_str(), 1);
  } else {
    ::unsetenv("EASEL_SHADER_DIR");
  }
}

}  // namespace
}  // namespace easel::shader
