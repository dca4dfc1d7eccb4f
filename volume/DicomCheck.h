#pragma once
// A walk over a DICOM file's elements before GDCM reads it. GDCM allocates each element's value
// at the length the file declares before it reads a byte of it (a 6 KB file declaring a 3 GB
// value makes a 3 GB allocation), at any depth of nested sequences. This check follows the
// encoding (the meta group's explicit little endian, then the transfer syntax's: implicit or
// explicit VR, little or big endian; items and delimiters, encapsulated fragments) and refuses a
// file in which a length runs past the end of what holds it, or sequences nest deeper than 32.
// A deflated data set cannot be walked without inflating it: it is refused when its size times
// deflate's greatest ratio would not fit in memory.
//
//   const volt::DicomStructure s = volt::checkDicomStructure(data, size);
//   if (s.shape == volt::DicomShape::Broken) refuse(s.problem);

#include <cstddef>
#include <string>

namespace volt {

enum class DicomShape {
    NotDicom,  ///< no "DICM" at byte 128, and the bytes do not begin as a data set does
    Broken,    ///< DICOM whose elements do not fit: `problem` says where
    Whole,     ///< every element fits where it stands
};

struct DicomStructure {
    DicomShape shape;
    std::string problem;  ///< for Broken: "element (7FE0,0010) at byte 1488 declares 3063320908 bytes, 8130 are left"
};

DicomStructure checkDicomStructure(const unsigned char* data, std::size_t size);

}  // namespace volt
