#pragma once
// Structural checks of a VTK XML file (.vti, .vtp) before vtkXMLReader sees it. VTK 9.1 trusts
// the layout the XML announces: an appended array's offset or block header that points past the
// data makes it read out of bounds (a segfault the fault-injection test found with one flipped
// digit of an offset), and an ASCII array with one number too many or too few is read without a
// word, shifting every value after the fault. Included only by data/io.
#include <filesystem>

namespace easel::io {

enum class VtkXmlKind { ImageData, PolyData };

// Throws InputError naming the file when it does not end with </VTKFile> (VTK accepts appended
// data cut short), and naming the array when:
//  - the VTKFile header_type, byte_order or compressor is not one VTK writes;
//  - an appended array's offset, header or compressed blocks do not fit inside <AppendedData>;
//  - an array whose length the file fixes (image point data: the Piece extent's points x
//    components; poly data: Points and PointData: NumberOfPoints x components) holds another
//    number of values, appended (its byte count or uncompressed size) or ASCII (its numbers);
//  - an ASCII array holds something that is not a number;
//  - the points of a poly data file are not declared as 3 components.
// Appended data in base64 (VTK's default encoding) is decoded by VTK with its own bounds
// checks; its layout is not checked here, nor are bit and string arrays (no fixed value size).
void validateVtkXml(const std::filesystem::path& path, VtkXmlKind kind);

}  // namespace easel::io
