// NRRD (.nrrd attached, .nhdr detached) through a vtkNrrdReader whose layout guesses are replaced
// by Easel's own header parse (nrrd_header.h explains what VTK 9.1 gets wrong).
#include <sstream>

#include <vtkCharArray.h>
#include <vtkImageData.h>
#include <vtkNrrdReader.h>
#include <vtkObjectFactory.h>
#include <vtkSmartPointer.h>

#include "data/error.h"
#include "data/io/file_checks.h"
#include "data/io/nrrd_header.h"
#include "data/io/volume_formats.h"
#include "data/io/vtk_image_convert.h"
#include "data/io/vtk_messages.h"

namespace easel::io {

namespace fs = std::filesystem;

namespace {

// vtkNrrdReader with the header's axis layout imposed after VTK parsed it: no vector-axis
// guessing, no LAS row flip (Easel applies the frame), data offset exact.
class LayoutNrrdReader : public vtkNrrdReader {
 public:
  static LayoutNrrdReader* New();
  vtkTypeMacro(LayoutNrrdReader, vtkNrrdReader)
  void setLayout(const NrrdHeader* layout) { layout_ = layout; }

 protected:
  LayoutNrrdReader() = default;
  int ReadHeader(vtkCharArray* headerBuffer) override {
    if (!vtkNrrdReader::ReadHeader(headerBuffer)) return 0;
    if (!layout_) return 1;
    const auto& d = layout_->dims;
    this->NumberOfScalarComponents = layout_->components;
    this->FileDimensionality = d[2] > 1 ? 3 : 2;
    this->SetDataExtent(0, int(d[0] - 1), 0, int(d[1] - 1), 0, int(d[2] - 1));
    this->SetDataSpacing(1.0, 1.0, 1.0);
    this->SetDataOrigin(0.0, 0.0, 0.0);
    this->FileLowerLeft = 1;
    this->SetHeaderSize(layout_->dataFile.empty() ? layout_->dataOffset : 0);
    return 1;
  }

 private:
  const NrrdHeader* layout_ = nullptr;
};
vtkStandardNewMacro(LayoutNrrdReader);

}  // namespace

Volume readNrrd(const fs::path& path) {
  const std::uintmax_t fileSize = requireReadableFile(path, "NRRD file");
  // Headers are a few hundred bytes; 1 MiB leaves room for long comment blocks.
  const NrrdHeader h = parseNrrdHeader(readFilePrefix(path, 1 << 20), path);
  if (h.encoding != "raw" && h.encoding != "gzip")
    throw InputError(path.string(), "NRRD encoding '" + h.encoding +
                                        "' is not supported (raw and gzip are; VTK 9.1 misreads ascii)");
  checkDeclaredSize(path, h.dims, h.components, h.bytesPerValue);

  const double dataBytes = double(h.dims[0]) * h.dims[1] * h.dims[2] * h.components * h.bytesPerValue;
  fs::path dataPath = path;
  std::uintmax_t available = fileSize - std::min<std::uintmax_t>(fileSize, h.dataOffset);
  if (!h.dataFile.empty()) {
    dataPath = h.dataFile;
    try {
      available = requireReadableFile(dataPath, "NRRD data file");
    } catch (const InputError& e) {
      throw InputError(path.string(), std::string("detached data file: ") + e.what());
    }
  } else if (available == 0) {
    throw InputError(path.string(), "truncated: the NRRD header is not followed by any voxel data");
  }
  std::vector<std::string> warnings = h.warnings;
  if (h.encoding == "raw") {
    std::ostringstream m;
    if (double(available) < dataBytes) {
      m << "truncated: the NRRD header declares " << h.dims[0] << "x" << h.dims[1] << "x" << h.dims[2]
        << " x " << h.components << " " << h.type << " values (" << dataBytes << " bytes), "
        << dataPath.string() << " holds " << available;
      throw InputError(path.string(), m.str());
    }
    if (double(available) > dataBytes && h.dataFile.empty()) {
      m << path.string() << ": " << (double(available) - dataBytes)
        << " bytes after the declared NRRD voxel data are ignored";
      warnings.push_back(m.str());
    }
  }

  VtkMessages messages;
  auto reader = vtkSmartPointer<LayoutNrrdReader>::New();
  reader->setLayout(&h);
  reader->SetFileName(path.c_str());
  vtkImageData* image = updateImageReader(reader, messages, path, "vtkNrrdReader");
  Volume v = voxelsFromVtkImage(image, path);
  if (v.dims()[0] != h.dims[0] || v.dims()[1] != h.dims[1] || v.dims()[2] != h.dims[2] ||
      v.components() != h.components)
    throw InputError(path.string(), "vtkNrrdReader produced a different grid than the header declares");
  v.voxelToWorld = h.voxelToWorld;
  requireValidGeometry(v.voxelToWorld, path);
  v.frameNote = h.frameNote;
  v.warnings.insert(v.warnings.end(), warnings.begin(), warnings.end());
  for (const std::string& w : messages.warnings()) v.warnings.push_back(path.string() + ": " + w);
  return v;
}

}  // namespace easel::io
