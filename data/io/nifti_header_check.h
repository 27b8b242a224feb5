#pragma once
// The NIfTI-1 header checked before vtkNIFTIImageReader reads it: VTK 9.1 dereferences wild
// offsets for an absurd vox_offset or datatype (found by tests/fuzz/fuzz_volume_file.cpp).
#include <cstdint>
#include <filesystem>

namespace easel::io {

// Reads the first 348 bytes (through zlib, so .nii.gz too) and refuses, with an InputError
// naming the file: a header size other than 348 (either byte order; NIfTI-2's 540 passes on to
// VTK), a magic other than "n+1" / "ni1", dim[0] outside 1..7 or a non-positive extent, an
// unknown datatype or a bitpix that does not match it, and (uncompressed files of `fileSize`
// bytes) a vox_offset below 352 or past the end of the file.
void validateNiftiHeader(const std::filesystem::path& path, std::uintmax_t fileSize,
                         bool compressed);

}  // namespace easel::io
