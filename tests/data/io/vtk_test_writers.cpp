#include "tests/data/io/vtk_test_writers.h"

#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSmartPointer.h>
#include <vtkSTLWriter.h>
#include <vtkStructuredPointsWriter.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

namespace easel::test {

namespace fs = std::filesystem;

namespace {

vtkSmartPointer<vtkImageData> makeImage(const VtkImageSpec& s) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetExtent(s.extentStart[0], s.extentStart[0] + s.dims[0] - 1, s.extentStart[1],
                 s.extentStart[1] + s.dims[1] - 1, s.extentStart[2], s.extentStart[2] + s.dims[2] - 1);
  img->SetSpacing(s.spacing.x, s.spacing.y, s.spacing.z);
  img->SetOrigin(s.origin.x, s.origin.y, s.origin.z);
  double d[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) d[r * 3 + c] = s.direction[c][r];
  img->SetDirectionMatrix(d);
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  values->SetNumberOfTuples(vtkIdType(s.values.size()));
  for (std::size_t i = 0; i < s.values.size(); ++i) values->SetValue(vtkIdType(i), s.values[i]);
  img->GetPointData()->SetScalars(values);
  return img;
}

template <class W>
void check(W* w, const fs::path& path) {
  if (w->Write() != 1) throw std::runtime_error("VTK writer failed for " + path.string());
}

}  // namespace

void writeVti(const fs::path& path, const VtkImageSpec& spec, XmlMode mode) {
  auto img = makeImage(spec);
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetInputData(img);
  w->SetFileName(path.c_str());
  switch (mode) {
    case XmlMode::Ascii: w->SetDataModeToAscii(); w->SetCompressorTypeToNone(); break;
    case XmlMode::Binary: w->SetDataModeToBinary(); w->SetCompressorTypeToNone(); break;
    case XmlMode::Appended: w->SetDataModeToAppended(); w->EncodeAppendedDataOff(); w->SetCompressorTypeToNone(); break;
    case XmlMode::Compressed: w->SetDataModeToAppended(); w->EncodeAppendedDataOff(); w->SetCompressorTypeToZLib(); break;
  }
  check(w.Get(), path);
}

void writeLegacyImage(const fs::path& path, const VtkImageSpec& spec, bool binary) {
  auto img = makeImage(spec);
  vtkNew<vtkStructuredPointsWriter> w;
  w->SetInputData(img);
  w->SetFileName(path.c_str());
  if (binary) w->SetFileTypeToBinary(); else w->SetFileTypeToASCII();
  check(w.Get(), path);
}

Mesh octahedron() {
  Mesh m;
  m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.normals = m.positions;
  // Outward (counter-clockwise seen from outside) faces.
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

namespace {

vtkSmartPointer<vtkPolyData> toPolyData(const Mesh& m, bool withNormals) {
  vtkNew<vtkPoints> pts;
  for (const auto& p : m.positions) pts->InsertNextPoint(p.x, p.y, p.z);
  vtkNew<vtkCellArray> polys;
  for (const auto& t : m.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  if (withNormals) {
    vtkNew<vtkFloatArray> n;
    n->SetNumberOfComponents(3);
    n->SetName("Normals");
    for (const auto& v : m.normals) n->InsertNextTuple3(v.x, v.y, v.z);
    pd->GetPointData()->SetNormals(n);
  }
  return pd;
}

}  // namespace

void writeOctahedron(const fs::path& path, MeshFormat format) {
  const Mesh m = octahedron();
  switch (format) {
    case MeshFormat::StlAscii:
    case MeshFormat::StlBinary: {
      auto pd = toPolyData(m, false);
      vtkNew<vtkSTLWriter> w;
      w->SetInputData(pd);
      w->SetFileName(path.c_str());
      if (format == MeshFormat::StlBinary) w->SetFileTypeToBinary(); else w->SetFileTypeToASCII();
      check(w.Get(), path);
      break;
    }
    case MeshFormat::Obj: {
      auto pd = toPolyData(m, true);
      vtkNew<vtkOBJWriter> w;
      w->SetInputData(pd);
      w->SetFileName(path.c_str());
      check(w.Get(), path);
      break;
    }
    case MeshFormat::Ply: {
      auto pd = toPolyData(m, true);
      vtkNew<vtkPLYWriter> w;
      w->SetInputData(pd);
      w->SetFileName(path.c_str());
      w->SetFileTypeToBinary();
      check(w.Get(), path);
      break;
    }
    case MeshFormat::Vtp: {
      auto pd = toPolyData(m, true);
      vtkNew<vtkXMLPolyDataWriter> w;
      w->SetInputData(pd);
      w->SetFileName(path.c_str());
      check(w.Get(), path);
      break;
    }
    case MeshFormat::LegacyVtk: {
      auto pd = toPolyData(m, true);
      vtkNew<vtkPolyDataWriter> w;
      w->SetInputData(pd);
      w->SetFileName(path.c_str());
      check(w.Get(), path);
      break;
    }
  }
}

void writePolylines(const fs::path& path, bool xml) {
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < 7; ++i) pts->InsertNextPoint(i, 2.0 * i, -1.0 * i);
  vtkNew<vtkCellArray> lines;
  const vtkIdType a[3] = {0, 1, 2};
  const vtkIdType b[4] = {3, 4, 5, 6};
  lines->InsertNextCell(3, a);
  lines->InsertNextCell(4, b);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  if (xml) {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(pd);
    w->SetFileName(path.c_str());
    check(w.Get(), path);
  } else {
    vtkNew<vtkPolyDataWriter> w;
    w->SetInputData(pd);
    w->SetFileName(path.c_str());
    check(w.Get(), path);
  }
}

void writePointCloud(const fs::path& path) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> verts;
  for (int i = 0; i < 4; ++i) {
    const vtkIdType id = pts->InsertNextPoint(i, 0, 0);
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(pd);
  w->SetFileName(path.c_str());
  check(w.Get(), path);
}

}  // namespace easel::test
