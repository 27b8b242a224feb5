#include "tests/data/io/io_test_util.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>

#include "data/error.h"
#include "data/io/load_volume.h"
#include <unistd.h>
#include <zlib.h>

namespace easel::test {

namespace fs = std::filesystem;

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("easel-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  // Permission tests may leave a locked sub-folder; unlock before removing.
  for (auto it = fs::recursive_directory_iterator(path_, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(path_, ec);
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void expectLoadRefused(const TempDir& dir, const std::string& name, const std::string& text,
                       const std::string& part) {
  writeBytes(dir / name, text);
  try {
    loadVolume(dir / name);
    ADD_FAILURE() << name << " accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), (dir / name).string());
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void truncateFile(const fs::path& path, std::uintmax_t size) { fs::resize_file(path, size); }

namespace {
std::string deflateWith(const std::string& raw, int windowBits) {
  z_stream z{};
  if (deflateInit2(&z, 6, Z_DEFLATED, windowBits, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("deflateInit2 failed");
  std::string out(deflateBound(&z, uLong(raw.size())) + 64, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
  z.avail_in = uInt(raw.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("deflate failed");
  return out;
}
}  // namespace

std::string gzipBytes(const std::string& raw) { return deflateWith(raw, 15 + 16); }
std::string zlibBytes(const std::string& raw) { return deflateWith(raw, 15); }

::testing::AssertionResult voxelsAtFileWorld(const Volume& v, const std::array<int, 3>& fileDims,
                                             const glm::dmat4& fileIndexToWorld, double tol) {
  const std::size_t n = std::size_t(fileDims[0]) * fileDims[1] * fileDims[2];
  if (v.voxelCount() != n)
    return ::testing::AssertionFailure() << "volume has " << v.voxelCount() << " voxels, file " << n;
  std::vector<bool> seen(n, false);
  double worst = 0.0;
  std::string worstText;
  for (int k = 0; k < v.dims()[2]; ++k)
    for (int j = 0; j < v.dims()[1]; ++j)
      for (int i = 0; i < v.dims()[0]; ++i) {
        const double code = v.stored(i, j, k);
        if (code < 0 || code >= double(n) || code != std::floor(code))
          return ::testing::AssertionFailure() << "voxel (" << i << "," << j << "," << k << ") holds " << code
                                               << ", not a file voxel code";
        const auto c = std::size_t(code);
        if (seen[c]) return ::testing::AssertionFailure() << "code " << c << " appears twice";
        seen[c] = true;
        const int fi = int(c % fileDims[0]);
        const int fj = int((c / fileDims[0]) % fileDims[1]);
        const int fk = int(c / (std::size_t(fileDims[0]) * fileDims[1]));
        const glm::dvec3 expected(fileIndexToWorld * glm::dvec4(fi, fj, fk, 1.0));
        const glm::dvec3 actual(v.voxelToWorld * glm::dvec4(i, j, k, 1.0));
        const double err = glm::length(expected - actual);
        if (err > worst) {
          worst = err;
          std::ostringstream s;
          s << "file voxel (" << fi << "," << fj << "," << fk << ") loaded at (" << i << "," << j << "," << k
            << ") -> world (" << actual.x << "," << actual.y << "," << actual.z << "), expected (" << expected.x
            << "," << expected.y << "," << expected.z << ")";
          worstText = s.str();
        }
      }
  if (worst > tol) return ::testing::AssertionFailure() << "off by " << worst << " mm: " << worstText;
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult matricesNear(const glm::dmat4& a, const glm::dmat4& b, double tol) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!(std::abs(a[c][r] - b[c][r]) <= tol)) {
        std::ostringstream s;
        s << "entry [row " << r << ", col " << c << "] is " << a[c][r] << ", expected " << b[c][r]
          << "\nactual rows:";
        for (int rr = 0; rr < 4; ++rr)
          s << "\n  " << a[0][rr] << " " << a[1][rr] << " " << a[2][rr] << " " << a[3][rr];
        return ::testing::AssertionFailure() << s.str();
      }
  return ::testing::AssertionSuccess();
}

glm::dmat4 affine(const glm::dmat3& l, const glm::dvec3& t) {
  glm::dmat4 m(l);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

namespace {
template <class T>
void put(std::string& h, std::size_t offset, T value) {
  std::memcpy(h.data() + offset, &value, sizeof(T));
}
}  // namespace

std::string niftiBytes(const NiftiSpec& s) {
  std::string h(352, '\0');  // 348-byte header + 4-byte empty extension flag
  put<int>(h, 0, 348);
  const short dim[8] = {s.dim0, short(s.dims[0]), short(s.dims[1]), short(s.dims[2]), s.dim4, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put<short>(h, 40 + 2 * i, dim[i]);
  put<short>(h, 70, s.datatype);
  put<short>(h, 72, s.bitpix);
  for (int i = 0; i < 4; ++i) put<float>(h, 76 + 4 * i, s.pixdim[i]);
  put<float>(h, 108, 352.0f);  // vox_offset
  put<float>(h, 112, s.sclSlope);
  put<float>(h, 116, s.sclInter);
  put<char>(h, 123, 2);  // xyzt_units: mm
  put<short>(h, 252, s.qformCode);
  put<short>(h, 254, s.sformCode);
  for (int i = 0; i < 3; ++i) put<float>(h, 256 + 4 * i, s.quatern[i]);
  for (int i = 0; i < 3; ++i) put<float>(h, 268 + 4 * i, s.qoffset[i]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) put<float>(h, 280 + 16 * r + 4 * c, s.srow[r][c]);
  std::memcpy(h.data() + 344, "n+1\0", 4);
  return h + s.voxels;
}

}  // namespace easel::test
