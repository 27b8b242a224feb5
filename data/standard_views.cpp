#include "data/standard_views.h"

#include "data/enum_names.h"

namespace easel {

const char* standardViewName(StandardView v) {
  switch (v) {
    case StandardView::Anterior:
      return "anterior";
    case StandardView::Posterior:
      return "posterior";
    case StandardView::Left:
      return "left";
    case StandardView::Right:
      return "right";
    case StandardView::Superior:
      return "superior";
    case StandardView::Inferior:
      return "inferior";
  }
  return "anterior";
}

std::optional<StandardView> standardViewFromName(const std::string& name) {
  return enumFromName(name,
                      {StandardView::Anterior, StandardView::Posterior, StandardView::Left,
                       StandardView::Right, StandardView::Superior, StandardView::Inferior},
                      standardViewName);
}

Camera standardView(const Bounds& bounds, StandardView view, double fovYDegrees) {
  // The direction the camera looks in; it stands on the named side of the patient.
  const glm::dvec3 headUp(0.0, 0.0, 1.0), faceUp(0.0, -1.0, 0.0);
  switch (view) {
    case StandardView::Anterior:
      return Camera::framing(bounds, {0.0, 1.0, 0.0}, headUp, fovYDegrees);
    case StandardView::Posterior:
      return Camera::framing(bounds, {0.0, -1.0, 0.0}, headUp, fovYDegrees);
    case StandardView::Left:
      return Camera::framing(bounds, {-1.0, 0.0, 0.0}, headUp, fovYDegrees);
    case StandardView::Right:
      return Camera::framing(bounds, {1.0, 0.0, 0.0}, headUp, fovYDegrees);
    case StandardView::Superior:
      return Camera::framing(bounds, {0.0, 0.0, -1.0}, faceUp, fovYDegrees);
    case StandardView::Inferior:
      return Camera::framing(bounds, {0.0, 0.0, 1.0}, faceUp, fovYDegrees);
  }
  return Camera::framing(bounds, {0.0, 1.0, 0.0}, headUp, fovYDegrees);
}

}  // namespace easel
