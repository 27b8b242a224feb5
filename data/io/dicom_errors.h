#pragma once
// Collects the error and warning events of a vtk-dicom object. An observer also keeps VTK from
// printing them, so that they reach the user once, inside Easel's own InputError or warning.
#include <vtkCommand.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <cctype>
#include <string>
#include <vector>

namespace easel::dicom {

class ErrorCollector : public vtkCommand {
 public:
  static ErrorCollector* New() { return new ErrorCollector; }

  void Execute(vtkObject*, unsigned long event, void* callData) override {
    std::string m = callData ? static_cast<const char*>(callData) : "unknown error";
    (event == vtkCommand::WarningEvent ? warnings : messages).push_back(stripPrefixes(m));
  }

  // VTK prefixes "ERROR: In <source>, line N\n<Class> (0x...): ", once per relay: keep the text.
  static std::string stripPrefixes(std::string m) {
    for (;;) {
      if (m.rfind("ERROR: In ", 0) == 0 || m.rfind("Warning: In ", 0) == 0) {
        const auto nl = m.find('\n');
        if (nl == std::string::npos) break;
        m.erase(0, nl + 1);
        continue;
      }
      const auto open = m.find(" (0x");
      bool isClass = open != std::string::npos && open > 0 && open < 64;
      for (std::size_t i = 0; isClass && i < open; ++i) {
        isClass = std::isalnum(static_cast<unsigned char>(m[i])) || m[i] == '_';
      }
      const auto close = isClass ? m.find("): ", open) : std::string::npos;
      if (close == std::string::npos) break;
      m.erase(0, close + 3);
    }
    while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
    return m;
  }

  // Observes `object` (errors and warnings) with a fresh collector.
  static vtkSmartPointer<ErrorCollector> attach(vtkObject* object) {
    auto c = vtkSmartPointer<ErrorCollector>::New();
    object->AddObserver(vtkCommand::ErrorEvent, c);
    object->AddObserver(vtkCommand::WarningEvent, c);
    return c;
  }

  std::string joined() const {
    std::string out;
    for (const std::string& m : messages) out += (out.empty() ? "" : "; ") + m;
    return out;
  }

  std::vector<std::string> messages;  // errors
  std::vector<std::string> warnings;
};

}  // namespace easel::dicom
