#include "classify/vessel_shift_cache.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "classify/fnv_hash.h"
#include "data/error.h"
#include "data/file_replace.h"

namespace easel {

namespace fs = std::filesystem;

namespace {
constexpr char kMagic[8] = {'E', 'S', 'L', 'S', 'H', 'F', 'T', '1'};

// The file layout: magic, key, dims (3 int32), voxelToWorld (16 double), count (uint64),
// checksum of the payload (uint64), payload (count float32). Native byte order: a cache is
// read back by the machine that wrote it.
struct Header {
  char magic[8];
  std::uint64_t key;
  std::int32_t dims[3];
  std::int32_t pad;
  double voxelToWorld[16];
  std::uint64_t count;
  std::uint64_t checksum;
};

std::uint64_t checksumOf(const std::vector<float>& v) {
  Fnv f;
  f.bytes(v.data(), v.size() * sizeof(float));
  return f.result();
}
}  // namespace

fs::path cacheDirectory() {
  if (const char* d = std::getenv("EASEL_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "easel";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "easel";
  return fs::temp_directory_path() / "easel-cache";
}

std::uint64_t vesselShiftKey(const Volume& v, const Widget& w, const VesselTuning& t) {
  Fnv f;
  f.text("vessel-shift v1");
  hashVolume(f, v);
  f.value(w.shape);
  f.value(w.p);
  for (const OpacityPoint& p : w.opacityPoints) f.value(p);
  for (double x : {t.shiftMin, t.shiftMax, t.step, t.coarseStep, t.maxDiameter, t.extend, t.smooth,
                   t.weightQuantile, t.weight.sigma1, t.weight.alpha1, t.weight.alpha2,
                   t.weight.gamma, t.weight.alpha})
    f.value(x);
  f.value(t.downsample);
  f.value(t.weight.scales);
  f.value(t.weight.measure);
  f.value(t.weight.polarity);
  return f.result();
}

std::optional<ScalarGrid> readShiftCache(const fs::path& file, std::uint64_t key,
                                         std::string* why) {
  auto miss = [&](const std::string& w) -> std::optional<ScalarGrid> {
    if (why) *why = w;
    return std::nullopt;
  };
  std::ifstream in(file, std::ios::binary);
  if (!in) return miss("missing");
  Header h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h)) return miss("truncated header");
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) return miss("not a shift cache file");
  if (h.key != key) return miss("key mismatch (other data or settings)");
  for (int a = 0; a < 3; ++a)
    if (h.dims[a] < 1 || h.dims[a] > 65536) return miss("absurd dimensions");
  const std::uint64_t expected =
      std::uint64_t(h.dims[0]) * std::uint64_t(h.dims[1]) * std::uint64_t(h.dims[2]);
  if (h.count != expected) return miss("count does not match the dimensions");
  glm::dmat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = h.voxelToWorld[c * 4 + r];
  ScalarGrid g = makeGrid({h.dims[0], h.dims[1], h.dims[2]}, m);
  if (!in.read(reinterpret_cast<char*>(g.v.data()), std::streamsize(g.v.size() * sizeof(float))))
    return miss("truncated payload");
  if (checksumOf(g.v) != h.checksum) return miss("checksum mismatch");
  if (why) why->clear();
  return g;
}

void writeShiftCache(const fs::path& file, std::uint64_t key, const ScalarGrid& g) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec)
    throw InputError(file.parent_path().string(),
                     "cannot create the cache folder: " + ec.message());
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.key = key;
  for (int a = 0; a < 3; ++a) h.dims[a] = g.dims[a];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) h.voxelToWorld[c * 4 + r] = g.voxelToWorld[c][r];
  h.count = g.v.size();
  h.checksum = checksumOf(g.v);
  ec = replaceFile(file, "", [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.write(reinterpret_cast<const char*>(g.v.data()),
              std::streamsize(g.v.size() * sizeof(float)));
    if (!out.flush()) throw InputError(file.string(), "cannot write the shift cache");
  });
  if (ec) throw InputError(file.string(), "cannot replace the shift cache: " + ec.message());
}

ScalarGrid cachedVesselShifts(const Volume& volume, const Widget& w, const VesselTuning& tuning,
                              const std::string& where, const Progress& progress,
                              ShiftCacheReport* report, VesselShiftStats* stats) {
  tuning.validate(where);
  const std::uint64_t key = vesselShiftKey(volume, w, tuning);
  std::ostringstream name;
  name << "vessel-shift-" << std::hex << key << ".bin";
  ShiftCacheReport r;
  r.file = cacheDirectory() / name.str();
  if (auto cached = readShiftCache(r.file, key, &r.miss)) {
    r.hit = true;
    if (report) *report = r;
    return std::move(*cached);
  }
  VesselShiftField field = tuneVesselShifts(volume, w, tuning, where, progress);
  if (stats) *stats = field.stats;
  try {
    writeShiftCache(r.file, key, field.shift);
  } catch (const Error& e) {
    r.writeError = e.what();
  }
  if (report) *report = r;
  return std::move(field.shift);
}

}  // namespace easel
