#include "data/io/vtk_messages.h"

#include <iostream>
#include <mutex>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkObject.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include "data/error.h"

namespace easel::io {

namespace {

thread_local VtkMessages* tCurrent = nullptr;

// Routes messages of threads with an active collector into it and prints the rest to stderr.
// VTK 9 also sends every message to vtkLogger, which prints on its own; installRoutingWindow()
// silences that channel so that this window is the only one.
class RoutingOutputWindow : public vtkOutputWindow {
 public:
  static RoutingOutputWindow* New();
  vtkTypeMacro(RoutingOutputWindow, vtkOutputWindow)

  void DisplayText(const char* t) override { print(t); }
  void DisplayErrorText(const char* t) override {
    if (tCurrent) tCurrent->addError(t);
    else print(t);
  }
  void DisplayWarningText(const char* t) override {
    if (tCurrent) tCurrent->addWarning(t);
    else print(t);
  }
  void DisplayGenericWarningText(const char* t) override { DisplayWarningText(t); }
  void DisplayDebugText(const char* t) override {
    if (!tCurrent) print(t);
  }

 private:
  static void print(const char* t) {
    static std::mutex m;
    std::lock_guard<std::mutex> lock(m);
    std::cerr << (t ? t : "") << std::flush;
  }
};
vtkStandardNewMacro(RoutingOutputWindow);

void installRoutingWindow() {
  static std::once_flag once;
  std::call_once(once, [] {
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    vtkOutputWindow::SetInstance(vtkSmartPointer<RoutingOutputWindow>::New());
  });
}

void onError(vtkObject*, unsigned long, void* clientData, void* callData) {
  static_cast<VtkMessages*>(clientData)->addError(static_cast<const char*>(callData));
}
void onWarning(vtkObject*, unsigned long, void* clientData, void* callData) {
  static_cast<VtkMessages*>(clientData)->addWarning(static_cast<const char*>(callData));
}

}  // namespace

struct VtkMessages::Observed {
  vtkSmartPointer<vtkObject> object;
  unsigned long errorTag;
  unsigned long warningTag;
};

VtkMessages::VtkMessages() {
  installRoutingWindow();
  previous_ = tCurrent;
  tCurrent = this;
}

VtkMessages::~VtkMessages() {
  for (auto& o : observed_) {
    o.object->RemoveObserver(o.errorTag);
    o.object->RemoveObserver(o.warningTag);
  }
  tCurrent = previous_;
}

void VtkMessages::watch(vtkObject* object) {
  auto error = vtkSmartPointer<vtkCallbackCommand>::New();
  error->SetCallback(onError);
  error->SetClientData(this);
  auto warning = vtkSmartPointer<vtkCallbackCommand>::New();
  warning->SetCallback(onWarning);
  warning->SetClientData(this);
  observed_.push_back({object, object->AddObserver(vtkCommand::ErrorEvent, error),
                       object->AddObserver(vtkCommand::WarningEvent, warning)});
}

void VtkMessages::addError(const char* text) { errors_.push_back(tidyVtkMessage(text)); }
void VtkMessages::addWarning(const char* text) { warnings_.push_back(tidyVtkMessage(text)); }

void VtkMessages::throwIfErrors(const std::filesystem::path& path,
                                const std::string& context) const {
  if (errors_.empty()) return;
  std::string msg = context + ": " + errors_.front();
  if (errors_.size() > 1) msg += " (and " + std::to_string(errors_.size() - 1) + " more VTK errors)";
  throw InputError(path.string(), msg);
}

std::string tidyVtkMessage(const char* text) {
  std::string s = text ? text : "";
  // "ERROR: In /path/file.cxx, line 123\nvtkNIFTIImageReader (0x55...): message\n\n"
  if (s.rfind("ERROR: In ", 0) == 0 || s.rfind("Warning: In ", 0) == 0 ||
      s.rfind("Generic Warning: In ", 0) == 0) {
    if (auto nl = s.find('\n'); nl != std::string::npos) s.erase(0, nl + 1);
  }
  // "vtkClass (0x55...): message" -> "vtkClass: message"
  if (auto open = s.find(" (0x"); open != std::string::npos && open < 60) {
    if (auto close = s.find("): ", open); close != std::string::npos) s.erase(open, close + 1 - open);
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace easel::io
