// validateLegacyPolyData: the geometry sections of a legacy VTK POLYDATA file, checked before
// vtkPolyDataReader sees it. VTK 9.1 dereferences a null pointer when a cell section ends
// before its declared size (found by tests/fuzz/fuzz_mesh_file.cpp), so every declared count
// must be present, and every cell must index a point the file has.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
    vtk5_ = legacyVtkMajorVersion(line("the version line"), path_) >= 5;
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
      // Section lines hold exactly their fields: vtkPolyDataReader 9.1 dereferences null on a
      // count followed by other characters ("POLYGONS 1 4)", found by fuzz_mesh_file).
      std::string first, second, extra;
      w >> first >> second;
      const bool exact = !(w >> extra);
      if (key == "points") {
        const long long n = count(first);
        if (!exact || n < 0 || typeSize(second) == 0) fail("bad POINTS line '" + current_ + "'");
        points_ = n;
        values(3 * n, typeSize(second), "POINTS");
      } else if (key == "vertices" || key == "lines" || key == "polygons" ||
                 key == "triangle_strips") {
        const long long cells = count(first), size = count(second);
        if (!exact || cells < 0 || size < 0) fail("bad " + k + " line '" + current_ + "'");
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
    const bool offsets = nextKeyword(next) && next == "offsets";
    // vtkPolyDataReader picks the layout by the file's version, not by what follows.
    if (offsets != vtk5_)
      fail(k + (vtk5_ ? ": a version 5 file needs OFFSETS and CONNECTIVITY"
                      : ": OFFSETS in a file of version below 5, which VTK reads in the legacy layout"));
    if (offsets) {
      // vtkCellArray trusts these: offsets that step back or past the connectivity, or an index
      // past the points, make vtkPolyDataReader 9.1 read out of bounds (a crash the
      // fault-injection test found with one flipped digit).
      const std::vector<long long> off = integers(cells, typeOf(current_), k + " OFFSETS");
      if (!nextKeyword(next) || next != "connectivity") fail(k + ": OFFSETS without CONNECTIVITY");
      const std::vector<long long> conn = integers(size, typeOf(current_), k + " CONNECTIVITY");
      if (!off.empty() && (off.front() != 0 || off.back() != size))
        fail(k + ": OFFSETS must run from 0 to the CONNECTIVITY size " + std::to_string(size));
      for (std::size_t i = 1; i < off.size(); ++i)
        if (off[i] < off[i - 1])
          fail(k + ": OFFSETS step back at cell " + std::to_string(i - 1) + " (" +
               std::to_string(off[i - 1]) + " then " + std::to_string(off[i]) + ")");
      checkIndices(conn, k + " CONNECTIVITY");
      return;
    }
    in_.clear();
    in_.seekg(start);
    // Legacy layout: per cell its point count, then its indices, `size` integers in all.
    const std::vector<long long> ints = integers(size, 4, k);
    std::size_t at = 0;
    for (long long c = 0; c < cells; ++c) {
      const long long n = at < ints.size() ? ints[at] : -1;
      if (n < 0 || double(at) + 1.0 + double(n) > double(ints.size()))
        fail(k + ": cell " + std::to_string(c) + " of " + std::to_string(cells) +
             " is missing or overruns the declared size " + std::to_string(size));
      for (long long i = 0; i < n; ++i) {
        const long long index = ints[at + 1 + std::size_t(i)];
        if (index < 0 || index >= points_)
          fail(k + ": cell " + std::to_string(c) + " indexes point " + std::to_string(index) +
               " of " + std::to_string(points_));
      }
      at += 1 + std::size_t(n);
    }
    if (at != ints.size())
      fail(k + " declares size " + std::to_string(size) + "; its cells hold " + std::to_string(at));
  }

  void checkIndices(const std::vector<long long>& indices, const std::string& what) const {
    for (std::size_t i = 0; i < indices.size(); ++i)
      if (indices[i] < 0 || indices[i] >= points_)
        fail(what + ": entry " + std::to_string(i) + " indexes point " + std::to_string(indices[i]) +
             " of " + std::to_string(points_));
  }

  // `count` integers of `size` bytes (binary: big-endian, as VTK writes legacy files; ASCII:
  // that many whole numbers).
  std::vector<long long> integers(long long count, int size, const std::string& what) {
    std::vector<long long> out;
    if (binary_) {
      const std::streamoff start = in_.tellg();
      in_.seekg(0, std::ios::end);
      const std::streamoff end = in_.tellg();
      if (double(end - start) < double(count) * size)
        fail(what + " declares " + std::to_string(count) + " values; the file ends first (truncated?)");
      in_.seekg(start);
      out.reserve(std::size_t(count));
      std::vector<unsigned char> b(static_cast<std::size_t>(size));
      for (long long i = 0; i < count; ++i) {
        in_.read(reinterpret_cast<char*>(b.data()), size);
        std::uint64_t v = 0;
        for (unsigned char byte : b) v = (v << 8) | byte;
        if (size < 8 && (v >> (8 * size - 1)) != 0) v |= ~std::uint64_t{0} << (8 * size);  // sign
        out.push_back(static_cast<long long>(v));
      }
      return out;
    }
    for (long long i = 0; i < count; ++i) {
      std::string token;
      double value = 0.0;
      if (!(in_ >> token) || !parseDouble(token, value))
        fail(what + " declares " + std::to_string(count) + " values; found " + std::to_string(i));
      if (value != std::floor(value) || std::abs(value) > 9.0e18)
        fail(what + ": '" + token + "' is not a whole number");
      out.push_back(static_cast<long long>(value));
    }
    return out;
  }

  // A count as parseCount reads it, or -1.
  static long long count(const std::string& token) {
    const auto v = parseCount(token);
    return v ? static_cast<long long>(*v) : -1;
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
  bool vtk5_ = false;  // version 5 or above: cells as OFFSETS and CONNECTIVITY
  long long points_ = -1;
};

}  // namespace

void validateLegacyPolyData(const std::filesystem::path& path) { PolyDataCheck(path).run(); }

}  // namespace easel::io
