#pragma once
// Renders a scene whose function has spatial conditions three ways (without them, opacity and
// saturation de-emphasis) at 128^2, each against the CPU reference and its golden <name>-<mode>.
#include <string>

#include "data/scene/scene.h"

namespace easel::test {

void expectConditionGoldens(const Scene& scene, const std::string& name);

}  // namespace easel::test
