#include "app/viewer/file_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <system_error>
#include <utility>

#include "app/viewer/save_target.h"
#include "data/error.h"

namespace easel {

namespace fs = std::filesystem;

namespace {

const ImVec4 kMessageColour(1.0f, 0.55f, 0.4f, 1.0f);

fs::path workingDirectory() {
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  return ec ? fs::path("/") : cwd;
}

}  // namespace

FileDialog::FileDialog(FileDialogMode mode, std::string title, std::string extension)
    : mode_(mode), title_(std::move(title)), extension_(std::move(extension)) {}

// Goes to `dir`, else stays where the browser is (refreshed), else (no browser yet) the working
// directory or the root; the first directory that could not be listed is the message.
void FileDialog::start(const fs::path& dir) {
  if (browser_) {
    try {
      browser_->go(dir);
    } catch (const Error& e) {
      message_ = e.what();
      try {
        browser_->refresh();  // files may have come or gone since
      } catch (const Error&) {
        // Named by the message already, or gone since: the old entries stay listed.
      }
    }
    return;
  }
  const std::vector<std::string> filter =
      mode_ == FileDialogMode::Open || extension_.empty() ? std::vector<std::string>{}
                                                          : std::vector<std::string>{extension_};
  for (const fs::path& d : {dir, workingDirectory(), fs::path("/")}) {
    try {
      browser_.emplace(d, filter);
      return;
    } catch (const Error& e) {
      if (message_.empty()) message_ = e.what();
    }
  }
}

void FileDialog::open(const fs::path& suggested) {
  openNext_ = true;
  message_.clear();
  scan_.reset();
  pickedSeries_.reset();
  replace_.reset();
  if (mode_ == FileDialogMode::Open || suggested.empty()) {
    if (browser_) {
      try {
        browser_->refresh();  // files may have come or gone since
      } catch (const Error& e) {
        message_ = e.what();
      }
    } else {
      start(workingDirectory());
      if (browser_) path_ = browser_->directory().string();
    }
    if (mode_ == FileDialogMode::Save && browser_) path_ = browser_->directory().string();
    return;
  }
  const SuggestedPath s = splitSuggestedPath(suggested, workingDirectory());
  start(s.directory);
  if (!browser_) return;
  path_ = browser_->directory().string();
  if (mode_ == FileDialogMode::Save) name_ = s.name;
  if (browser_->directory() != s.directory || s.name.empty()) return;
  const auto& entries = browser_->entries();
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (!entries[i].directory && entries[i].name == s.name) {
      browser_->select(i);
      if (mode_ == FileDialogMode::Load) path_ = browser_->selectedPath().string();
    }
}

void FileDialog::go(const fs::path& dir) {
  try {
    browser_->go(dir);
    message_.clear();
    replace_.reset();
    path_ = browser_->directory().string();
  } catch (const Error& e) {
    message_ = e.what();  // the browser stays where it was
  }
}

fs::path FileDialog::resolve(const std::string& typed) const {
  fs::path p(typed);
  if (p.is_relative() && browser_) p = browser_->directory() / p;
  return p.lexically_normal();
}

// Open on a path: a folder is scanned for DICOM series (the picker follows), anything else goes
// to the loader, which reports what it cannot open.
std::optional<OpenRequest> FileDialog::act(const std::string& typed) {
  if (typed.empty()) return std::nullopt;
  if (typed.rfind("phantom:", 0) == 0) return OpenRequest{typed, ""};
  const fs::path p = resolve(typed);
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    message_.clear();
    pickedSeries_.reset();
    scan_.start(p);
    return std::nullopt;
  }
  return OpenRequest{p.string(), ""};
}

// The directory line, Up, the filters and the entries. A click selects (Open and Load: the path
// field follows; Save: a file's name goes to the name field), a double-click enters a directory
// or names the file.
void FileDialog::drawBrowser(std::optional<fs::path>& doubleClickedFile) {
  ImGui::TextUnformatted(browser_->directory().string().c_str());
  if (ImGui::Button("Up") && browser_->directory().has_parent_path())
    go(browser_->directory().parent_path());
  ImGui::SameLine();
  bool hidden = browser_->showHidden(), all = browser_->allFiles();
  try {
    if (ImGui::Checkbox("hidden", &hidden)) browser_->setShowHidden(hidden);
    ImGui::SameLine();
    if (ImGui::Checkbox("all files", &all)) browser_->setAllFiles(all);
  } catch (const Error& e) {
    message_ = e.what();
  }
  std::optional<fs::path> enter;
  ImGui::BeginChild("entries", ImVec2(520.0f, 260.0f), true);
  const auto& entries = browser_->entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const BrowserEntry& e = entries[i];
    const std::string label = e.directory ? e.name + "/" : e.name;
    ImGui::PushID(int(i));
    if (ImGui::Selectable(label.c_str(), browser_->selected() == i,
                          ImGuiSelectableFlags_AllowDoubleClick)) {
      browser_->select(i);
      if (mode_ == FileDialogMode::Save) {
        if (!e.directory && name_ != e.name) {
          name_ = e.name;
          replace_.reset();
        }
      } else {
        path_ = browser_->selectedPath().string();
      }
      if (ImGui::IsMouseDoubleClicked(0)) {
        if (e.directory)
          enter = browser_->selectedPath();
        else
          doubleClickedFile = browser_->selectedPath();
      }
    }
    ImGui::PopID();
  }
  if (entries.empty())
    ImGui::TextDisabled(mode_ == FileDialogMode::Save ? "(no such files here)"
                                                      : "(nothing to open here)");
  ImGui::EndChild();
  if (enter) go(*enter);  // after the loop: it replaces the entries
}

std::optional<OpenRequest> FileDialog::drawOpen() {
  std::optional<OpenRequest> chosen;
  std::optional<fs::path> file;
  drawBrowser(file);
  if (file) chosen = OpenRequest{file->string(), ""};
  ImGui::SetNextItemWidth(520.0f);
  const bool typedEnter =
      ImGui::InputText("##path", &path_, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::TextDisabled("a volume file, a scene (.json), a DICOM folder (Open scans it) or "
                      "phantom:NAME");
  if (ImGui::Button("Open") || typedEnter) chosen = act(path_);
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  return chosen;
}


std::optional<OpenRequest> FileDialog::drawSeries() {
  std::optional<OpenRequest> chosen;
  const auto& series = scan_.series();
  ImGui::Text("%zu DICOM series in %s", series.size(), scan_.directory().string().c_str());
  if (scan_.unreadableCount() > 0)
    ImGui::Text("(%zu files could not be read)", scan_.unreadableCount());
  // Columns as wide as their text (UIDs are long), scrolled sideways past the dialog's width.
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_ScrollX | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_Resizable | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("series", 6, flags, ImVec2(520.0f, 220.0f))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const char* c : {"patient", "study", "series", "modality", "slices", "UID"})
      ImGui::TableSetupColumn(c);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < series.size(); ++i) {
      const DicomSeriesInfo& s = series[i];
      ImGui::PushID(int(i));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      if (ImGui::Selectable(s.patientName.empty() ? "-" : s.patientName.c_str(),
                            pickedSeries_ == i,
                            ImGuiSelectableFlags_SpanAllColumns |
                                ImGuiSelectableFlags_AllowDoubleClick)) {
        pickedSeries_ = i;
        if (ImGui::IsMouseDoubleClicked(0)) chosen = scan_.request(i);
      }
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.studyDescription.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.description.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.modality.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%d", s.sliceCount);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.seriesUid.empty() ? "(empty SeriesInstanceUID)"
                                                 : s.seriesUid.c_str());
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::BeginDisabled(!pickedSeries_);
  if (ImGui::Button("Open series") && pickedSeries_) chosen = scan_.request(*pickedSeries_);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Back")) scan_.reset();
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  return chosen;
}

// The name as it will be written; an existing file waits for "Replace X?".
std::optional<fs::path> FileDialog::trySave(const std::string& name) {
  const SaveTarget t = checkSaveTarget(resolve(path_), name, extension_);
  if (!t.ok()) {
    message_ = t.error;
    replace_.reset();
    return std::nullopt;
  }
  message_.clear();
  if (t.exists && replace_ != t.path) {
    replace_ = t.path;
    return std::nullopt;
  }
  return t.path;
}

std::optional<fs::path> FileDialog::drawSave(const std::function<void()>& extra) {
  std::optional<fs::path> chosen;
  std::optional<fs::path> file;
  drawBrowser(file);
  if (file) {
    name_ = file->filename().string();
    chosen = trySave(name_);
  }
  ImGui::SetNextItemWidth(420.0f);
  // The directory field goes on Enter; Save writes in what it says even without one.
  if (ImGui::InputText("directory", &path_, ImGuiInputTextFlags_EnterReturnsTrue))
    go(resolve(path_));
  ImGui::SetNextItemWidth(420.0f);
  const std::string before = name_;
  const bool typedEnter =
      ImGui::InputText("file name", &name_, ImGuiInputTextFlags_EnterReturnsTrue);
  if (name_ != before) replace_.reset();
  if (!extension_.empty())
    ImGui::TextDisabled("a %s file (added to the name when missing)", extension_.c_str());
  if (extra) extra();
  if (replace_) {
    ImGui::Text("Replace %s?", replace_->string().c_str());
    if (ImGui::Button("Replace")) chosen = trySave(name_);
    ImGui::SameLine();
    if (ImGui::Button("Keep it")) replace_.reset();
  } else {
    if (ImGui::Button("Save") || typedEnter) chosen = trySave(name_);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  }
  return chosen;
}

std::optional<fs::path> FileDialog::drawLoad(const std::function<void()>& extra) {
  std::optional<fs::path> file;
  drawBrowser(file);
  ImGui::SetNextItemWidth(520.0f);
  const bool typedEnter =
      ImGui::InputText("##path", &path_, ImGuiInputTextFlags_EnterReturnsTrue);
  if (!extension_.empty()) ImGui::TextDisabled("a %s file", extension_.c_str());
  if (extra) extra();
  if (ImGui::Button("Load") || typedEnter) {
    const fs::path p = resolve(path_);
    std::error_code ec;
    if (fs::is_directory(p, ec))
      go(p);  // Load on a directory goes into it, as a double-click does
    else
      file = p;
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  if (!file) return std::nullopt;
  if (const std::string error = loadTargetError(*file); !error.empty()) {
    message_ = error;
    return std::nullopt;
  }
  return file;
}

void FileDialog::drawMessage() {
  if (message_.empty()) return;
  ImGui::PushTextWrapPos(520.0f);
  ImGui::TextColored(kMessageColour, "%s", message_.c_str());
  ImGui::PopTextWrapPos();
}

bool FileDialog::begin() {
  if (openNext_) {
    ImGui::OpenPopup(title_.c_str());
    openNext_ = false;
  }
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  return ImGui::BeginPopupModal(title_.c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize);
}

std::optional<OpenRequest> FileDialog::draw() {
  if (mode_ != FileDialogMode::Open || !begin()) return std::nullopt;
  std::optional<OpenRequest> chosen;
  switch (scan_.poll()) {
    case SeriesScan::State::Scanning:
      ImGui::Text("scanning %s for DICOM series...", scan_.directory().string().c_str());
      if (ImGui::Button("Stop")) scan_.reset();
      break;
    case SeriesScan::State::Failed:
      message_ = scan_.error();
      scan_.reset();
      break;
    case SeriesScan::State::Done:
      if (scan_.series().empty()) {
        message_ = scan_.noneMessage();
        scan_.reset();
      } else if (auto only = scan_.only()) {
        chosen = only;
      } else {
        chosen = drawSeries();
      }
      break;
    case SeriesScan::State::Idle:
      break;
  }
  if (scan_.state() == SeriesScan::State::Idle) {
    if (browser_) {
      chosen = drawOpen();
    } else if (ImGui::Button("Cancel")) {
      ImGui::CloseCurrentPopup();
    }
  }
  drawMessage();
  if (chosen) {
    scan_.reset();
    message_.clear();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return chosen;
}

std::optional<fs::path> FileDialog::drawFile(const std::function<void()>& extra) {
  if (mode_ == FileDialogMode::Open || !begin()) return std::nullopt;
  std::optional<fs::path> chosen;
  if (!browser_) {
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  } else if (mode_ == FileDialogMode::Save) {
    chosen = drawSave(extra);
  } else {
    chosen = drawLoad(extra);
  }
  drawMessage();
  if (chosen) {
    message_.clear();
    replace_.reset();
    if (mode_ == FileDialogMode::Save) path_ = chosen->parent_path().string();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return chosen;
}

}  // namespace easel
