#pragma once
// Compiled compute programs of one entry file, one per shader key, compiled on first use: a
// scene compiles only the variants it draws. Key: any type with defines(), name() and <.
#include <map>
#include <string>
#include <vector>

#include "renderer/gl/objects.h"

namespace easel::shader {

// Assembles `entryFile` with `defines`, writes the text to dumpDir/name.comp when dumpDir is
// set, and compiles it (errors as compileCompute's).
gl::Program compileVariant(const std::string& entryFile,
                           const std::map<std::string, std::string>& defines,
                           const std::string& name, const std::string& dumpDir);

template <class Key>
class ProgramCache {
 public:
  explicit ProgramCache(std::string entryFile) : entry_(std::move(entryFile)) {}
  const gl::Program& get(const Key& key) {
    auto it = programs_.find(key);
    if (it != programs_.end()) return it->second;
    return programs_.emplace(key, compileVariant(entry_, key.defines(), key.name(), dumpDir_))
        .first->second;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& [key, program] : programs_) n.push_back(key.name());
    return n;
  }
  void setDumpDir(std::string dir) { dumpDir_ = std::move(dir); }

 private:
  std::string entry_, dumpDir_;
  std::map<Key, gl::Program> programs_;
};

}  // namespace easel::shader
