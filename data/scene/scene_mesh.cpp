#include "data/scene/scene_mesh.h"

#include "data/error.h"
#include "data/geometry/tube_mesh.h"
#include "data/io/label_surface.h"
#include "data/io/load_volume.h"

namespace easel {

namespace {

Mesh build(const MeshEntry& e) {
  if (!e.labels.empty()) {
    LabelSurfaceOptions o;
    o.smoothingIterations = e.smoothing;
    Mesh m = labelSurface(loadVolume(e.file), e.labels, o);
    m.source = e.file;
    return m;
  }
  Mesh m = loadMesh(e.file);
  if (!m.triangles.empty()) return m;
  TubeOptions t;
  t.radius = e.tubeRadius;
  t.sides = e.tubeSides;
  Mesh tubes = tubesFromPolylines(m, t);
  tubes.source = e.file;
  return tubes;
}

}  // namespace

Mesh loadSceneMesh(const MeshEntry& e) {
  Mesh m;
  try {
    m = build(e);
  } catch (const InputError&) {
    throw;  // already names the file
  } catch (const Error& err) {
    throw Error((e.where.empty() ? e.file : e.where + " (" + e.file + ")") + ": " + err.what());
  }
  for (glm::vec3& p : m.positions) p = glm::vec3(e.transform * glm::dvec4(glm::dvec3(p), 1.0));
  // Normals are not transformed: the renderers shade flat, on face normals.
  m.normals.clear();
  return m;
}

}  // namespace easel
