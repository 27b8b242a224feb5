// loadTrx: the TRX entries located and checked against header.json (names, dtypes, byte
// counts, offsets) before positions are decoded and converted from RAS to LPS.
#include "data/io/trx_file.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <optional>

#include "data/error.h"
#include "data/host_memory.h"
#include "data/io/trx_entries.h"
#include "data/io/trx_header.h"
#include "data/json/json_fields.h"

namespace easel {

namespace fs = std::filesystem;

static_assert(std::endian::native == std::endian::little, "TRX data is little-endian");

namespace {

constexpr std::uint64_t kMaxHeaderBytes = 1 << 20;

struct TypedEntry {
  std::string name;   // "positions.3.float32"
  std::string dtype;  // "float32"
  int bytes = 0;      // per value
};

// The one top-level entry named <stem>.<...>; nullopt when there is none.
std::optional<std::string> uniqueEntry(const io::TrxEntries& entries, const std::string& stem) {
  std::optional<std::string> found;
  for (const std::string& name : entries.topLevelNames()) {
    if (name.rfind(stem + ".", 0) != 0) continue;
    if (found)
      throw InputError(entries.path().string(),
                       "has two " + stem + " entries: '" + *found + "' and '" + name + "'");
    found = name;
  }
  return found;
}

int dtypeBytes(const std::string& dtype, std::initializer_list<std::pair<const char*, int>> known) {
  for (const auto& [name, bytes] : known)
    if (dtype == name) return bytes;
  return 0;
}

TypedEntry positionsEntry(const io::TrxEntries& entries) {
  const std::string path = entries.path().string();
  const std::optional<std::string> name = uniqueEntry(entries, "positions");
  if (!name)
    throw InputError(path,
                     "has no positions entry (expected positions.3.<float16|float32|float64>)");
  const std::string rest = name->substr(std::string("positions.").size());
  if (rest.rfind("3.", 0) != 0)
    throw InputError(path,
                     "'" + *name + "': positions must have 3 components (positions.3.<dtype>)");
  TypedEntry e{*name, rest.substr(2), 0};
  e.bytes = dtypeBytes(e.dtype, {{"float16", 2}, {"float32", 4}, {"float64", 8}});
  if (!e.bytes)
    throw InputError(path, "'" + *name + "': unknown positions dtype '" + e.dtype +
                               "' (supported: float16, float32, float64)");
  return e;
}

TypedEntry offsetsEntry(const io::TrxEntries& entries) {
  const std::string path = entries.path().string();
  const std::optional<std::string> name = uniqueEntry(entries, "offsets");
  if (!name) throw InputError(path, "has no offsets entry (expected offsets.<uint32|uint64>)");
  TypedEntry e{*name, name->substr(std::string("offsets.").size()), 0};
  e.bytes = dtypeBytes(e.dtype, {{"uint32", 4}, {"uint64", 8}});
  if (!e.bytes)
    throw InputError(path, "'" + *name + "': unknown offsets dtype '" + e.dtype +
                               "' (supported: uint32, uint64)");
  return e;
}

float halfToFloat(std::uint16_t h) {
  const std::uint32_t sign = std::uint32_t(h & 0x8000u) << 16;
  const std::uint32_t exponent = (h >> 10) & 0x1fu;
  std::uint32_t mantissa = h & 0x3ffu;
  std::uint32_t bits;
  if (exponent == 0x1f) {
    bits = sign | 0x7f800000u | (mantissa << 13);  // Inf, NaN
  } else if (exponent != 0) {
    bits = sign | ((exponent + 112u) << 23) | (mantissa << 13);
  } else if (mantissa == 0) {
    bits = sign;
  } else {  // subnormal: normalise
    int e = -1;
    do {
      ++e;
      mantissa <<= 1;
    } while (!(mantissa & 0x400u));
    bits = sign | (std::uint32_t(112 - e) << 23) | ((mantissa & 0x3ffu) << 13);
  }
  return std::bit_cast<float>(bits);
}

double valueAt(const std::string& bytes, std::size_t index, const TypedEntry& e) {
  const char* p = bytes.data() + index * std::size_t(e.bytes);
  if (e.bytes == 2) {
    std::uint16_t h;
    std::memcpy(&h, p, 2);
    return halfToFloat(h);
  }
  if (e.bytes == 4) {
    float f;
    std::memcpy(&f, p, 4);
    return f;
  }
  double d;
  std::memcpy(&d, p, 8);
  return d;
}

std::uint64_t offsetAt(const std::string& bytes, std::size_t index, int width) {
  if (width == 4) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + index * 4, 4);
    return v;
  }
  std::uint64_t v;
  std::memcpy(&v, bytes.data() + index * 8, 8);
  return v;
}

// Streamline start indices (NB_STREAMLINES + 1 of them, the last NB_VERTICES), checked.
std::vector<std::uint64_t> readOffsets(const io::TrxEntries& entries, const TypedEntry& e,
                                       const io::TrxHeader& h) {
  const std::string path = entries.path().string();
  const std::uint64_t n = std::uint64_t(h.streamlines);
  const std::uint64_t have = *entries.size(e.name);
  const std::uint64_t width = std::uint64_t(e.bytes);
  if (have != n * width && have != (n + 1) * width)
    throw InputError(path, e.name + ": has " + std::to_string(have) + " bytes; NB_STREAMLINES " +
                               std::to_string(n) + " needs " + std::to_string(n * width) + " (or " +
                               std::to_string((n + 1) * width) + " with the end sentinel)");
  requireHostMemory(path + ": TRX offsets", double(have) + double(n + 1) * 8.0);
  const std::string bytes = entries.read(e.name);
  const std::size_t count = std::size_t(have / width);
  std::vector<std::uint64_t> offsets(std::size_t(n) + 1);
  for (std::size_t i = 0; i < count; ++i) offsets[i] = offsetAt(bytes, i, e.bytes);
  const std::uint64_t nv = std::uint64_t(h.vertices);
  if (count == n + 1 && offsets[n] != nv)
    throw InputError(path, e.name + ": the last offset (the end sentinel) is " +
                               std::to_string(offsets[n]) + ", expected NB_VERTICES " +
                               std::to_string(nv));
  offsets[n] = nv;
  if (n > 0 && offsets[0] != 0)
    throw InputError(path, e.name + ": the first streamline starts at vertex " +
                               std::to_string(offsets[0]) + ", expected 0");
  for (std::size_t i = 0; i < n; ++i) {
    if (offsets[i] > nv)
      throw InputError(path, e.name + ": streamline " + std::to_string(i) + " starts at vertex " +
                                 std::to_string(offsets[i]) + ", beyond NB_VERTICES " +
                                 std::to_string(nv));
    if (offsets[i + 1] < offsets[i])
      throw InputError(path, e.name + ": offsets decrease at streamline " + std::to_string(i + 1) +
                                 " (" + std::to_string(offsets[i]) + " then " +
                                 std::to_string(offsets[i + 1]) + ")");
  }
  return offsets;
}

}  // namespace

Mesh loadTrx(const fs::path& path) {
  const io::TrxEntries entries(path);
  const std::string where = path.string();

  const std::optional<std::uint64_t> headerBytes = entries.size("header.json");
  if (!headerBytes) throw InputError(where, "has no header.json");
  if (*headerBytes > kMaxHeaderBytes)
    throw InputError(where, "header.json: " + std::to_string(*headerBytes) +
                                " bytes, more than a TRX header's 1 MiB limit");
  const io::TrxHeader header = io::parseTrxHeader(entries.read("header.json"), where);
  if (header.streamlines == 0) throw InputError(where, "has no streamlines (NB_STREAMLINES is 0)");
  if (header.vertices == 0) throw InputError(where, "has no vertices (NB_VERTICES is 0)");

  const TypedEntry pos = positionsEntry(entries);
  const TypedEntry off = offsetsEntry(entries);
  const std::uint64_t nv = std::uint64_t(header.vertices);
  const std::uint64_t expected = nv * 3u * std::uint64_t(pos.bytes);
  const std::uint64_t have = *entries.size(pos.name);
  if (have != expected)
    throw InputError(where, pos.name + ": has " + std::to_string(have) + " bytes; NB_VERTICES " +
                                std::to_string(nv) + " x 3 x " + std::to_string(pos.bytes) +
                                " needs " + std::to_string(expected));

  const std::vector<std::uint64_t> offsets = readOffsets(entries, off, header);

  requireHostMemory(where + ": TRX positions and streamlines",
                    double(expected) + double(nv) * (sizeof(glm::vec3) + sizeof(std::uint32_t)) +
                        double(header.streamlines) * sizeof(std::vector<std::uint32_t>));
  Mesh mesh;
  mesh.source = where;
  {
    const std::string bytes = entries.read(pos.name);
    mesh.positions.resize(std::size_t(nv));
    for (std::size_t i = 0; i < nv; ++i) {
      double p[3];
      for (int c = 0; c < 3; ++c) p[c] = valueAt(bytes, 3 * i + std::size_t(c), pos);
      const glm::vec3 lps(-float(p[0]), -float(p[1]), float(p[2]));  // RAS -> LPS
      if (!std::isfinite(lps.x) || !std::isfinite(lps.y) || !std::isfinite(lps.z))
        throw InputError(where, pos.name + ": vertex " + std::to_string(i) + " (" +
                                    formatNumber(p[0]) + ", " + formatNumber(p[1]) + ", " +
                                    formatNumber(p[2]) +
                                    ") has a coordinate that is not a finite float32");
      mesh.positions[i] = lps;
    }
  }
  mesh.polylines.resize(std::size_t(header.streamlines));
  for (std::size_t s = 0; s < mesh.polylines.size(); ++s) {
    std::vector<std::uint32_t>& line = mesh.polylines[s];
    line.reserve(std::size_t(offsets[s + 1] - offsets[s]));
    for (std::uint64_t v = offsets[s]; v < offsets[s + 1]; ++v) line.push_back(std::uint32_t(v));
  }
  return mesh;
}

}  // namespace easel
