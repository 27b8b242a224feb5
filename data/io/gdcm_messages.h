#pragma once
// GDCM (which vtk-dicom calls for some transfer syntaxes) prints its warnings and errors to
// std::cerr while a file is read: text a user of the viewer never sees and a test cannot tell
// from a crash report. For the lifetime of a collector, GDCM's trace goes to a buffer instead;
// what it said is handed back so that it can join the loaded volume's warnings. GDCM's trace
// streams are process-wide: collectors nest, and DICOM loads are not run concurrently.
#include <sstream>
#include <string>
#include <vector>

namespace easel::io {

class GdcmMessages {
 public:
  GdcmMessages();
  ~GdcmMessages();
  GdcmMessages(const GdcmMessages&) = delete;
  GdcmMessages& operator=(const GdcmMessages&) = delete;

  // What GDCM said so far, one entry per message, without its source-location preamble.
  std::vector<std::string> take();

 private:
  std::ostringstream buffer_;
  std::ostream* previous_ = nullptr;
};

}  // namespace easel::io
