#pragma once
// Structural checks of mesh files that VTK 9.1's readers do not survive or silently cut short:
// vtkPLYReader crashes on malformed headers and reads past truncated data; vtkSTLReader returns
// the triangles before a truncation without complaint. Throw InputError naming the file.
#include <filesystem>

namespace easel::io {

void validateStl(const std::filesystem::path& path);
// Walks every record of an ASCII or binary PLY file: header well-formed, data complete, list
// counts sane, face indices inside the vertex list.
void validatePly(const std::filesystem::path& path);
// OBJ (obj_check.cpp): vertices, texture coordinates and normals are numbers, and every face,
// line and point corner names ones defined before it.
void validateObj(const std::filesystem::path& path);

}  // namespace easel::io
