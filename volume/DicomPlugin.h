#pragma once
// The C interface of libvolt_dicom.so (volume/DicomPlugin.cpp): GDCM behind three calls, which
// the DICOM reader (volume/readers/DicomReader.cpp) loads on first use, so that no other command
// pays for GDCM's libraries and codecs at start-up. Every function returns 0 on success and
// otherwise writes a message into err (at most errSize bytes). The plugin only reads: how a
// folder's files make a volume (series, order, spacing, the world frame) is the reader's.

#include <cstddef>

extern "C" {

/// What one file's header says, read up to its pixels. Strings are as the file has them, without
/// padding, cut to the field's size; numbers absent from the file keep the values of `present`
/// clear (position, orientation, spacing) or 0.
struct VoltDicomHeader {
    int image;  ///< 1: the file holds pixel data (an image); 0: another object (a DICOMDIR, a report)
    char seriesUid[72];
    char description[72];
    char modality[20];
    char sopClassUid[72];
    char transferSyntax[72];
    int seriesNumber, instanceNumber;
    int rows, columns, frames;
    int samplesPerPixel, bitsAllocated, bitsStored, pixelSigned;  ///< pixelSigned: PixelRepresentation 1
    int hasPosition, hasOrientation, hasSpacing;
    double position[3];     ///< ImagePositionPatient of the first frame, LPS millimetres
    double orientation[6];  ///< ImageOrientationPatient: row direction, then column direction
    double spacing[2];      ///< PixelSpacing: between rows, then between columns
    double thickness;       ///< SpacingBetweenSlices, else SliceThickness, else 0: a lone slice's depth
    double slope, intercept;  ///< RescaleSlope/Intercept (or an RT dose's DoseGridScaling), else 1, 0
    /// Where the pixel data's value begins and the file's size: an uncompressed image must fit
    /// between them (compressed: 0, the codec finds a truncated stream).
    double pixelOffset, fileBytes;
    int compressed;  ///< an encapsulated (JPEG, RLE, ...) or deflated transfer syntax
    /// A multi-frame file's frame positions: per-frame functional groups (enhanced objects) or a
    /// GridFrameOffsetVector (RT dose) give one per frame (volt_dicom_frames); 0: none given.
    int framePositions;
};

/// 0 and *h filled for a DICOM file; 1 for a file that is not DICOM (no "DICM" at byte 128 and
/// not parsed as a data set: to be skipped); 2 with a message for a DICOM file that is broken.
int volt_dicom_header(const char* file, VoltDicomHeader* h, char* err, std::size_t errSize);

/// The position (LPS, 3 a frame), orientation (6 a frame) and rescale (slope and intercept, 2 a
/// frame) of each of a multi-frame file's `frames` frames, from its per-frame functional groups
/// (or the shared ones, or the file's own tags) or its GridFrameOffsetVector.
int volt_dicom_frames(const char* file, int frames, double* positions, double* orientations, double* rescale,
                      char* err, std::size_t errSize);

/// The file's pixels decoded (any transfer syntax GDCM decodes: JPEG lossless and baseline,
/// JPEG-LS, JPEG 2000, RLE, deflate, big endian) into out, which holds exactly `bytes`, as the
/// header `h` (its volt_dicom_header) describes them: refused when the decoded image would not
/// fill it exactly, or the file's pixel data ends early. Only the pixel element is decoded:
/// GDCM's own reading of an image's geometry asserts on some files (an RT dose without
/// NumberOfFrames), which would end the process.
int volt_dicom_pixels(const char* file, const VoltDicomHeader* h, void* out, std::size_t bytes, char* err,
                      std::size_t errSize);

/// The files a DICOMDIR names (ReferencedFileID of its records), each relative to its folder
/// with '/' between the parts, passed to add(context, path).
int volt_dicom_directory(const char* dicomdir, void (*add)(void* context, const char* path), void* context,
                         char* err, std::size_t errSize);
}
