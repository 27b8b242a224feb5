#include "data/io/nrrd_header.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "data/error.h"
#include "data/io/header_text.h"

namespace easel::io {

namespace fs = std::filesystem;

namespace {

struct TypeInfo {
  const char* canonical;
  int bytes;
};

bool lookupType(const std::string& name, TypeInfo& out) {
  static const std::map<std::string, TypeInfo> table = {
      {"signed char", {"int8", 1}},      {"int8", {"int8", 1}},
      {"int8_t", {"int8", 1}},           {"uchar", {"uint8", 1}},
      {"unsigned char", {"uint8", 1}},   {"uint8", {"uint8", 1}},
      {"uint8_t", {"uint8", 1}},         {"short", {"int16", 2}},
      {"short int", {"int16", 2}},       {"signed short", {"int16", 2}},
      {"signed short int", {"int16", 2}}, {"int16", {"int16", 2}},
      {"int16_t", {"int16", 2}},         {"ushort", {"uint16", 2}},
      {"unsigned short", {"uint16", 2}}, {"unsigned short int", {"uint16", 2}},
      {"uint16", {"uint16", 2}},         {"uint16_t", {"uint16", 2}},
      {"int", {"int32", 4}},             {"signed int", {"int32", 4}},
      {"int32", {"int32", 4}},           {"int32_t", {"int32", 4}},
      {"uint", {"uint32", 4}},           {"unsigned int", {"uint32", 4}},
      {"uint32", {"uint32", 4}},         {"uint32_t", {"uint32", 4}},
      {"longlong", {"int64", 8}},        {"long long", {"int64", 8}},
      {"long long int", {"int64", 8}},   {"signed long long", {"int64", 8}},
      {"signed long long int", {"int64", 8}}, {"int64", {"int64", 8}},
      {"int64_t", {"int64", 8}},         {"ulonglong", {"uint64", 8}},
      {"unsigned long long", {"uint64", 8}}, {"unsigned long long int", {"uint64", 8}},
      {"uint64", {"uint64", 8}},         {"uint64_t", {"uint64", 8}},
      {"float", {"float", 4}},           {"double", {"double", 8}},
  };
  auto it = table.find(name);
  if (it == table.end()) return false;
  out = it->second;
  return true;
}

// Splits "space directions" into per-axis tokens: "none" or the text inside "( ... )".
std::vector<std::string> directionTokens(const std::string& s, bool& ok) {
  std::vector<std::string> out;
  ok = true;
  std::size_t i = 0;
  while (i < s.size()) {
    if (std::isspace((unsigned char)s[i])) { ++i; continue; }
    if (s.compare(i, 4, "none") == 0) { out.push_back("none"); i += 4; continue; }
    if (s[i] != '(') { ok = false; return out; }
    const std::size_t close = s.find(')', i);
    if (close == std::string::npos) { ok = false; return out; }
    out.push_back(s.substr(i + 1, close - i - 1));
    i = close + 1;
  }
  return out;
}

bool parseVector(const std::string& inner, glm::dvec3& v) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : inner) {
    if (c == ',') { parts.push_back(cur); cur.clear(); } else cur += c;
  }
  parts.push_back(cur);
  if (parts.size() != 3) return false;
  for (int a = 0; a < 3; ++a)
    if (!parseDouble(parts[a], v[a]) || !std::isfinite(v[a])) return false;
  return true;
}

// Sign flips taking a NRRD anatomical space to LPS, or false for a space Easel does not know.
bool spaceToLps(const std::string& space, glm::dvec3& flips, std::string& note) {
  static const std::map<std::string, std::pair<glm::dvec3, const char*>> spaces = {
      {"left-posterior-superior", {{1, 1, 1}, "LPS"}},
      {"lps", {{1, 1, 1}, "LPS"}},
      {"right-anterior-superior", {{-1, -1, 1}, "RAS"}},
      {"ras", {{-1, -1, 1}, "RAS"}},
      {"left-anterior-superior", {{1, -1, 1}, "LAS"}},
      {"las", {{1, -1, 1}, "LAS"}},
  };
  auto it = spaces.find(space);
  if (it == spaces.end()) return false;
  flips = it->second.first;
  note = it->second.second;
  return true;
}

}  // namespace

NrrdHeader parseNrrdHeader(const std::string& text, const fs::path& file) {
  auto fail = [&](const std::string& m) -> void {
    throw InputError(file.string(), "NRRD header: " + m);
  };
  if (text.rfind("NRRD000", 0) != 0) fail("the file does not start with the magic 'NRRD000x'");

  std::map<std::string, std::string> fields;
  std::size_t pos = text.find('\n');
  if (pos == std::string::npos) fail("nothing after the magic line (truncated?)");
  // The whole first line is the magic: vtkNrrdReader 9.1 hangs on NUL bytes after it there too
  // (found by fuzz_volume_file).
  std::string magic = text.substr(0, pos);
  if (!magic.empty() && magic.back() == '\r') magic.pop_back();
  if (magic.size() != 8 || magic[7] < '1' || magic[7] > '9')
    fail("the first line is not a NRRD magic ('NRRD0001' to 'NRRD0009'): damaged file?");
  ++pos;
  bool terminated = false;
  int lineNo = 1;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    const bool lastLine = eol == std::string::npos;
    std::string line = text.substr(pos, lastLine ? std::string::npos : eol - pos);
    pos = lastLine ? text.size() : eol + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) { terminated = true; break; }
    // vtkNrrdReader 9.1 loops forever on a NUL inside the header (tests/fuzz found it).
    if (line.find('\0') != std::string::npos)
      fail("line " + std::to_string(lineNo) + " holds a NUL byte: the header is not text (corrupt file?)");
    // vtkNrrdReader 9.1 also never returns on a last header line without its newline (a
    // detached header whose blank line was damaged; the fault-injection test found it).
    if (lastLine)
      fail("line " + std::to_string(lineNo) + " ends without a newline (truncated or damaged header)");
    if (line[0] == '#') continue;
    if (line.find(":=") != std::string::npos) continue;  // key/value pairs carry no layout
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos)
      fail("line " + std::to_string(lineNo) + " is not 'field: value': '" + line.substr(0, 60) + "'");
    std::string field = lower(line.substr(0, colon));
    if (field == "datafile") field = "data file";
    if (field == "lineskip") field = "line skip";
    if (field == "byteskip") field = "byte skip";
    fields[field] = trim(line.substr(colon + 2));
  }

  auto get = [&](const char* key) -> const std::string* {
    auto it = fields.find(key);
    return it == fields.end() ? nullptr : &it->second;
  };
  auto require = [&](const char* key) -> const std::string& {
    const std::string* v = get(key);
    if (!v) fail(std::string("required field '") + key + "' is missing (truncated header?)");
    return *v;
  };

  NrrdHeader h;
  if (const std::string* df = get("data file")) {
    const std::vector<std::string> w = words(*df);
    if (w.empty()) fail("'data file' is empty");
    if (w[0] == "LIST" || w.size() > 1)
      fail("data split over several files ('data file: " + *df + "') is not supported");
    fs::path p(w[0]);
    h.dataFile = p.is_absolute() ? p : file.parent_path() / p;
  } else {
    if (!terminated) fail("not terminated by a blank line and no 'data file' (truncated header?)");
    h.dataOffset = pos;
  }

  const std::string& dimText = require("dimension");
  double dimValue = 0;
  if (!parseDouble(dimText, dimValue) || dimValue != std::floor(dimValue))
    fail("'dimension: " + dimText + "' is not an integer");
  if (dimValue < 1 || dimValue > 16)  // checked before the conversion, which would overflow
    fail("dimension " + dimText + " is not supported (2, 3 or 4 with a vector axis)");
  const int dim = int(dimValue);
  if (dim < 2 || dim > 4) fail("dimension " + dimText + " is not supported (2, 3 or 4 with a vector axis)");

  TypeInfo ti{};
  const std::string& typeText = require("type");
  if (typeText == "block") fail("type 'block' is not supported");
  if (!lookupType(typeText, ti)) fail("unknown type '" + typeText + "'");
  h.type = ti.canonical;
  h.bytesPerValue = ti.bytes;

  const std::string& enc = require("encoding");
  if (enc == "raw") h.encoding = "raw";
  else if (enc == "gzip" || enc == "gz") h.encoding = "gzip";
  else if (enc == "ascii" || enc == "text" || enc == "txt") h.encoding = "ascii";
  else if (enc == "hex") h.encoding = "hex";
  else if (enc == "bzip2" || enc == "bz2") h.encoding = "bzip2";
  else fail("unknown encoding '" + enc + "'");

  if (const std::string* e = get("endian")) {
    if (*e == "big") h.bigEndian = true;
    else if (*e != "little") fail("endian must be 'little' or 'big', got '" + *e + "'");
  } else if (h.bytesPerValue > 1 && h.encoding != "ascii") {
    h.warnings.push_back(file.string() + ": NRRD header has no 'endian' field; assuming little");
  }

  for (const char* skip : {"line skip", "byte skip"})
    if (const std::string* s = get(skip); s && trim(*s) != "0")
      fail(std::string("'") + skip + ": " + *s + "' is not supported");

  const std::vector<std::string> sizeWords = words(require("sizes"));
  if (int(sizeWords.size()) != dim)
    fail("'sizes' has " + std::to_string(sizeWords.size()) + " entries for dimension " + std::to_string(dim));
  std::vector<long long> sizes;
  for (const std::string& w : sizeWords) {
    double v = 0;
    if (!parseDouble(w, v) || v != std::floor(v)) fail("size '" + w + "' is not an integer");
    if (v <= 0) fail("size " + w + " must be positive");
    if (v > 1e12) fail("size " + w + " is absurd (corrupt header?)");
    sizes.push_back((long long)v);
  }

  // Which axis, if any, holds vector components: a "none" space direction, else a non-spatial
  // kind, else (4-D without either) the first axis.
  std::vector<bool> spatial(dim, true);
  const std::string* dirsText = get("space directions");
  std::vector<std::string> dirTokens;
  if (dirsText) {
    bool ok = false;
    dirTokens = directionTokens(*dirsText, ok);
    if (!ok || int(dirTokens.size()) != dim)
      fail("'space directions' needs " + std::to_string(dim) + " entries '(x,y,z)' or 'none', got '" +
           *dirsText + "'");
    for (int a = 0; a < dim; ++a) spatial[a] = dirTokens[a] != "none";
  } else if (const std::string* kinds = get("kinds")) {
    const std::vector<std::string> k = words(*kinds);
    if (int(k.size()) != dim) fail("'kinds' has " + std::to_string(k.size()) + " entries for dimension " + std::to_string(dim));
    for (int a = 0; a < dim; ++a) {
      if (k[a] == "time") fail("a time axis is not supported");
      spatial[a] = k[a] == "domain" || k[a] == "space" || k[a] == "???" || k[a] == "none";
    }
  } else if (dim == 4) {
    spatial[0] = false;
  }
  const int nonSpatial = int(std::count(spatial.begin(), spatial.end(), false));
  if (nonSpatial > 1 || (nonSpatial == 1 && spatial[0]))
    fail("only a single leading vector axis is supported (the non-spatial axis must be the first)");
  const int first = nonSpatial;
  const int spatialCount = dim - first;
  if (spatialCount < 2 || spatialCount > 3)
    fail(std::to_string(spatialCount) + " spatial axes; Easel reads 2-D and 3-D images");
  h.components = first ? int(sizes[0]) : 1;
  if (h.components > 4)
    fail("vector axis of " + std::to_string(h.components) + " components; Easel supports 1 to 4");
  for (int a = 0; a < spatialCount; ++a) h.dims[a] = sizes[first + a];

  // Geometry.
  const std::string* spaceText = get("space");
  if (const std::string* sd = get("space dimension"); sd && trim(*sd) != "3")
    fail("'space dimension: " + *sd + "' is not supported (only 3)");
  glm::dmat3 axes(1.0);
  glm::dvec3 origin(0.0);
  if (spaceText || get("space dimension")) {
    glm::dvec3 flips(1.0);
    std::string note = "LPS";
    const std::string space = lower(spaceText ? *spaceText : "");
    if (space.find("time") != std::string::npos) fail("space '" + *spaceText + "' with time is not supported");
    if (!spaceText) {
      note = "unnamed 3-D space, taken as LPS";
      h.warnings.push_back(file.string() + ": NRRD has 'space dimension' but no named space; taken as LPS");
    } else if (!spaceToLps(space, flips, note)) {
      if (space == "scanner-xyz" || space == "3d-right-handed" || space == "3d-left-handed") {
        note = "'" + *spaceText + "' (not anatomical), taken as LPS";
        h.warnings.push_back(file.string() + ": NRRD space '" + *spaceText +
                             "' is not anatomical; taken as LPS");
      } else {
        fail("unknown space '" + *spaceText + "'");
      }
    }
    if (!dirsText) fail("'space' is given but 'space directions' is missing");
    for (int a = 0; a < spatialCount; ++a) {
      glm::dvec3 d;
      if (!parseVector(dirTokens[first + a], d))
        fail("space direction '(" + dirTokens[first + a] + ")' is not three finite numbers");
      if (glm::length(d) == 0.0)
        fail("space direction of axis " + std::to_string(a) + " is zero (zero voxel spacing)");
      axes[a] = d * flips;
    }
    if (const std::string* o = get("space origin")) {
      bool ok = false;
      const std::vector<std::string> t = directionTokens(*o, ok);
      glm::dvec3 ov;
      if (!ok || t.size() != 1 || !parseVector(t[0], ov))
        fail("'space origin: " + *o + "' is not '(x,y,z)'");
      origin = ov * flips;
    } else {
      h.warnings.push_back(file.string() + ": NRRD has no 'space origin'; using (0,0,0)");
    }
    h.frameNote = note == "LPS" ? "LPS" : note + " (NRRD space), converted to LPS";
  } else {
    glm::dvec3 spacing(1.0);
    if (const std::string* sp = get("spacings")) {
      const std::vector<std::string> w = words(*sp);
      if (int(w.size()) != dim) fail("'spacings' has " + std::to_string(w.size()) + " entries for dimension " + std::to_string(dim));
      for (int a = 0; a < spatialCount; ++a) {
        double v = 0;
        if (!parseDouble(w[first + a], v) || !std::isfinite(v))
          fail("spacing '" + w[first + a] + "' is not a finite number");
        if (!(v > 0.0)) fail("spacing " + w[first + a] + " must be positive");
        spacing[a] = v;
      }
    } else {
      h.warnings.push_back(file.string() + ": NRRD has neither 'space' nor 'spacings'; assuming 1 mm voxels");
    }
    for (int a = 0; a < 3; ++a) axes[a] *= spacing[a];
    h.frameNote = "no NRRD space: axis-aligned at the origin, taken as LPS";
    h.warnings.push_back(file.string() + ": NRRD has no 'space'; axis-aligned at the origin, taken as LPS");
  }
  if (spatialCount == 2) {
    // A single slice: give it a unit-thickness normal so the frame stays invertible.
    const glm::dvec3 n = glm::cross(axes[0], axes[1]);
    if (glm::length(n) == 0.0) fail("the two space directions are parallel");
    axes[2] = glm::normalize(n);
  }
  h.voxelToWorld = glm::dmat4(1.0);
  for (int a = 0; a < 3; ++a) h.voxelToWorld[a] = glm::dvec4(axes[a], 0.0);
  h.voxelToWorld[3] = glm::dvec4(origin, 1.0);
  return h;
}

}  // namespace easel::io
