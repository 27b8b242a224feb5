#pragma once
// Collects what VTK says while one file is read, so that a VTK error becomes an InputError and a
// VTK warning becomes a Volume warning instead of text printed to stderr while loading goes on.
//
// Two channels are caught: ErrorEvent/WarningEvent observers on the objects passed to watch()
// (readers report there once an observer exists), and, for the lifetime of the collector, every
// message the current thread sends to vtkOutputWindow (pipeline executives, helper objects,
// generic warnings). Other threads' messages go to stderr. The first collector replaces VTK's
// output window for the whole process and turns off vtkLogger's own stderr printing, which
// would otherwise print every message a second time, bypassing the window.
#include <filesystem>
#include <string>
#include <vector>

class vtkObject;

namespace easel::io {

class VtkMessages {
 public:
  VtkMessages();
  ~VtkMessages();
  VtkMessages(const VtkMessages&) = delete;
  VtkMessages& operator=(const VtkMessages&) = delete;

  void watch(vtkObject* object);

  bool hasErrors() const { return !errors_.empty(); }
  const std::vector<std::string>& errors() const { return errors_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Throws InputError(path, "<context>: <first VTK error>") if any error was reported.
  void throwIfErrors(const std::filesystem::path& path, const std::string& context) const;

  // Used by the observers and the output window.
  void addError(const char* text);
  void addWarning(const char* text);

 private:
  struct Observed;
  std::vector<Observed> observed_;
  std::vector<std::string> errors_;
  std::vector<std::string> warnings_;
  VtkMessages* previous_ = nullptr;
};

// VTK's message text without its "ERROR: In file, line N\nvtkClass (0x...): " preamble.
std::string tidyVtkMessage(const char* text);

}  // namespace easel::io
