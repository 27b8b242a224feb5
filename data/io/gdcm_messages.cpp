#include "data/io/gdcm_messages.h"

#include <gdcmTrace.h>

#include <iostream>

namespace easel::io {

namespace {
// The stream GDCM writes to now: the innermost collector's buffer (null: std::cerr).
std::ostream* activeStream = nullptr;
}  // namespace

GdcmMessages::GdcmMessages() {
  previous_ = activeStream;
  activeStream = &buffer_;
  gdcm::Trace::SetStream(buffer_);
}

GdcmMessages::~GdcmMessages() {
  activeStream = previous_;
  gdcm::Trace::SetStream(previous_ ? *previous_ : std::cerr);
}

std::vector<std::string> GdcmMessages::take() {
  // GDCM writes "Warning: In <file>, line N, function <signature>\n<message>\n\n" per message.
  std::vector<std::string> out;
  std::istringstream in(buffer_.str());
  std::string line, message;
  auto flush = [&] {
    while (!message.empty() && (message.back() == ' ' || message.back() == '\n'))
      message.pop_back();
    if (!message.empty()) out.push_back("GDCM: " + message);
    message.clear();
  };
  while (std::getline(in, line)) {
    if (line.rfind("Warning: In ", 0) == 0 || line.rfind("Error: In ", 0) == 0 ||
        line.rfind("Debug: In ", 0) == 0) {
      flush();
      continue;
    }
    if (line.empty()) continue;
    message += (message.empty() ? "" : " ") + line;
  }
  flush();
  buffer_.str("");
  return out;
}

}  // namespace easel::io
