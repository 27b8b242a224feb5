// loadMesh(): surface meshes and polylines through VTK's readers; polygons are triangulated,
// lines kept as polylines, point normals taken when the file has them.
#include <cmath>
#include <limits>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include "data/error.h"
#include "data/io/file_checks.h"
#include "data/io/load_volume.h"
#include "data/io/legacy_vtk_check.h"
#include "data/io/mesh_file_checks.h"
#include "data/io/trx_file.h"
#include "data/io/vtk_messages.h"
#include "data/io/vtk_xml_check.h"

namespace easel {

namespace fs = std::filesystem;

namespace {

vtkSmartPointer<vtkAlgorithm> makeReader(const fs::path& path, const std::string& ext) {
  const std::string name = path.string();
  if (ext == ".stl") {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    // Merging (VTK's default) turns STL's independent triangles into a connected mesh.
    r->SetFileName(name.c_str());
    return r;
  }
  if (ext == ".obj") {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(name.c_str());
    return r;
  }
  if (ext == ".ply") {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(name.c_str());
    return r;
  }
  if (ext == ".vtp") {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(name.c_str());
    return r;
  }
  if (ext == ".vtk") {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(name.c_str());
    return r;
  }
  throw InputError(name, "unknown mesh file extension '" + ext + "'; supported: .stl .obj .ply .vtp .vtk .trx");
}

}  // namespace

Mesh loadMesh(const fs::path& path) {
  const std::string ext = io::lowerExtension(path);
  if (ext == ".trx") return loadTrx(path);  // streamlines: a zip archive or a directory
  vtkSmartPointer<vtkAlgorithm> reader = makeReader(path, ext);
  io::requireReadableFile(path, "mesh file");
  if (ext == ".stl") io::validateStl(path);
  if (ext == ".ply") io::validatePly(path);
  if (ext == ".obj") io::validateObj(path);
  if (ext == ".vtp") io::validateVtkXml(path, io::VtkXmlKind::PolyData);
  if (ext == ".vtk") io::validateLegacyPolyData(path);

  io::VtkMessages messages;
  messages.watch(reader);
  if (ext == ".vtk") {
    auto* legacy = vtkPolyDataReader::SafeDownCast(reader);
    if (!legacy->IsFilePolyData()) {
      messages.throwIfErrors(path, "vtkPolyDataReader");
      throw InputError(path.string(), "is not a legacy VTK POLYDATA file (an image volume? load it as a volume)");
    }
  }
  reader->Update();
  messages.throwIfErrors(path, reader->GetClassName());
  vtkPolyData* poly = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!poly || poly->GetNumberOfPoints() == 0)
    throw InputError(path.string(), "the mesh has no points");
  const vtkIdType nPoints = poly->GetNumberOfPoints();
  if (nPoints > vtkIdType(std::numeric_limits<std::uint32_t>::max()))
    throw InputError(path.string(), "has " + std::to_string(nPoints) + " points, above the 2^32 index limit");

  // Every cell must index a point the mesh has: vtkOBJReader 9.1 keeps faces whose vertices
  // were never read (found by tests/fuzz/fuzz_mesh_file.cpp), and the renderer would read past
  // its vertex buffer.
  vtkNew<vtkIdList> cell;
  for (auto [cells, what] : {std::pair{poly->GetPolys(), "face"}, std::pair{poly->GetStrips(), "strip"},
                             std::pair{poly->GetLines(), "line"}}) {
    vtkIdType index = 0;
    for (cells->InitTraversal(); cells->GetNextCell(cell); ++index)
      for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
        if (cell->GetId(k) < 0 || cell->GetId(k) >= nPoints)
          throw InputError(path.string(), std::string(what) + " " + std::to_string(index) +
                                              " uses vertex " + std::to_string(cell->GetId(k)) +
                                              " of " + std::to_string(nPoints) +
                                              " (a vertex line missing or unreadable?)");
  }

  // Only polygons and strips go through the triangle filter; it keeps the point list, so the
  // triangles index the same points as the file's lines.
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(poly);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  messages.watch(triangulate);
  triangulate->Update();
  messages.throwIfErrors(path, "vtkTriangleFilter");
  vtkPolyData* tris = triangulate->GetOutput();

  Mesh mesh;
  mesh.source = path.string();
  mesh.positions.resize(std::size_t(nPoints));
  for (vtkIdType i = 0; i < nPoints; ++i) {
    double p[3];
    poly->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(path.string(), "point " + std::to_string(i) + " has a non-finite coordinate");
    mesh.positions[std::size_t(i)] = glm::vec3(float(p[0]), float(p[1]), float(p[2]));
  }
  if (vtkDataArray* normals = poly->GetPointData()->GetNormals();
      normals && normals->GetNumberOfComponents() == 3 && normals->GetNumberOfTuples() == nPoints) {
    mesh.normals.resize(std::size_t(nPoints));
    for (vtkIdType i = 0; i < nPoints; ++i) {
      double n[3];
      normals->GetTuple(i, n);
      mesh.normals[std::size_t(i)] = glm::vec3(float(n[0]), float(n[1]), float(n[2]));
    }
  }

  if (tris->GetNumberOfPoints() != nPoints)
    throw InputError(path.string(), "vtkTriangleFilter changed the point list; cannot index triangles");
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = tris->GetPolys();
  mesh.triangles.reserve(std::size_t(polys->GetNumberOfCells()));
  for (polys->InitTraversal(); polys->GetNextCell(ids);) {
    if (ids->GetNumberOfIds() != 3) continue;  // degenerate polygons the filter could not split
    mesh.triangles.push_back({std::uint32_t(ids->GetId(0)), std::uint32_t(ids->GetId(1)),
                              std::uint32_t(ids->GetId(2))});
  }
  vtkCellArray* lines = poly->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(ids);) {
    if (ids->GetNumberOfIds() < 2) continue;
    std::vector<std::uint32_t>& line = mesh.polylines.emplace_back();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) line.push_back(std::uint32_t(ids->GetId(k)));
  }
  if (mesh.triangles.empty() && mesh.polylines.empty())
    throw InputError(path.string(), "has " + std::to_string(nPoints) + " points but no polygons or lines");
  return mesh;
}

}  // namespace easel
