#pragma once
// The header of a legacy VTK STRUCTURED_POINTS file and a check that its first point-data
// array is complete: vtkStructuredPointsReader 9.1 returns a truncated array's missing values
// as zeros without an error.
#include <filesystem>

namespace easel::io {

void validateLegacyStructuredPoints(const std::filesystem::path& path);

}  // namespace easel::io
