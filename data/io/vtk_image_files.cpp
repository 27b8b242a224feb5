// VTK's own image formats: XML ImageData (.vti, which carries a direction matrix) and legacy
// structured points (.vtk, which in VTK 9.1 has origin and spacing only).
#include <vtkNew.h>
#include <vtkStructuredPointsReader.h>
#include <vtkXMLImageDataReader.h>

#include "data/error.h"
#include "data/io/file_checks.h"
#include "data/io/legacy_vtk_check.h"
#include "data/io/volume_formats.h"
#include "data/io/vtk_image_convert.h"
#include "data/io/vtk_messages.h"
#include "data/io/vtk_xml_check.h"

namespace easel::io {

namespace fs = std::filesystem;

namespace {

Volume finish(vtkImageData* image, const VtkMessages& messages, const fs::path& path) {
  Volume v = voxelsFromVtkImage(image, path);
  v.voxelToWorld = vtkImageVoxelToWorld(image, path);
  for (const std::string& w : messages.warnings()) v.warnings.push_back(path.string() + ": " + w);
  return v;
}

}  // namespace

Volume readVtkXmlImage(const fs::path& path) {
  requireReadableFile(path, "VTK XML image file");
  validateVtkXml(path, VtkXmlKind::ImageData);
  VtkMessages messages;
  vtkNew<vtkXMLImageDataReader> reader;
  messages.watch(reader);
  if (!reader->CanReadFile(path.c_str()))
    throw InputError(path.string(), "is not a VTK XML ImageData file (no <VTKFile type=\"ImageData\"> header)");
  reader->SetFileName(path.c_str());
  vtkImageData* image = updateImageReader(reader, messages, path, "vtkXMLImageDataReader");
  return finish(image, messages, path);
}

Volume readVtkLegacyImage(const fs::path& path) {
  requireReadableFile(path, "legacy VTK file");
  VtkMessages messages;
  vtkNew<vtkStructuredPointsReader> reader;
  messages.watch(reader);
  reader->SetFileName(path.c_str());
  if (!reader->IsFileStructuredPoints()) {
    messages.throwIfErrors(path, "vtkStructuredPointsReader");
    if (reader->IsFilePolyData())
      throw InputError(path.string(), "holds polygonal data (a mesh), not an image volume; load it as a mesh");
    throw InputError(path.string(), "is not a legacy VTK STRUCTURED_POINTS file");
  }
  validateLegacyStructuredPoints(path);
  vtkImageData* image = updateImageReader(reader, messages, path, "vtkStructuredPointsReader");
  return finish(image, messages, path);
}

}  // namespace easel::io
