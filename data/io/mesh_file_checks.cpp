#include "data/io/mesh_file_checks.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "data/error.h"
#include "data/io/header_text.h"

namespace easel::io {

namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot be opened for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void validateStl(const fs::path& path) {
  const std::string data = readAll(path);
  auto fail = [&](const std::string& m) -> void { throw InputError(path.string(), "STL: " + m); };
  if (data.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);
    if (84.0 + 50.0 * count == double(data.size())) return;  // a complete binary STL
  }
  // ASCII STL: "solid", facets, "endsolid". (Binary files may start with "solid" too, so the
  // size test above comes first.)
  const bool text = std::all_of(data.begin(), data.end(), [](unsigned char c) {
    return c == '\n' || c == '\r' || c == '\t' || (c >= 32 && c < 127);
  });
  if (text && data.rfind("solid", 0) == 0) {
    const std::size_t end = data.rfind("endsolid");
    if (end == std::string::npos) fail("ASCII file without 'endsolid' (truncated?)");
    return;
  }
  if (data.size() < 84) fail("file of " + std::to_string(data.size()) + " bytes is neither ASCII STL nor a binary STL header (84 bytes)");
  std::uint32_t count = 0;
  std::memcpy(&count, data.data() + 80, 4);
  fail("binary header declares " + std::to_string(count) + " triangles (" + std::to_string(84 + 50.0 * count) +
       " bytes), the file has " + std::to_string(data.size()) + " bytes (truncated or not STL)");
}

namespace {

struct PlyProperty {
  std::string name;
  int size = 0;       // fixed property, or the list's item size
  int countSize = 0;  // > 0 for lists
  bool countSigned = false;
  bool itemInteger = false;
  bool itemSigned = false;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
};

bool plyType(const std::string& t, int& size, bool& isInteger, bool& isSigned) {
  static const struct { const char* name; int size; bool integer; bool sign; } types[] = {
      {"char", 1, true, true},    {"int8", 1, true, true},     {"uchar", 1, true, false},
      {"uint8", 1, true, false},  {"short", 2, true, true},    {"int16", 2, true, true},
      {"ushort", 2, true, false}, {"uint16", 2, true, false},  {"int", 4, true, true},
      {"int32", 4, true, true},   {"uint", 4, true, false},    {"uint32", 4, true, false},
      {"float", 4, false, true},  {"float32", 4, false, true}, {"double", 8, false, true},
      {"float64", 8, false, true},
  };
  for (const auto& x : types)
    if (t == x.name) {
      size = x.size;
      isInteger = x.integer;
      isSigned = x.sign;
      return true;
    }
  return false;
}

// Reads an integer of `size` bytes at p in the file's byte order.
long long readInt(const char* p, int size, bool isSigned, bool bigEndian) {
  unsigned char b[8] = {};
  for (int i = 0; i < size; ++i) b[i] = static_cast<unsigned char>(p[bigEndian ? size - 1 - i : i]);
  std::uint64_t u = 0;
  for (int i = size - 1; i >= 0; --i) u = (u << 8) | b[i];
  if (isSigned && size < 8 && (u >> (8 * size - 1)) & 1) u |= ~std::uint64_t(0) << (8 * size);
  return static_cast<long long>(u);
}

constexpr long long kMaxPolygonVertices = 1 << 16;

}  // namespace

void validatePly(const fs::path& path) {
  const std::string data = readAll(path);
  auto fail = [&](const std::string& m) -> void { throw InputError(path.string(), "PLY: " + m); };
  const std::size_t headerEnd = data.find("end_header");
  if (data.rfind("ply", 0) != 0) fail("the file does not start with 'ply'");
  if (headerEnd == std::string::npos) fail("no 'end_header' line (truncated header?)");
  std::size_t dataStart = data.find('\n', headerEnd);
  if (dataStart == std::string::npos) fail("nothing after 'end_header' (truncated?)");
  ++dataStart;

  // The header is ASCII text: vtkPLYReader crashes on a NUL or other control bytes in it
  // (found by tests/fuzz/fuzz_mesh_file.cpp).
  for (std::size_t i = 0; i < headerEnd; ++i) {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if ((c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c >= 0x7f)
      fail("the header holds a byte that is not ASCII text (offset " + std::to_string(i) +
           "; corrupt file?)");
  }
  std::istringstream header(data.substr(0, headerEnd));
  std::string line, format;
  std::vector<PlyElement> elements;
  std::getline(header, line);  // "ply"
  while (std::getline(header, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      w >> format;
    } else if (key == "element") {
      PlyElement e;
      long long count = -1;
      w >> e.name >> count;
      if (!w || count < 0 || count > (1LL << 32)) fail("bad element line '" + line + "'");
      e.count = std::uint64_t(count);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) fail("property before any element: '" + line + "'");
      PlyProperty p;
      std::string type;
      w >> type;
      bool integer = false, sign = false;
      if (type == "list") {
        std::string countType, itemType;
        w >> countType >> itemType >> p.name;
        bool countInteger = false;
        if (!plyType(countType, p.countSize, countInteger, p.countSigned) || !countInteger ||
            !plyType(itemType, p.size, p.itemInteger, p.itemSigned) || p.name.empty())
          fail("bad list property '" + line + "'");
      } else {
        w >> p.name;
        if (!plyType(type, p.size, integer, sign) || p.name.empty()) fail("bad property '" + line + "'");
      }
      elements.back().props.push_back(p);
    } else {
      fail("unknown header line '" + line.substr(0, 60) + "'");
    }
  }
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian") fail("unknown format '" + format + "'");

  std::uint64_t vertexCount = 0;
  bool haveXyz = false;
  for (const PlyElement& e : elements) {
    if (e.props.empty()) fail("element '" + e.name + "' has no properties");
    // vtkPLYReader crashes on a vertex element whose x is missing because y came twice (the
    // fault-injection test found it): every property name must be unique within its element.
    for (std::size_t i = 0; i < e.props.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (e.props[i].name == e.props[j].name)
          fail("property '" + e.props[i].name + "' appears twice in element '" + e.name + "'");
    if (e.name == "vertex") {
      vertexCount = e.count;
      int xyz = 0;
      for (const PlyProperty& p : e.props)
        if (p.countSize == 0 && (p.name == "x" || p.name == "y" || p.name == "z")) ++xyz;
      haveXyz = xyz == 3;
    }
  }
  if (!haveXyz) fail("no 'vertex' element with x, y and z properties");
  // vtkPLYReader reads a face's corners from a list named vertex_indices (or vertex_index) and
  // crashes when the element has none (found by tests/fuzz/fuzz_mesh_file.cpp).
  for (const PlyElement& e : elements) {
    if (e.name != "face") continue;
    bool corners = false;
    for (const PlyProperty& p : e.props)
      corners = corners || (p.countSize > 0 && (p.name == "vertex_indices" || p.name == "vertex_index"));
    if (!corners) fail("element 'face' has no 'vertex_indices' list");
  }

  // Walk the data.
  std::size_t pos = dataStart;
  std::istringstream text(ascii ? data.substr(dataStart) : std::string());
  auto truncated = [&](const PlyElement& e, std::uint64_t record) {
    fail("data ends inside element '" + e.name + "' record " + std::to_string(record) + " of " +
         std::to_string(e.count) + " (truncated?)");
  };
  // ASCII records are one line each, as VTK's PLY code reads them (a record spread over lines,
  // or a token that is not a number, made vtkPLYReader 9.1 free memory it never allocated:
  // found by tests/fuzz/fuzz_mesh_file.cpp).
  std::vector<double> tokens;
  std::size_t next = 0;
  auto readRecord = [&](const PlyElement& e, std::uint64_t r) {
    std::string recordLine;
    do {
      if (!std::getline(text, recordLine)) truncated(e, r);
      if (!recordLine.empty() && recordLine.back() == '\r') recordLine.pop_back();
    } while (recordLine.find_first_not_of(" \t") == std::string::npos);
    // VTK splits a record at spaces and tabs only: any other control character (a vertical
    // tab) would end up inside a number.
    if (holdsControlCharacter(recordLine))
      fail("element '" + e.name + "' record " + std::to_string(r) +
             " holds a control character (corrupt file?)");
    tokens.clear();
    next = 0;
    std::istringstream words(recordLine);
    for (std::string t; words >> t;) {
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (end != t.c_str() + t.size())
        fail("element '" + e.name + "' record " + std::to_string(r) + ": '" + t.substr(0, 20) +
             "' is not a number");
      tokens.push_back(v);
    }
  };
  auto token = [&](const PlyElement& e, std::uint64_t r) {
    if (next >= tokens.size())
      fail("element '" + e.name + "' record " + std::to_string(r) + " has too few values on its line");
    return tokens[next++];
  };
  for (const PlyElement& e : elements) {
    const bool isFace = e.name == "face";
    for (std::uint64_t r = 0; r < e.count; ++r) {
      if (ascii) readRecord(e, r);
      for (const PlyProperty& p : e.props) {
        const bool indices = isFace && (p.name == "vertex_indices" || p.name == "vertex_index");
        if (ascii) {
          const double v = token(e, r);
          if (p.countSize == 0) continue;
          if (v < 0 || v > kMaxPolygonVertices || v != double((long long)v))
            fail("list length " + std::to_string(v) + " in element '" + e.name + "' is not valid");
          for (long long k = 0; k < (long long)v; ++k) {
            const double item = token(e, r);
            if (indices && (item < 0 || item >= double(vertexCount)))
              fail("face " + std::to_string(r) + " uses vertex " + std::to_string((long long)item) + " of " +
                   std::to_string(vertexCount));
          }
          continue;
        }
        if (p.countSize == 0) {
          if (data.size() - pos < std::size_t(p.size)) truncated(e, r);
          pos += std::size_t(p.size);
          continue;
        }
        if (data.size() - pos < std::size_t(p.countSize)) truncated(e, r);
        const long long n = readInt(data.data() + pos, p.countSize, p.countSigned, big);
        pos += std::size_t(p.countSize);
        if (n < 0 || n > kMaxPolygonVertices)
          fail("list length " + std::to_string(n) + " in element '" + e.name + "' is not valid");
        if (double(data.size() - pos) < double(n) * p.size) truncated(e, r);
        if (indices && p.itemInteger) {
          for (long long k = 0; k < n; ++k) {
            const long long id = readInt(data.data() + pos + std::size_t(k) * p.size, p.size, p.itemSigned, big);
            if (id < 0 || std::uint64_t(id) >= vertexCount)
              fail("face " + std::to_string(r) + " uses vertex " + std::to_string(id) + " of " +
                   std::to_string(vertexCount));
          }
        }
        pos += std::size_t(n) * std::size_t(p.size);
      }
      if (ascii && next != tokens.size())
        fail("element '" + e.name + "' record " + std::to_string(r) + " has " +
             std::to_string(tokens.size() - next) + " values more than its properties");
    }
  }
}

}  // namespace easel::io
