// validateLegacyPolyData: the geometry sections of a legacy VTK POLYDATA file, checked before
// vtkPolyDataReader sees it. VTK 9.1 dereferences a null pointer when a cell section ends
// before its declared size (found by tests/fuzz/fuzz_mesh_file.cpp), so every declared count
// must be present, and every cell must index a point the file has.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "data/error.h"
#include "data/io/header_text.h"
#include "data/io/legacy_vtk_check.h"

namespace easel::io {

namespace {

int typeSize(const std::string& t) {
  const std::string l = lower(t);
  if (l == "unsigned_char" || l == "char" || l == "signed_char" || l == "bit") return 1;
  if (l == "unsigned_short" || l == "short") return 2;
  if (l == "unsigned_int" || l == "int" || l == "float") return 4;
  if (l == "unsigned_long" || l == "long" || l == "double" || l == "vtkidtype" ||
      l == "vtktypeint64" || l == "vtktypeuint64")
    return 8;
  return 0;
}

class PolyDataCheck {
 public:
  explicit PolyDataCheck(const std::filesystem::path& path)
      : path_(path), in_(path, std::ios::binary) {
    if (!in_) fail("cannot be opened for reading");
  }

  void run() {
    if (line("the version line").rfind("# vtk DataFile", 0) != 0)
      fail("no '# vtk DataFile' first line");
    line("the title line");
    const std::string mode = lower(line("ASCII/BINARY"));
    binary_ = mode.rfind("binary", 0) == 0;
    if (!binary_ && mode.rfind("ascii", 0) != 0) fail("third line must be ASCII or BINARY");
    std::string key;
    while (nextKeyword(key)) {
      std::istringstream w(current_);
      std::string k;
      w >> k;
      if (key == "dataset") {
        std::string kind;
        w >> kind;
        // A prefix, as vtkPolyDataReader compares it; anything else load_mesh names.
        if (lower(kind).rfind("polydata", 0) != 0) return;
        continue;
      }
      if (key == "points") {
        long long n = -1;
        std::string type;
        w >> n >> type;
        if (!w || n < 0 || typeSize(type) == 0) fail("bad POINTS line '" + current_ + "'");
        points_ = n;
        values(3 * n, typeSize(type), "POINTS");
      } else if (key == "vertices" || key == "lines" || key == "polygons" ||
                 key == "triangle_strips") {
        long long cells = -1, size = -1;
        w >> cells >> size;
        if (!w || cells < 0 || size < 0) fail("bad " + k + " line '" + current_ + "'");
        if (points_ < 0) fail(k + " before POINTS");
        cellSection(k, cells, size);
      } else if (key == "point_data" || key == "cell_data" || key == "field") {
        return;  // attributes: vtkPolyDataReader checks these itself
      } else if (key == "metadata") {
        return;
      } else {
        fail("unexpected section '" + k + "' in POLYDATA");
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& m) const {
    throw InputError(path_.string(), "legacy VTK POLYDATA: " + m);
  }

  std::string line(const char* what) {
    if (!std::getline(in_, current_))
      fail(std::string("file ends before ") + what + " (truncated?)");
    if (!current_.empty() && current_.back() == '\r') current_.pop_back();
    return current_;
  }

  // The next non-empty line, its first word lower-cased; false at the end of the file.
  bool nextKeyword(std::string& key) {
    while (std::getline(in_, current_)) {
      if (!current_.empty() && current_.back() == '\r') current_.pop_back();
      std::istringstream w(current_);
      if (w >> key) {
        key = lower(key);
        return true;
      }
    }
    return false;
  }

  // `count` values of `size` bytes each follow (ASCII: that many numbers).
  void values(long long count, int size, const std::string& what) {
    if (binary_) {
      const std::streamoff start = in_.tellg();
      in_.seekg(0, std::ios::end);
      const std::streamoff end = in_.tellg();
      if (double(end - start) < double(count) * size)
        fail(what + " declares " + std::to_string(count) +
             " values; the file ends first (truncated?)");
      in_.seekg(start + std::streamoff(count * size));
      return;
    }
    for (long long i = 0; i < count; ++i) {
      std::string token;
      double value = 0.0;
      if (!(in_ >> token) || !parseDouble(token, value))
        fail(what + " declares " + std::to_string(count) + " values; found " + std::to_string(i));
    }
  }

  // Cells: the legacy layout (size integers: per cell its point count, then the indices), or
  // VTK 5's OFFSETS and CONNECTIVITY arrays.
  void cellSection(const std::string& k, long long cells, long long size) {
    const std::streamoff start = in_.tellg();
    std::string next;
    if (nextKeyword(next) && next == "offsets") {
      values(cells, typeOf(current_), k + " OFFSETS");
      if (!nextKeyword(next) || next != "connectivity") fail(k + ": OFFSETS without CONNECTIVITY");
      values(size, typeOf(current_), k + " CONNECTIVITY");
      return;
    }
    in_.clear();
    in_.seekg(start);
    if (binary_) return values(size, 4, k);
    long long read = 0;
    for (long long c = 0; c < cells; ++c) {
      long long n = -1;
      if (!(in_ >> n) || n < 0 || read + 1 + n > size)
        fail(k + ": cell " + std::to_string(c) + " of " + std::to_string(cells) +
             " is missing or overruns the declared size " + std::to_string(size));
      read += 1 + n;
      for (long long i = 0; i < n; ++i) {
        long long index = -1;
        if (!(in_ >> index)) fail(k + ": cell " + std::to_string(c) + " ends early (truncated?)");
        if (index < 0 || index >= points_)
          fail(k + ": cell " + std::to_string(c) + " indexes point " + std::to_string(index) +
               " of " + std::to_string(points_));
      }
    }
    if (read != size)
      fail(k + " declares size " + std::to_string(size) + "; its cells hold " +
           std::to_string(read));
  }

  int typeOf(const std::string& header) const {
    std::istringstream w(header);
    std::string key, type;
    w >> key >> type;
    const int s = typeSize(type);
    if (s == 0) fail("unsupported type in '" + header + "'");
    return s;
  }

  std::filesystem::path path_;
  std::ifstream in_;
  std::string current_;
  bool binary_ = false;
  long long points_ = -1;
};

}  // namespace

void validateLegacyPolyData(const std::filesystem::path& path) { PolyDataCheck(path).run(); }

}  // namespace easel::io
