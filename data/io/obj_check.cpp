// validateObj: Wavefront OBJ geometry checked before vtkOBJReader sees it. VTK 9.1 dereferences
// null for a face corner naming a texture or normal index the file never defined, and keeps
// faces whose vertices were never read (both found by tests/fuzz/fuzz_mesh_file.cpp).
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "data/error.h"
#include "data/io/header_text.h"
#include "data/io/mesh_file_checks.h"

namespace easel::io {

namespace {

// The rest of a line as at least `minimum` numbers.
bool allNumbers(std::istringstream& w, std::size_t minimum) {
  std::string rest;
  std::getline(w, rest);
  std::vector<double> values;
  return parseNumbers(rest, values) && values.size() >= minimum;
}

// A 1-based index (or negative, relative to the end) into `count` items so far; 0 when absent.
bool indexOk(const std::string& text, long long count) {
  if (text.empty()) return true;
  char* end = nullptr;
  const long long i = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || i == 0) return false;
  return i > 0 ? i <= count : -i <= count;
}

}  // namespace

void validateObj(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot be opened for reading");
  long long v = 0, vt = 0, vn = 0, lineNo = 0;
  auto fail = [&](const std::string& m) {
    throw InputError(path.string(), "OBJ line " + std::to_string(lineNo) + ": " + m);
  };
  for (std::string line; std::getline(in, line);) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (holdsControlCharacter(line)) fail("holds a control character (corrupt file?)");
    std::istringstream w(line);
    std::string key;
    if (!(w >> key) || key[0] == '#') continue;
    if (key == "v") {
      if (!allNumbers(w, 3)) fail("a vertex needs 3 numbers: '" + line.substr(0, 60) + "'");
      ++v;
    } else if (key == "vt") {
      if (!allNumbers(w, 1))
        fail("a texture coordinate needs numbers: '" + line.substr(0, 60) + "'");
      ++vt;
    } else if (key == "vn") {
      if (!allNumbers(w, 3)) fail("a normal needs 3 numbers: '" + line.substr(0, 60) + "'");
      ++vn;
    } else if (key == "f" || key == "l" || key == "p") {
      int corners = 0;
      for (std::string t; w >> t; ++corners) {
        const std::size_t a = t.find('/');
        const std::size_t b = a == std::string::npos ? std::string::npos : t.find('/', a + 1);
        const std::string vi = t.substr(0, a);
        const std::string ti = a == std::string::npos ? "" : t.substr(a + 1, b - a - 1);
        const std::string ni = b == std::string::npos ? "" : t.substr(b + 1);
        if (vi.empty() || !indexOk(vi, v) || !indexOk(ti, vt) || !indexOk(ni, vn))
          fail("'" + t +
               "' names a vertex, texture coordinate or normal the file has not "
               "defined (" +
               std::to_string(v) + " vertices, " + std::to_string(vt) + " texture coordinates, " +
               std::to_string(vn) + " normals so far)");
      }
      if (corners == 0) fail("'" + key + "' with no vertices");
    }
  }
}

}  // namespace easel::io
