#pragma once
// Pure GLSL assembly (no GL): resolves `#include "file.glsl"` recursively through an injected
// loader, injects `#define`s after `#version`, and emits `#line` directives so that driver logs
// ("0:12(5): error ...", "ERROR: 3:40: ...") map back to the original file and line.
//
// Rules:
// - The entry file's first line must be `#version`; it stays first, followed by the defines in
//   sorted order.
// - `#include "name"` on a line of its own names a file relative to the shaders root (the
//   loader's root), whatever file includes it. Expansion is textual, before the GLSL
//   preprocessor: an #include inside `#if 0` is still resolved.
// - Each file is included at most once per program, like `#pragma once`; later includes of it
//   expand to nothing. Including a file that is still being expanded is a cycle: an error.
// - Line numbers: Mesa reports source-string 0 for most errors whatever `#line` said, so the
//   file index is also encoded in the line number: file i > 0, line n is emitted as
//   `#line (i * kLineStride + n) i`. sourceLocation() and mapLog() decode either form.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace easel::shader {

using FileLoader = std::function<std::optional<std::string>(const std::string& name)>;

struct AssembledSource {
  std::string text;
  std::vector<std::string> files;  // index used in #line directives
};

// Throws easel::Error on a missing include (naming the including file and line) or on an
// include cycle.
AssembledSource assemble(const std::string& entryFile,
                         const std::map<std::string, std::string>& defines,
                         const FileLoader& loader);

inline constexpr int kLineStride = 100000;  // files longer than this are rejected

struct SourceLocation {
  std::string file;
  int line = 0;
};
// The file and line behind a driver-reported (source string, line); nullopt if not ours.
std::optional<SourceLocation> sourceLocation(const AssembledSource& source, int sourceString,
                                             int line);

// Rewrites a driver info log, replacing source-string indices by file names: "raycast.glsl(40): ...".
std::string mapLog(const std::string& log, const AssembledSource& source);

// Loader reading from the shaders/ directory (EASEL_SHADER_DIR env var overrides the built-in
// path, so an installed binary can find them).
FileLoader directoryLoader(const std::string& dir);
std::string defaultShaderDir();

}  // namespace easel::shader
