#pragma once
// The file dialogs' browser model (GL- and ImGui-free): one directory's entries, directories
// first, then files, each group sorted case-insensitively; hidden entries (a leading '.') and
// files outside the filter are left out unless asked for. The default filter is what File > Open
// opens; meshes are not in it: they are opened through the scenes that place them.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace easel {

struct BrowserEntry {
  std::string name;
  bool directory = false;
  // Within the browser's filter (by default: a volume file, a .dcm slice or a scene (.json));
  // directories: false.
  bool openable = false;
  bool hidden = false;
};

// Whether the viewer opens this file by itself: the volume extensions loadVolume() reads
// (data/io/load_volume.cpp), .dcm, and scenes (.json). Case-insensitive.
bool isOpenableFile(const std::filesystem::path& path);

// Whether the file name ends with one of `extensions` (".png", ".nii.gz"), case-insensitively.
bool hasExtension(const std::filesystem::path& path, const std::vector<std::string>& extensions);

class FileBrowser {
 public:
  // Lists `dir`; InputError naming it when it cannot be listed. `extensions` is the filter
  // (".json"); empty: the files the viewer opens (isOpenableFile).
  explicit FileBrowser(const std::filesystem::path& dir, std::vector<std::string> extensions = {});

  const std::filesystem::path& directory() const { return dir_; }
  const std::vector<BrowserEntry>& entries() const { return entries_; }

  // Each re-lists the directory (the selection is cleared).
  void setShowHidden(bool show);
  void setAllFiles(bool all);  // false: only files in the filter (directories are always listed)
  bool showHidden() const { return showHidden_; }
  bool allFiles() const { return allFiles_; }

  // Goes to `dir` (absolute, or relative to the current directory). InputError naming it when
  // it cannot be listed, and the browser stays where it was.
  void go(const std::filesystem::path& dir);
  // The entry `index` must be a directory.
  void enter(std::size_t index);
  // The parent directory; false at the root.
  bool up();
  void refresh();

  void select(std::size_t index);  // out of range: clears the selection
  std::optional<std::size_t> selected() const { return selected_; }
  // The selected entry's full path, or the directory itself when nothing is selected.
  std::filesystem::path selectedPath() const;

 private:
  std::vector<BrowserEntry> list(const std::filesystem::path& dir) const;

  std::filesystem::path dir_;
  std::vector<BrowserEntry> entries_;
  std::optional<std::size_t> selected_;
  std::vector<std::string> extensions_;
  bool showHidden_ = false, allFiles_ = false;
};

}  // namespace easel
