// The GLSL preprocessing Easel needs before the driver's: includes, defines, #line mapping.
// The rules are in assembler.h; tests in tests/renderer/shader_assembler_test.cpp.
#include "renderer/shader/assembler.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "data/error.h"

namespace easel::shader {
namespace {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  return lines;
}

// `#include "name"` with optional blanks and a trailing // comment; returns the name.
std::optional<std::string> includeTarget(const std::string& line, bool& malformed) {
  static const std::regex directive(R"(^\s*#\s*include\b(.*)$)");
  static const std::regex quoted(R"re(^\s*"([^"]+)"\s*(//.*)?$)re");
  std::smatch m;
  malformed = false;
  if (!std::regex_match(line, m, directive)) return std::nullopt;
  const std::string rest = m[1];
  std::smatch q;
  if (!std::regex_match(rest, q, quoted)) {
    malformed = true;
    return std::nullopt;
  }
  return q[1].str();
}

bool isVersionLine(const std::string& line) {
  static const std::regex version(R"(^\s*#\s*version\b.*$)");
  return std::regex_match(line, version);
}

bool isIdentifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

class Assembler {
 public:
  explicit Assembler(const FileLoader& loader) : loader_(loader) {}

  AssembledSource run(const std::string& entry, const std::map<std::string, std::string>& defines) {
    const std::optional<std::string> text = loader_(entry);
    if (!text) throw Error("cannot find shader '" + entry + "'");
    const std::vector<std::string> lines = splitLines(*text);
    if (lines.empty() || !isVersionLine(lines[0])) {
      throw Error(entry + "(1): the entry shader must start with a #version line");
    }
    out_ << lines[0] << '\n';
    for (const auto& [name, value] : defines) {
      if (!isIdentifier(name)) throw Error(entry + ": invalid #define name '" + name + "'");
      if (value.find_first_of("\r\n") != std::string::npos) {
        throw Error(entry + ": #define " + name + " has a line break in its value");
      }
      out_ << "#define " << name << (value.empty() ? "" : " ") << value << '\n';
    }
    files_.push_back(entry);
    included_.insert(entry);
    emitFile(entry, 0, lines, 2);  // line 1, #version, is already out
    return {out_.str(), files_};
  }

 private:
  // Emits lines[first..] of file `index`; `first` is 1-based.
  void emitFile(const std::string& name, int index, const std::vector<std::string>& lines,
                std::size_t first) {
    if (lines.size() >= static_cast<std::size_t>(kLineStride)) {
      throw Error(name + ": more than " + std::to_string(kLineStride - 1) + " lines");
    }
    stack_.push_back(name);
    lineDirective(first, index);
    for (std::size_t i = first - 1; i < lines.size(); ++i) {
      const std::string where = name + "(" + std::to_string(i + 1) + ")";
      bool malformed = false;
      const std::optional<std::string> target = includeTarget(lines[i], malformed);
      if (malformed) throw Error(where + ": malformed #include, expected #include \"file.glsl\"");
      if (isVersionLine(lines[i])) {
        throw Error(where + ": #version is only allowed on the first line of the entry shader");
      }
      if (!target) {
        out_ << lines[i] << '\n';
        continue;
      }
      const std::string inc = std::filesystem::path(*target).lexically_normal().generic_string();
      if (std::find(stack_.begin(), stack_.end(), inc) != stack_.end()) {
        std::string chain;
        for (const std::string& s : stack_) chain += s + " -> ";
        throw Error(where + ": include cycle " + chain + inc);
      }
      if (!included_.insert(inc).second) {
        out_ << "// (already included: " << inc << ")\n";
        continue;
      }
      const std::optional<std::string> text = loader_(inc);
      if (!text) throw Error(where + ": cannot find include '" + inc + "'");
      const int incIndex = static_cast<int>(files_.size());
      files_.push_back(inc);
      emitFile(inc, incIndex, splitLines(*text), 1);
      lineDirective(i + 2, index);
    }
    stack_.pop_back();
  }

  void lineDirective(std::size_t line, int index) {
    out_ << "#line " << (static_cast<std::size_t>(index) * kLineStride + line) << ' ' << index
         << '\n';
  }

  const FileLoader& loader_;
  std::ostringstream out_;
  std::vector<std::string> files_;
  std::set<std::string> included_;
  std::vector<std::string> stack_;
};

}  // namespace

AssembledSource assemble(const std::string& entryFile,
                         const std::map<std::string, std::string>& defines,
                         const FileLoader& loader) {
  return Assembler(loader).run(entryFile, defines);
}

namespace {
int parseInt(const std::string& digits) {
  int v = -1;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  return r.ec == std::errc() ? v : -1;  // out of range: not a location of ours
}
}  // namespace

std::optional<SourceLocation> sourceLocation(const AssembledSource& source, int sourceString,
                                             int line) {
  if (sourceString < 0 || line < 0) return std::nullopt;
  const int index = line >= kLineStride ? line / kLineStride : sourceString;
  if (static_cast<std::size_t>(index) >= source.files.size()) return std::nullopt;
  return SourceLocation{source.files[static_cast<std::size_t>(index)], line % kLineStride};
}

std::string mapLog(const std::string& log, const AssembledSource& source) {
  // Mesa: "0:12(5): error: ..."; Intel/AMD: "ERROR: 0:12: ..."; NVIDIA: "0(12) : error ...".
  static const std::regex mesa(R"((\d+):(\d+)\(\d+\))");
  static const std::regex colon(R"((\d+):(\d+):)");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\))");
  std::string out;
  for (const std::string& line : splitLines(log)) {
    std::string mapped = line;
    for (const std::regex* re : {&mesa, &colon, &nvidia}) {
      std::smatch m;
      if (!std::regex_search(line, m, *re)) continue;
      const auto at = sourceLocation(source, parseInt(m[1]), parseInt(m[2]));
      if (!at) continue;
      // Keep a trailing ':' that the pattern consumed.
      const std::string tail = m[0].str().back() == ':' ? ":" : "";
      mapped = m.prefix().str() + at->file + "(" + std::to_string(at->line) + ")" + tail +
               m.suffix().str();
      break;
    }
    out += mapped + '\n';
  }
  return out;
}

FileLoader directoryLoader(const std::string& dir) {
  return [root = std::filesystem::path(dir)](const std::string& name)
             -> std::optional<std::string> {
    const std::filesystem::path p = root / name;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) return std::nullopt;
    std::ifstream in(p, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
}

std::string defaultShaderDir() {
  if (const char* env = std::getenv("EASEL_SHADER_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return EASEL_SHADER_DIR_DEFAULT;
}

}  // namespace easel::shader
