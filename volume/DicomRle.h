#pragma once
// DICOM's RLE Lossless transfer syntax (PS3.5 Annex G), decoded by Volt rather than by GDCM 3.0,
// whose decoder reads past a fragment on a crafted stream (a fuzzing finding,
// fuzz/regressions/dicom/rle-segment-past-fragment.dcm). A frame is one fragment: a header of 16
// little-endian 32-bit words (the count of segments, then each segment's offset in the fragment),
// then one PackBits segment for each byte of a sample, the most significant first.
//
//   const std::string why = volt::decodeRleFrame(fragment, size, 2, rows * columns, out);
//   if (!why.empty()) ...  // why the fragment is not such a frame; out is then partly written

#include <cstddef>
#include <string>

namespace volt {

/// One frame of `samples` samples of `bytesPerSample` bytes, written to out little-endian (as
/// the importer reads uncompressed pixels): the empty string, or why the fragment's `size`
/// bytes are not such a frame. Nothing outside the fragment or past out's samples is touched.
std::string decodeRleFrame(const unsigned char* fragment, std::size_t size, int bytesPerSample,
                           std::size_t samples, unsigned char* out);

}  // namespace volt
