#pragma once
// The viewer's file dialogs, modal windows over the directory browser (app/viewer/file_browser.h;
// Debian's Dear ImGui has no file dialog of its own, so this one is Easel's):
// - Open (File > Open): a path field that can still be typed (phantom:NAME too), and the DICOM
//   series picker (app/viewer/series_scan.h) for a folder opened as a study;
// - Save (screenshots, scenes, TF files): a directory field, a file name (its extension added
//   when missing), "Replace X?" before an existing file is returned;
// - Load (TF files): an existing file, listed by its extension.
// The checks that need no window are app/viewer/save_target.h.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "app/viewer/file_browser.h"
#include "app/viewer/open_request.h"
#include "app/viewer/series_scan.h"

namespace easel {

enum class FileDialogMode { Open, Save, Load };

class FileDialog {
 public:
  // `title` names the modal (unique among the popups of the window drawing it). `extension`
  // (".png") filters the list and is added to a saved name without it; Open lists the files the
  // viewer opens instead.
  FileDialog(FileDialogMode mode, std::string title, std::string extension = {});

  FileDialogMode mode() const { return mode_; }
  const std::string& title() const { return title_; }

  // Opens the modal at the last directory browsed (first: the working directory). Save and Load:
  // a non-empty `suggested` (a file or a directory, relative to the working directory) sets the
  // directory and the file name; a directory that cannot be listed is named in the dialog.
  void open(const std::filesystem::path& suggested = {});
  // Open mode: draws the modal while it is open (inside the window that called open()); the
  // request once the user has chosen what to open.
  std::optional<OpenRequest> draw();
  // Save and Load modes: the same; the file once chosen (Save: its replacing confirmed, the
  // extension added). `extra` draws more controls above the buttons (the screenshot's size).
  std::optional<std::filesystem::path> drawFile(const std::function<void()>& extra = {});

 private:
  bool begin();
  void start(const std::filesystem::path& dir);
  void go(const std::filesystem::path& dir);
  std::filesystem::path resolve(const std::string& typed) const;
  void drawBrowser(std::optional<std::filesystem::path>& doubleClickedFile);
  std::optional<OpenRequest> act(const std::string& typed);
  std::optional<OpenRequest> drawOpen();
  std::optional<OpenRequest> drawSeries();
  std::optional<std::filesystem::path> drawSave(const std::function<void()>& extra);
  std::optional<std::filesystem::path> drawLoad(const std::function<void()>& extra);
  std::optional<std::filesystem::path> trySave(const std::string& name);
  void drawMessage();

  FileDialogMode mode_;
  std::string title_, extension_;
  std::optional<FileBrowser> browser_;
  SeriesScan scan_;
  // Open and Load: the selected entry, or what was typed; Save: the directory to write in.
  std::string path_;
  std::string name_;     // Save: the file name
  std::string message_;  // a directory that cannot be listed, a folder without series, a refusal
  std::optional<std::size_t> pickedSeries_;
  std::optional<std::filesystem::path> replace_;  // Save: the existing file awaiting "Replace?"
  bool openNext_ = false;
};

}  // namespace easel
