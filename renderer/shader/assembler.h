#pragma once
// Pure GLSL assembly (no GL): resolves `#include "file.glsl"` recursively through an injected
// loader, injects `#define`s after `#version`, and emits `#line <n> <fileIndex>` so that driver
// logs ("0:12(5): error ...", "ERROR: 3:40: ...") map back to the original file and line.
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

// Rewrites a driver info log, replacing source-string indices by file names: "raycast.glsl(40): ...".
std::string mapLog(const std::string& log, const AssembledSource& source);

// Loader reading from the shaders/ directory (EASEL_SHADER_DIR env var overrides the built-in
// path, so an installed binary can find them).
FileLoader directoryLoader(const std::string& dir);
std::string defaultShaderDir();

}  // namespace easel::shader
