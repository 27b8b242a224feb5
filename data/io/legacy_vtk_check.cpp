#include "data/io/legacy_vtk_check.h"

#include <cstdio>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "data/error.h"
#include "data/io/header_text.h"
#include "data/io/vtk_image_convert.h"

namespace easel::io {

namespace fs = std::filesystem;

namespace {

int legacyTypeSize(const std::string& t) {
  static const std::map<std::string, int> sizes = {
      {"unsigned_char", 1}, {"char", 1}, {"signed_char", 1}, {"unsigned_short", 2}, {"short", 2},
      {"unsigned_int", 4},  {"int", 4},  {"unsigned_long", 8}, {"long", 8},       {"float", 4},
      {"double", 8},        {"vtkidtype", 8}, {"vtktypeint64", 8}, {"vtktypeuint64", 8},
  };
  auto it = sizes.find(lower(t));
  return it == sizes.end() ? 0 : it->second;
}

}  // namespace

void validateLegacyStructuredPoints(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot be opened for reading");
  auto fail = [&](const std::string& m) -> void { throw InputError(path.string(), "legacy VTK: " + m); };
  std::string line;
  auto next = [&](const char* what) -> std::string {
    if (!std::getline(in, line)) fail(std::string("file ends before ") + what + " (truncated?)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
  };
  legacyVtkMajorVersion(next("the version line"), path);
  next("the title line");
  const std::string mode = lower(next("ASCII/BINARY"));
  const bool binary = mode.rfind("binary", 0) == 0;
  if (!binary && mode.rfind("ascii", 0) != 0) fail("third line must be ASCII or BINARY, got '" + line + "'");

  std::array<long long, 3> dims{0, 0, 0};
  long long pointCount = -1;
  int components = 0, typeSize = 0;
  std::string type;
  while (true) {
    std::istringstream w(next("the point data"));
    std::string key;
    w >> key;
    key = lower(key);
    if (key.empty()) continue;
    if (key == "dimensions") {
      w >> dims[0] >> dims[1] >> dims[2];
      if (!w) fail("bad DIMENSIONS line '" + line + "'");
      checkDeclaredSize(path, dims, 1, 1);
    } else if (key == "point_data") {
      w >> pointCount;
      if (!w) fail("bad POINT_DATA line '" + line + "'");
    } else if (key == "scalars" && pointCount >= 0) {
      std::string name;
      w >> name >> type;
      components = 1;
      if (!(w >> components)) components = 1;
      typeSize = legacyTypeSize(type);
      next("the LOOKUP_TABLE line");
      if (lower(line).rfind("lookup_table", 0) != 0) fail("SCALARS not followed by LOOKUP_TABLE");
      break;
    } else if (key == "color_scalars" && pointCount >= 0) {
      std::string name;
      w >> name >> components;
      type = binary ? "unsigned_char" : "float";
      typeSize = binary ? 1 : 4;
      break;
    } else if ((key == "vectors" || key == "normals") && pointCount >= 0) {
      std::string name;
      w >> name >> type;
      components = 3;
      typeSize = legacyTypeSize(type);
      break;
    } else if (pointCount >= 0) {
      fail("point data must start with SCALARS, COLOR_SCALARS or VECTORS, not '" + key + "'");
    }
  }
  if (dims[0] <= 0) fail("no DIMENSIONS before the point data");
  if (pointCount != dims[0] * dims[1] * dims[2])
    fail("POINT_DATA " + std::to_string(pointCount) + " does not match DIMENSIONS " + std::to_string(dims[0]) +
         "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]));
  if (typeSize == 0) fail("unsupported data type '" + type + "'");
  if (components < 1) fail("bad component count");
  checkDeclaredSize(path, dims, components, typeSize);

  const double values = double(pointCount) * components;
  if (binary) {
    const std::streamoff start = in.tellg();
    in.seekg(0, std::ios::end);
    const double available = double(in.tellg() - start);
    if (available < values * typeSize)
      fail("truncated: " + std::to_string((long long)values) + " " + type + " values need " +
           std::to_string((long long)(values * typeSize)) + " bytes, the file has " +
           std::to_string((long long)available) + " after the header");
    return;
  }
  double count = 0;
  for (std::string token; count < values && in >> token;) {
    char* end = nullptr;
    std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size()) break;
    ++count;
  }
  if (count < values)
    fail("truncated: " + std::to_string((long long)values) + " values declared, " +
         std::to_string((long long)count) + " found");
}

int legacyVtkMajorVersion(const std::string& firstLine, const fs::path& path) {
  static const std::string kPrefix = "# vtk DataFile Version";
  if (firstLine.rfind(kPrefix, 0) != 0)
    throw InputError(path.string(), "legacy VTK: no '# vtk DataFile Version' first line");
  int major = 0, minor = 0;
  if (std::sscanf(firstLine.c_str() + kPrefix.size(), "%d.%d", &major, &minor) != 2 || major < 1 ||
      major > 99)
    throw InputError(path.string(), "legacy VTK: cannot read the version in '" +
                                        firstLine.substr(0, 60) + "' (damaged first line?)");
  return major;
}

}  // namespace easel::io
