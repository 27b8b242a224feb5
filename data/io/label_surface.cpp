// labelSurface: one pass over the labels (whole numbers, the requested ones present, their
// bounding box), a padded int32 crop of that box in index space for vtkDiscreteFlyingEdges3D,
// the vertices mapped to world, then optional smoothing and decimation in world millimetres.
#include "data/io/label_surface.h"

#include <vtkCellArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkSmartPointer.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/matrix.hpp>
#include <limits>
#include <set>
#include <string>

#include "data/error.h"
#include "data/geometry/vertex_normals.h"
#include "data/host_memory.h"
#include "data/io/vtk_messages.h"
#include "data/json/json_fields.h"

namespace easel {

namespace {

std::string joinLabels(const std::vector<int>& values) {
  std::string s;
  for (int v : values) s += (s.empty() ? "" : ", ") + std::to_string(v);
  return s;
}

void checkOptions(const LabelSurfaceOptions& o) {
  if (o.smoothingIterations < 0 || o.smoothingIterations > 1000)
    throw Error("label surface smoothing iterations must be in [0, 1000], got " +
                std::to_string(o.smoothingIterations));
  if (!(o.smoothingPassBand > 0.0 && o.smoothingPassBand <= 2.0))
    throw Error("label surface smoothing pass band must be in (0, 2], got " +
                std::to_string(o.smoothingPassBand));
  if (!(o.decimation >= 0.0 && o.decimation <= 0.99))
    throw Error("label surface decimation must be in [0, 0.99], got " +
                std::to_string(o.decimation));
}

struct Scan {
  std::array<int, 3> lo{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(),
                        std::numeric_limits<int>::max()};
  std::array<int, 3> hi{-1, -1, -1};
  std::vector<bool> found;  // per requested label
  std::set<int> seen;       // distinct values, up to kShown, for messages
  static constexpr std::size_t kShown = 16;
};

// Checks every voxel is a whole number in int range; finds the requested labels' bounding box.
Scan scanLabels(const Volume& labels, const std::vector<int>& wanted, const std::string& name) {
  Scan s;
  s.found.assign(wanted.size(), false);
  const auto& d = labels.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const double v = labels.value(i, j, k);
        if (!std::isfinite(v) || v != std::floor(v) ||
            v < double(std::numeric_limits<int>::min()) ||
            v > double(std::numeric_limits<int>::max()))
          throw InputError(name, "voxel (" + std::to_string(i) + ", " + std::to_string(j) + ", " +
                                     std::to_string(k) + ") holds " + formatNumber(v) +
                                     "; a label volume holds whole numbers in int range");
        const int label = int(v);
        if (s.seen.size() < Scan::kShown) s.seen.insert(label);
        const auto it = std::lower_bound(wanted.begin(), wanted.end(), label);
        if (it == wanted.end() || *it != label) continue;
        s.found[std::size_t(it - wanted.begin())] = true;
        const std::array<int, 3> ijk{i, j, k};
        for (int a = 0; a < 3; ++a) {
          s.lo[a] = std::min(s.lo[a], ijk[a]);
          s.hi[a] = std::max(s.hi[a], ijk[a]);
        }
      }
  return s;
}

// The bounding box grown by one voxel of background on every side, in the volume's index
// space (origin 0, spacing 1, extent starting below 0 where the box touches the grid).
vtkSmartPointer<vtkImageData> paddedCrop(const Volume& labels, const std::vector<int>& wanted,
                                         const Scan& s, int background, const std::string& name) {
  std::array<int, 3> lo, hi;
  double count = 1.0;
  for (int a = 0; a < 3; ++a) {
    lo[a] = s.lo[a] - 1;
    hi[a] = s.hi[a] + 1;
    count *= double(hi[a] - lo[a] + 1);
  }
  requireHostMemory(name + ": label surface image", count * sizeof(int) * 2);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
  image->SetOrigin(0.0, 0.0, 0.0);
  image->SetSpacing(1.0, 1.0, 1.0);
  vtkNew<vtkIntArray> values;
  values->SetName("labels");
  values->SetNumberOfTuples(vtkIdType(count));
  const auto& d = labels.dims();
  vtkIdType n = 0;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        int out = background;
        if (i >= 0 && j >= 0 && k >= 0 && i < d[0] && j < d[1] && k < d[2]) {
          const int label = int(labels.value(i, j, k));
          if (std::binary_search(wanted.begin(), wanted.end(), label)) out = label;
        }
        values->SetValue(n++, out);
      }
  image->GetPointData()->SetScalars(values);
  return image;
}

}  // namespace

Mesh labelSurface(const Volume& labels, std::vector<int> labelValues,
                  const LabelSurfaceOptions& options) {
  checkOptions(options);
  const std::string name = labels.source.empty() ? std::string("label volume") : labels.source;
  if (labels.components() != 1)
    throw InputError(
        name, "has " + std::to_string(labels.components()) + " channels; a label volume has one");
  if (labels.voxelCount() == 0) throw InputError(name, "has no voxels");
  if (labelValues.empty()) throw InputError(name, "no labels requested for a surface");
  std::sort(labelValues.begin(), labelValues.end());
  labelValues.erase(std::unique(labelValues.begin(), labelValues.end()), labelValues.end());

  const Scan scan = scanLabels(labels, labelValues, name);
  std::vector<int> missing;
  for (std::size_t i = 0; i < labelValues.size(); ++i)
    if (!scan.found[i]) missing.push_back(labelValues[i]);
  if (!missing.empty()) {
    std::string present;
    for (int v : scan.seen) present += (present.empty() ? "" : ", ") + std::to_string(v);
    if (scan.seen.size() == Scan::kShown) present += ", ...";
    throw InputError(name, std::string(missing.size() == 1 ? "label " : "labels ") +
                               joinLabels(missing) + (missing.size() == 1 ? " is" : " are") +
                               " not in the volume (it holds " + present + ")");
  }
  int background = 0;
  while (std::binary_search(labelValues.begin(), labelValues.end(), background)) ++background;

  const vtkSmartPointer<vtkImageData> image =
      paddedCrop(labels, labelValues, scan, background, name);
  io::VtkMessages messages;
  vtkNew<vtkDiscreteFlyingEdges3D> contour;
  messages.watch(contour);
  contour->SetInputData(image);
  contour->SetNumberOfContours(int(labelValues.size()));
  for (std::size_t i = 0; i < labelValues.size(); ++i)
    contour->SetValue(int(i), double(labelValues[i]));
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->InterpolateAttributesOff();
  contour->Update();
  messages.throwIfErrors(name, "vtkDiscreteFlyingEdges3D");
  vtkSmartPointer<vtkPolyData> poly = contour->GetOutput();

  // Index space to world, in double precision, before any smoothing (which must see the
  // anisotropy of the grid).
  const glm::dmat4& m = labels.voxelToWorld;
  {
    vtkNew<vtkPoints> world;
    world->SetDataTypeToDouble();
    world->SetNumberOfPoints(poly->GetNumberOfPoints());
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
      double p[3];
      poly->GetPoint(i, p);
      const glm::dvec4 w = m * glm::dvec4(p[0], p[1], p[2], 1.0);
      world->SetPoint(i, w.x, w.y, w.z);
    }
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->SetPoints(world);
    copy->SetPolys(poly->GetPolys());
    poly = copy;
  }
  if (options.smoothingIterations > 0) {
    vtkNew<vtkWindowedSincPolyDataFilter> smooth;
    messages.watch(smooth);
    smooth->SetInputData(poly);
    smooth->SetNumberOfIterations(options.smoothingIterations);
    smooth->SetPassBand(options.smoothingPassBand);
    smooth->NormalizeCoordinatesOn();
    smooth->BoundarySmoothingOff();
    smooth->FeatureEdgeSmoothingOff();
    smooth->NonManifoldSmoothingOn();
    smooth->Update();
    messages.throwIfErrors(name, "vtkWindowedSincPolyDataFilter");
    poly = smooth->GetOutput();
  }
  if (options.decimation > 0.0) {
    vtkNew<vtkQuadricDecimation> decimate;
    messages.watch(decimate);
    decimate->SetInputData(poly);
    decimate->SetTargetReduction(options.decimation);
    decimate->VolumePreservationOn();
    decimate->Update();
    messages.throwIfErrors(name, "vtkQuadricDecimation");
    poly = decimate->GetOutput();
  }

  const vtkIdType nPoints = poly->GetNumberOfPoints();
  if (nPoints > vtkIdType(std::numeric_limits<std::uint32_t>::max()))
    throw LimitError(name + ": the label surface has " + std::to_string(nPoints) +
                     " points, above the 2^32 index limit");
  Mesh mesh;
  mesh.source = name;
  mesh.positions.resize(std::size_t(nPoints));
  for (vtkIdType i = 0; i < nPoints; ++i) {
    double p[3];
    poly->GetPoint(i, p);
    mesh.positions[std::size_t(i)] = glm::vec3(float(p[0]), float(p[1]), float(p[2]));
  }
  // vtkDiscreteFlyingEdges3D winds its triangles counter-clockwise seen from outside in index
  // space; a left-handed voxelToWorld mirrors them.
  const bool flip = glm::determinant(glm::dmat3(m)) < 0.0;
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = poly->GetPolys();
  mesh.triangles.reserve(std::size_t(polys->GetNumberOfCells()));
  for (polys->InitTraversal(); polys->GetNextCell(ids);) {
    if (ids->GetNumberOfIds() != 3) continue;
    std::array<std::uint32_t, 3> t{std::uint32_t(ids->GetId(0)), std::uint32_t(ids->GetId(1)),
                                   std::uint32_t(ids->GetId(2))};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // degenerate
    if (flip) std::swap(t[1], t[2]);
    mesh.triangles.push_back(t);
  }
  if (mesh.triangles.empty())
    throw InputError(name,
                     "the surface of label(s) " + joinLabels(labelValues) + " has no triangles");
  mesh.normals = vertexNormals(mesh);
  return mesh;
}

}  // namespace easel
