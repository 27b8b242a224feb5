#pragma once
// A structural check of a DICOM file's meta information (group 0002, after the 128-byte
// preamble and "DICM") before vtk-dicom reads the file. For transfer syntaxes it does not decode
// itself, vtk-dicom hands the file to GDCM, whose Debian build aborts the process (an assert)
// on a meta element with an invalid VR (found by tests/fuzz/fuzz_dicom_directory.cpp).
#include <filesystem>

namespace easel::dicom {

// Throws InputError naming the file when a group-0002 element has a VR that is not a DICOM VR
// or a length that runs past the file. Files without the "DICM" preamble are left to the
// reader (they carry no meta information to check).
void validateDicomMetaInformation(const std::filesystem::path& path);

}  // namespace easel::dicom
