#pragma once
// What the file dialogs' Save and Load modes decide before returning a path (GL- and
// ImGui-free, so that it is tested without a window): whether a typed file name is one, the
// extension it gets, whether the directory is there and whether the file would be replaced.
#include <filesystem>
#include <string>

namespace easel {

struct SaveTarget {
  std::filesystem::path path;  // the file to write; empty when refused
  bool exists = false;         // a file is there already: ask before replacing it
  std::string error;           // why it is refused; empty when it is not
  bool ok() const { return error.empty(); }
};

// `name` with `extension` (".png") appended unless it already ends with it, case-insensitively
// ("shot.PNG" stays; "shot.jpg" becomes "shot.jpg.png": the writers do not look at the name).
// An empty extension leaves the name as it is.
std::string withExtension(const std::string& name, const std::string& extension);

// The file `name` (a bare name: empty, ".", ".." or one containing '/' is refused) gets in
// `dir` (relative: to the working directory), with `extension` added when missing. Refused
// when `dir` is not an existing directory or the target is a directory.
SaveTarget checkSaveTarget(const std::filesystem::path& dir, const std::string& name,
                           const std::string& extension);

// Why `path` cannot be loaded (it does not exist, or is a directory), or empty when it can
// (whether its contents are right is the reader's business).
std::string loadTargetError(const std::filesystem::path& path);

// A suggested path ("easel-tf.json", "/tmp/shots/a.png") split into the dialog's directory
// (absolute, relative ones resolved against `base`) and file name (empty for a directory).
struct SuggestedPath {
  std::filesystem::path directory;
  std::string name;
};
SuggestedPath splitSuggestedPath(const std::filesystem::path& suggested,
                                 const std::filesystem::path& base);

}  // namespace easel
