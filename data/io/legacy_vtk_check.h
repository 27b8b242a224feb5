#pragma once
// The header of a legacy VTK STRUCTURED_POINTS file and a check that its first point-data
// array is complete: vtkStructuredPointsReader 9.1 returns a truncated array's missing values
// as zeros without an error.
#include <filesystem>
#include <string>

namespace easel::io {

void validateLegacyStructuredPoints(const std::filesystem::path& path);

// The major version of a "# vtk DataFile Version M.m" first line, read as vtkDataReader 9.1
// reads it (it picks the cell layout: 5 and above OFFSETS/CONNECTIVITY, below the legacy one).
// Throws InputError naming `path` when the line is not one, or its version cannot be read:
// VTK would then read a VTK 5 file in the legacy layout (a crash the fault-injection test found).
int legacyVtkMajorVersion(const std::string& firstLine, const std::filesystem::path& path);

// The geometry of a legacy VTK POLYDATA file (POINTS and the cell sections, legacy and VTK 5
// layouts): every declared value present and every cell indexing a point the file has, since
// vtkPolyDataReader 9.1 crashes on a cell section cut short. InputError naming the file.
void validateLegacyPolyData(const std::filesystem::path& path);

}  // namespace easel::io
