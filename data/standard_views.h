#pragma once
// The six standard views of a study in patient coordinates (LPS: x towards the patient's left,
// y posterior, z superior), as radiology names them: "anterior" looks at the patient's front,
// "left" at the patient's left side, "superior" down on the head with the face at the top of
// the screen, and so on. The default camera of every render is the anterior view.
#include <optional>
#include <string>

#include "data/camera.h"
#include "data/volume.h"

namespace easel {

enum class StandardView { Anterior, Posterior, Left, Right, Superior, Inferior };
const char* standardViewName(StandardView v);  // "anterior", ...
std::optional<StandardView> standardViewFromName(const std::string& name);

// A camera framing `bounds` from that side, head up (face up for superior and inferior).
Camera standardView(const Bounds& bounds, StandardView view, double fovYDegrees = 30.0);

}  // namespace easel
