#include "tests/data/mesh_input/trx_test_writer.h"

#include <minizip/zip.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace easel::test {

namespace fs = std::filesystem;

namespace {

template <class T>
std::string rawBytes(const std::vector<T>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

}  // namespace

std::uint16_t floatToHalf(float f) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
  const std::uint16_t sign = std::uint16_t((bits >> 16) & 0x8000u);
  const int exponent = int((bits >> 23) & 0xffu);
  const std::uint32_t mantissa = bits & 0x7fffffu;
  if (exponent == 0xff) return std::uint16_t(sign | 0x7c00u | (mantissa ? 0x200u : 0u));
  if (exponent == 0 && mantissa == 0) return sign;
  const int e = exponent - 127 + 15;
  if (e >= 31) return std::uint16_t(sign | 0x7c00u);  // too large: infinity
  if (e <= 0) throw std::invalid_argument("floatToHalf: subnormal halves are not needed here");
  return std::uint16_t(sign | (e << 10) | (mantissa >> 13));
}

std::string floatBytes(const std::vector<float>& values) { return rawBytes(values); }

std::string trxHeader(long long vertices, long long streamlines) {
  return "{\"DIMENSIONS\": [20, 30, 40],\n"
         " \"VOXEL_TO_RASMM\": [[2, 0, 0, -20], [0, 2, 0, -30], [0, 0, 2, -40], [0, 0, 0, 1]],\n"
         " \"NB_VERTICES\": " +
         std::to_string(vertices) + ",\n \"NB_STREAMLINES\": " + std::to_string(streamlines) +
         "}\n";
}

TrxSample sampleTrx(TrxPositions positions, TrxOffsets offsets, bool sentinel) {
  TrxSample s;
  s.rasPositions = {{1, 2, 3},  {1.5f, 2, 3},     {2, 2.5f, 3}, {2, 3, 3.5f},   {-4, 0, 8},
                    {-4, 1, 8}, {10, -10, 0.25f}, {10, -9, 0},  {11, -9, -0.5f}};
  s.lineLengths = {4, 2, 3};
  std::vector<double> flat;
  for (const glm::vec3& p : s.rasPositions) flat.insert(flat.end(), {p.x, p.y, p.z});
  std::string positionBytes, positionName;
  switch (positions) {
    case TrxPositions::Float16: {
      std::vector<std::uint16_t> h;
      for (double v : flat) h.push_back(floatToHalf(float(v)));
      positionBytes = rawBytes(h);
      positionName = "positions.3.float16";
      break;
    }
    case TrxPositions::Float32:
      positionBytes = rawBytes(std::vector<float>(flat.begin(), flat.end()));
      positionName = "positions.3.float32";
      break;
    case TrxPositions::Float64:
      positionBytes = rawBytes(flat);
      positionName = "positions.3.float64";
      break;
  }
  std::vector<std::uint64_t> starts{0};
  for (std::uint32_t n : s.lineLengths) starts.push_back(starts.back() + n);
  if (!sentinel) starts.pop_back();
  std::string offsetBytes, offsetName;
  if (offsets == TrxOffsets::Uint32) {
    offsetBytes = rawBytes(std::vector<std::uint32_t>(starts.begin(), starts.end()));
    offsetName = "offsets.uint32";
  } else {
    offsetBytes = rawBytes(starts);
    offsetName = "offsets.uint64";
  }
  s.entries = {{"header.json", trxHeader(9, 3)},
               {positionName, positionBytes},
               {offsetName, offsetBytes},
               {"dps/", ""},
               {"dps/weight.float32", floatBytes({0.5f, 1.0f, 2.0f})},
               {"groups/", ""},
               {"groups/AF_L.uint32", rawBytes(std::vector<std::uint32_t>{0, 2})}};
  return s;
}

TrxFileEntry& entryNamed(std::vector<TrxFileEntry>& entries, const std::string& name) {
  for (TrxFileEntry& e : entries)
    if (e.name == name) return e;
  throw std::out_of_range("no TRX test entry " + name);
}

void removeEntry(std::vector<TrxFileEntry>& entries, const std::string& name) {
  std::erase_if(entries, [&](const TrxFileEntry& e) { return e.name == name; });
}

void writeTrxZip(const fs::path& path, const std::vector<TrxFileEntry>& entries, bool deflate) {
  zipFile zip = zipOpen64(path.c_str(), APPEND_STATUS_CREATE);
  if (!zip) throw std::runtime_error("zipOpen64 failed for " + path.string());
  for (const TrxFileEntry& e : entries) {
    zip_fileinfo info{};
    const bool folder = !e.name.empty() && e.name.back() == '/';
    int rc = zipOpenNewFileInZip64(zip, e.name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr,
                                   deflate && !folder ? Z_DEFLATED : 0,
                                   deflate ? Z_DEFAULT_COMPRESSION : 0, 0);
    if (rc == ZIP_OK && !e.bytes.empty())
      rc = zipWriteInFileInZip(zip, e.bytes.data(), unsigned(e.bytes.size()));
    if (rc == ZIP_OK) rc = zipCloseFileInZip(zip);
    if (rc != ZIP_OK) {
      zipClose(zip, nullptr);
      throw std::runtime_error("writing zip entry " + e.name + " failed");
    }
  }
  if (zipClose(zip, nullptr) != ZIP_OK) throw std::runtime_error("zipClose failed");
}

void writeTrxDirectory(const fs::path& path, const std::vector<TrxFileEntry>& entries) {
  fs::create_directories(path);
  for (const TrxFileEntry& e : entries) {
    if (!e.name.empty() && e.name.back() == '/') {
      fs::create_directories(path / e.name);
      continue;
    }
    fs::create_directories((path / e.name).parent_path());
    std::ofstream(path / e.name, std::ios::binary)
        .write(e.bytes.data(), std::streamsize(e.bytes.size()));
  }
}

}  // namespace easel::test
