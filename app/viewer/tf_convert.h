#pragma once
// Moving a function between the editor's 1D canvas and its 2D (value x gradient magnitude) one
// (issue 9 part 3), so a researcher can start a 2D design from the 1D function on screen: each
// 1D widget becomes a rectangle over where it is at least half its peak (a ramp: up to the end
// of the volume's values) and every gradient (0 .. maxGradient), each 2D widget a box over its
// value range. Colour, opacity, label, role and the spatial
// conditions are kept; what a 1D shape does inside its range (a ramp, a gaussian) is not.
// GL-free.
#include <glm/vec2.hpp>

#include "tf/transfer_function.h"

namespace easel {

// Throws easel::Error for a function that is not 1D, or maxGradient not positive and finite.
TransferFunction toValueGradient(const TransferFunction& tf, const glm::dvec2& values,
                                 double maxGradient);
// Throws easel::Error for a function that is not over (value, gradient magnitude).
TransferFunction toValue(const TransferFunction& tf);

}  // namespace easel
