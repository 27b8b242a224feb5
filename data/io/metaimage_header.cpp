#include "data/io/metaimage_header.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>

#include "data/error.h"
#include "data/io/header_text.h"

namespace easel::io {

namespace fs = std::filesystem;

namespace {

int elementBytes(const std::string& t) {
  static const std::map<std::string, int> sizes = {
      {"MET_CHAR", 1},  {"MET_UCHAR", 1}, {"MET_SHORT", 2},     {"MET_USHORT", 2},
      {"MET_INT", 4},   {"MET_UINT", 4},  {"MET_LONG", 4},      {"MET_ULONG", 4},
      {"MET_LONG_LONG", 8}, {"MET_ULONG_LONG", 8}, {"MET_FLOAT", 4}, {"MET_DOUBLE", 8},
  };
  std::string base = t;
  if (base.size() > 6 && base.ends_with("_ARRAY")) base.resize(base.size() - 6);
  auto it = sizes.find(base);
  return it == sizes.end() ? 0 : it->second;
}

}  // namespace

MetaImageHeader parseMetaImageHeader(const std::string& text, const fs::path& file) {
  auto fail = [&](const std::string& m) -> void {
    throw InputError(file.string(), "MetaImage header: " + m);
  };
  std::map<std::string, std::string> fields;  // keys lower-case
  std::size_t pos = 0;
  bool sawDataFile = false;
  int lineNo = 0;
  while (pos < text.size() && !sawDataFile) {
    const std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) break;  // the ElementDataFile line must end with a newline
    std::string line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) {
      std::string shown;
      for (char c : line.substr(0, 40)) shown += std::isprint((unsigned char)c) ? c : '?';
      fail("line " + std::to_string(lineNo) + " is not 'Key = Value': '" + shown + "'");
    }
    const std::string key = lower(trim(line.substr(0, eq)));
    // MetaIO copies every key into a 255-byte field name (vtkMetaImageReader 9.1 overflowed it
    // on a long damaged line, found by fuzz_volume_file): keys are short identifiers.
    bool identifier = !key.empty() && key.size() < 64;
    for (char c : key) identifier = identifier && (std::isalnum((unsigned char)c) || c == '_');
    if (!identifier) {
      std::string shown;
      for (char c : trim(line.substr(0, eq)).substr(0, 40)) shown += std::isprint((unsigned char)c) ? c : '?';
      fail("line " + std::to_string(lineNo) + ": '" + shown + "' is not a MetaImage key (damaged header?)");
    }
    fields[key] = trim(line.substr(eq + 1));
    if (key == "elementdatafile") sawDataFile = true;
  }
  if (!sawDataFile)
    fail("no complete 'ElementDataFile = ...' line (it must end the header; truncated?)");

  auto get = [&](const char* key) -> const std::string* {
    auto it = fields.find(key);
    return it == fields.end() ? nullptr : &it->second;
  };
  auto require = [&](const char* key, const char* shown) -> const std::string& {
    const std::string* v = get(key);
    if (!v) fail(std::string("required field '") + shown + "' is missing");
    return *v;
  };

  MetaImageHeader h;
  if (const std::string* o = get("objecttype"); o && lower(*o) != "image")
    fail("ObjectType is '" + *o + "', not Image");
  std::vector<double> nums;
  const std::string& nd = require("ndims", "NDims");
  if (!parseNumbers(nd, nums) || nums.size() != 1 || (nums[0] != 2 && nums[0] != 3))
    fail("NDims = " + nd + " is not supported (2 or 3)");
  const int ndims = int(nums[0]);

  const std::string& ds = require("dimsize", "DimSize");
  if (!parseNumbers(ds, nums) || int(nums.size()) != ndims) fail("DimSize = " + ds + " does not have NDims integers");
  for (int a = 0; a < ndims; ++a) {
    if (nums[a] != std::floor(nums[a]) || nums[a] <= 0) fail("DimSize entry " + std::to_string(nums[a]) + " must be a positive integer");
    if (nums[a] > 1e12) fail("DimSize = " + ds + " is absurd (corrupt header?)");
    h.dims[a] = (long long)nums[a];
  }

  h.elementType = require("elementtype", "ElementType");
  h.bytesPerValue = elementBytes(h.elementType);
  if (h.bytesPerValue == 0) fail("ElementType '" + h.elementType + "' is not supported");
  if (const std::string* ch = get("elementnumberofchannels")) {
    if (!parseNumbers(*ch, nums) || nums.size() != 1 || nums[0] < 1 || nums[0] != std::floor(nums[0]))
      fail("ElementNumberOfChannels = " + *ch + " is not a positive integer");
    if (nums[0] > 4) fail("ElementNumberOfChannels = " + *ch + "; Easel supports 1 to 4");
    h.components = int(nums[0]);
  }
  if (const std::string* c = get("compresseddata")) h.compressed = lower(*c) == "true";
  for (const char* key : {"binarydatabyteordermsb", "elementbyteordermsb"})
    if (const std::string* b = get(key)) h.bigEndian = lower(*b) == "true";
  if (const std::string* cs = get("compresseddatasize")) {
    if (!parseNumbers(*cs, nums) || nums.size() != 1 || !(nums[0] >= 0.0 && nums[0] <= 1e15) ||
        nums[0] != std::floor(nums[0]))
      fail("CompressedDataSize = " + *cs + " is not a byte count");
    h.compressedSize = (long long)nums[0];
  }
  if (const std::string* b = get("binarydata"); b && lower(*b) != "true")
    fail("ASCII MetaImage data (BinaryData = False) is not supported");

  glm::dvec3 spacing(1.0);
  const std::string* sp = get("elementspacing");
  if (!sp) sp = get("elementsize");
  if (sp) {
    if (!parseNumbers(*sp, nums) || int(nums.size()) != ndims) fail("ElementSpacing = " + *sp + " does not have NDims numbers");
    for (int a = 0; a < ndims; ++a) {
      if (!std::isfinite(nums[a]) || !(nums[a] > 0.0))
        fail("ElementSpacing = " + *sp + ": voxel spacing must be positive");
      spacing[a] = nums[a];
    }
  }
  glm::dvec3 origin(0.0);
  const std::string* off = get("offset");
  if (!off) off = get("position");
  if (!off) off = get("origin");
  if (off) {
    if (!parseNumbers(*off, nums) || int(nums.size()) != ndims) fail("Offset = " + *off + " does not have NDims numbers");
    for (int a = 0; a < ndims; ++a) {
      if (!std::isfinite(nums[a])) fail("Offset = " + *off + " is not finite");
      origin[a] = nums[a];
    }
  }
  glm::dmat3 dir(1.0);
  const std::string* tm = get("transformmatrix");
  if (!tm) tm = get("rotation");
  if (!tm) tm = get("orientation");
  if (tm) {
    if (!parseNumbers(*tm, nums) || int(nums.size()) != ndims * ndims)
      fail("TransformMatrix = " + *tm + " does not have NDims^2 numbers");
    // Stored axis by axis: entries [a*n, a*n+n) are the direction of voxel axis a.
    for (int a = 0; a < ndims; ++a)
      for (int r = 0; r < ndims; ++r) {
        if (!std::isfinite(nums[a * ndims + r])) fail("TransformMatrix is not finite");
        dir[a][r] = nums[a * ndims + r];
      }
  }
  if (ndims == 2) dir[2] = glm::dvec3(0, 0, 1);
  for (int a = 0; a < 3; ++a) {
    if (glm::length(dir[a]) == 0.0) fail("TransformMatrix axis " + std::to_string(a) + " is zero");
    h.voxelToWorld[a] = glm::dvec4(glm::normalize(dir[a]) * spacing[a], 0.0);
  }
  h.voxelToWorld[3] = glm::dvec4(origin, 1.0);
  if (const std::string* ao = get("anatomicalorientation")) h.anatomicalOrientation = *ao;

  const std::string& df = require("elementdatafile", "ElementDataFile");
  if (df == "LOCAL" || df == "Local" || df == "local") {
    h.dataOffset = pos;
  } else if (lower(df) == "local") {
    // MetaIO takes only these three spellings; any other is a file name to it, and reading a
    // missing one leaks inside vtkMetaImageReader 9.1 (found by fuzz_volume_file).
    fail("ElementDataFile = " + df + ": for data in this file write LOCAL (MetaIO reads '" + df +
         "' as a file name)");
  } else {
    std::istringstream w(df);
    std::string first, extra;
    w >> first >> extra;
    if (first == "LIST" || !extra.empty())
      fail("data split over several files ('ElementDataFile = " + df + "') is not supported");
    fs::path p(first);
    h.dataFile = p.is_absolute() ? p : file.parent_path() / p;
    if (const std::string* hs = get("headersize")) {
      if (!parseNumbers(*hs, nums) || nums.size() != 1) fail("HeaderSize = " + *hs + " is not a number");
      h.headerSize = (long long)nums[0];
    }
  }
  return h;
}

std::string itkOrientationCode(const glm::dmat4& m) {
  // ITK names each axis by the side it starts from: +x (towards L) is 'R', +y (P) is 'A',
  // +z (S) is 'I'.
  std::string code;
  for (int a = 0; a < 3; ++a) {
    const glm::dvec3 d(m[a]);
    int big = 0;
    for (int r = 1; r < 3; ++r)
      if (std::abs(d[r]) > std::abs(d[big])) big = r;
    const bool pos = d[big] > 0;
    code += big == 0 ? (pos ? 'R' : 'L') : big == 1 ? (pos ? 'A' : 'P') : (pos ? 'I' : 'S');
  }
  return code;
}

}  // namespace easel::io
