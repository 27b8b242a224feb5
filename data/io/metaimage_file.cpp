// MetaImage (.mha with LOCAL data, .mhd with a detached data file): uncompressed voxels through
// vtkMetaImageReader, compressed ones inflated here; the geometry comes from Easel's header
// parse either way (metaimage_header.h says why).
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <zlib.h>

#include <vtkByteSwap.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include "data/error.h"
#include "data/io/file_checks.h"
#include "data/io/metaimage_header.h"
#include "data/io/volume_formats.h"
#include "data/io/vtk_image_convert.h"
#include "data/io/vtk_messages.h"

namespace easel::io {

namespace fs = std::filesystem;

namespace {

std::string oppositeCode(std::string code) {
  for (char& c : code) {
    switch (c) {
      case 'R': c = 'L'; break;
      case 'L': c = 'R'; break;
      case 'A': c = 'P'; break;
      case 'P': c = 'A'; break;
      case 'I': c = 'S'; break;
      case 'S': c = 'I'; break;
      default: break;
    }
  }
  return code;
}

// Inflates the compressed data from `offset`; throws unless it is one complete zlib (or gzip)
// stream of exactly `expected` bytes.
std::vector<unsigned char> inflateAll(const fs::path& file, std::uintmax_t offset, std::size_t expected,
                                      const fs::path& named) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(std::streamoff(offset));
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) throw InputError(named.string(), "zlib initialisation failed");
  std::vector<unsigned char> input(1 << 16), output(expected + 1);
  z.next_out = output.data();
  z.avail_out = uInt(std::min<std::size_t>(output.size(), 1u << 30));
  int rc = Z_OK;
  while (rc != Z_STREAM_END) {
    if (z.avail_in == 0) {
      in.read(reinterpret_cast<char*>(input.data()), std::streamsize(input.size()));
      z.avail_in = uInt(in.gcount());
      z.next_in = input.data();
      if (z.avail_in == 0) break;
    }
    if (z.avail_out == 0) {
      const std::size_t done = std::size_t(z.next_out - output.data());
      if (done >= output.size()) break;  // more data than declared
      z.avail_out = uInt(std::min<std::size_t>(output.size() - done, 1u << 30));
    }
    rc = inflate(&z, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) break;
  }
  const std::size_t produced = std::size_t(z.next_out - output.data());
  inflateEnd(&z);
  if (rc != Z_STREAM_END || produced != expected) {
    std::ostringstream m;
    m << "compressed MetaImage data is " << (rc == Z_STREAM_END ? "the wrong size" : "truncated or corrupt")
      << ": it inflates to " << (produced > expected ? "more than " : "") << std::min(produced, expected)
      << " of the " << expected << " bytes the header declares";
    throw InputError(named.string(), m.str());
  }
  output.resize(expected);
  return output;
}

int vtkTypeOf(const std::string& elementType) {
  std::string t = elementType;
  if (t.ends_with("_ARRAY")) t.resize(t.size() - 6);
  if (t == "MET_CHAR") return VTK_SIGNED_CHAR;
  if (t == "MET_UCHAR") return VTK_UNSIGNED_CHAR;
  if (t == "MET_SHORT") return VTK_SHORT;
  if (t == "MET_USHORT") return VTK_UNSIGNED_SHORT;
  if (t == "MET_INT" || t == "MET_LONG") return VTK_INT;  // MetaIO's LONG is 4 bytes
  if (t == "MET_UINT" || t == "MET_ULONG") return VTK_UNSIGNED_INT;
  if (t == "MET_LONG_LONG") return VTK_LONG_LONG;
  if (t == "MET_ULONG_LONG") return VTK_UNSIGNED_LONG_LONG;
  if (t == "MET_FLOAT") return VTK_FLOAT;
  return VTK_DOUBLE;
}

// Compressed data, decoded here rather than by vtkMetaImageReader (see metaimage_header.h).
Volume readCompressed(const MetaImageHeader& h, const fs::path& dataPath, const fs::path& path) {
  const std::uintmax_t offset =
      h.dataFile.empty() ? h.dataOffset : std::uintmax_t(std::max<long long>(0, h.headerSize));
  const std::size_t values = std::size_t(h.dims[0] * h.dims[1] * h.dims[2]) * std::size_t(h.components);
  std::vector<unsigned char> bytes = inflateAll(dataPath, offset, values * std::size_t(h.bytesPerValue), path);
  if (h.bigEndian && h.bytesPerValue > 1)
    vtkByteSwap::SwapVoidRange(bytes.data(), vtkIdType(values), h.bytesPerValue);
  vtkSmartPointer<vtkDataArray> array;
  array.TakeReference(vtkDataArray::CreateDataArray(vtkTypeOf(h.elementType)));
  array->SetNumberOfComponents(h.components);
  array->SetNumberOfTuples(vtkIdType(values / std::size_t(h.components)));
  std::memcpy(array->GetVoidPointer(0), bytes.data(), bytes.size());
  vtkNew<vtkImageData> image;
  image->SetDimensions(int(h.dims[0]), int(h.dims[1]), int(h.dims[2]));
  image->GetPointData()->SetScalars(array);
  return voxelsFromVtkImage(image, path);
}

}  // namespace

Volume readMetaImage(const fs::path& path) {
  const std::uintmax_t fileSize = requireReadableFile(path, "MetaImage file");
  const MetaImageHeader h = parseMetaImageHeader(readFilePrefix(path, 1 << 16), path);
  checkDeclaredSize(path, h.dims, h.components, h.bytesPerValue);

  // Uncompressed data has a known size; compressed data only when CompressedDataSize is given.
  fs::path dataPath = path;
  double available = double(fileSize) - double(h.dataOffset);
  if (!h.dataFile.empty()) {
    dataPath = h.dataFile;
    try {
      available = double(requireReadableFile(dataPath, "MetaImage data file"));
    } catch (const InputError& e) {
      throw InputError(path.string(), std::string("detached data file: ") + e.what());
    }
    if (h.headerSize > 0) available -= double(h.headerSize);
  }
  const double rawBytes = double(h.dims[0]) * h.dims[1] * h.dims[2] * h.components * h.bytesPerValue;
  const double needed = h.compressed ? double(h.compressedSize) : rawBytes;
  if (available <= 0.0 || (needed > 0 && available < needed)) {
    std::ostringstream m;
    m << "truncated: the MetaImage header declares " << h.dims[0] << "x" << h.dims[1] << "x" << h.dims[2]
      << " x " << h.components << " " << h.elementType << " values";
    if (needed > 0) m << " (" << needed << (h.compressed ? " compressed" : "") << " bytes)";
    m << ", " << dataPath.string() << " holds " << std::max(0.0, available) << " bytes of data";
    throw InputError(path.string(), m.str());
  }

  Volume v;
  VtkMessages messages;
  if (h.compressed) {
    v = readCompressed(h, dataPath, path);
  } else {
    vtkNew<vtkMetaImageReader> reader;
    reader->SetFileName(path.c_str());
    vtkImageData* image = updateImageReader(reader, messages, path, "vtkMetaImageReader");
    v = voxelsFromVtkImage(image, path);
  }
  if (v.dims()[0] != h.dims[0] || v.dims()[1] != h.dims[1] || v.dims()[2] != h.dims[2] ||
      v.components() != h.components)
    throw InputError(path.string(), "vtkMetaImageReader produced a different grid than the header declares");
  v.voxelToWorld = h.voxelToWorld;
  requireValidGeometry(v.voxelToWorld, path);
  v.frameNote = "LPS";
  if (!h.anatomicalOrientation.empty()) {
    const std::string code = itkOrientationCode(h.voxelToWorld);
    if (h.anatomicalOrientation != code && h.anatomicalOrientation != oppositeCode(code))
      v.warnings.push_back(path.string() + ": AnatomicalOrientation " + h.anatomicalOrientation +
                           " does not match the TransformMatrix (" + code +
                           "); the TransformMatrix is used");
  }
  for (const std::string& w : messages.warnings()) v.warnings.push_back(path.string() + ": " + w);
  return v;
}

}  // namespace easel::io
