// libvolt_dicom.so: GDCM behind the C interface of volume/DicomPlugin.h. GDCM rather than DCMTK:
// its one reader decodes every transfer syntax Debian builds it with (JPEG lossless and
// baseline, JPEG-LS through CharLS, JPEG 2000 through OpenJPEG, deflate, big endian; RLE is
// Volt's own, volume/DicomRle.h),
// where DCMTK needs a codec registered for each and has no JPEG 2000 outside its commercial
// module; and it reads a header without its pixels (Reader::ReadUpToTag), which a folder's scan
// of hundreds of slices needs.
#include "volume/DicomPlugin.h"
#include "volume/DicomRle.h"

#include <gdcmImage.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfFragments.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmStringFilter.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace {

const gdcm::Tag kPixelData(0x7fe0, 0x0010);

int failWith(const std::string& message, char* err, std::size_t errSize) {
    if (errSize > 0) {
        std::strncpy(err, message.c_str(), errSize - 1);
        err[errSize - 1] = '\0';
    }
    return 2;
}

// GDCM writes its warnings to the terminal (an incomplete pixel element, a JPEG's precision):
// Volt says what matters in its own words.
struct Quiet {
    Quiet() {
        gdcm::Trace::WarningOff();
        gdcm::Trace::ErrorOff();
        gdcm::Trace::DebugOff();
    }
} quiet;

// A text element's value without its padding (spaces, NULs), or "" when absent.
std::string text(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
    if (!ds.FindDataElement(tag)) return "";
    const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
    if (!bv || !bv->GetPointer()) return "";
    std::string s(bv->GetPointer(), bv->GetLength());
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    std::size_t first = s.find_first_not_of(' ');
    return first == std::string::npos ? "" : s.substr(first);
}

void copyText(char* out, std::size_t size, const std::string& s) {
    std::strncpy(out, s.c_str(), size - 1);
    out[size - 1] = '\0';
}

// Up to n backslash-separated numbers of a decimal string (DS, IS); how many were read, or -1
// when one is not a finite number.
int numbers(const std::string& s, double* out, int n) {
    int count = 0;
    std::size_t at = 0;
    while (count < n && at <= s.size() && !s.empty()) {
        const std::size_t end = std::min(s.find('\\', at), s.size());
        const std::string part = s.substr(at, end - at);
        char* stop = nullptr;
        const double v = std::strtod(part.c_str(), &stop);
        if (stop == part.c_str() || !std::isfinite(v)) return -1;
        out[count++] = v;
        at = end + 1;
    }
    return count;
}

// The sequences a call has looked into, kept until it returns: a sequence stored as bytes (of
// undefined length, or read as UN) is parsed by GDCM into a SequenceOfItems that only the
// returned pointer owns, and its items would go with it.
using Kept = std::vector<gdcm::SmartPointer<gdcm::SequenceOfItems>>;

// The sequence `tag` of ds, or null.
gdcm::SequenceOfItems* sequence(const gdcm::DataSet& ds, const gdcm::Tag& tag, Kept& kept) {
    if (!ds.FindDataElement(tag)) return nullptr;
    gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(tag).GetValueAsSQ();
    if (!sq) return nullptr;
    kept.push_back(sq);
    return sq.GetPointer();
}

// The first item of the sequence `tag` in ds, or null.
const gdcm::DataSet* item(const gdcm::DataSet& ds, const gdcm::Tag& tag, Kept& kept) {
    gdcm::SequenceOfItems* sq = sequence(ds, tag, kept);
    if (!sq || sq->GetNumberOfItems() < 1) return nullptr;
    return &sq->GetItem(1).GetNestedDataSet();
}

// A functional group's macro (PlanePositionSequence, ...) in a frame's group, else the shared one.
const gdcm::DataSet* macro(const gdcm::DataSet* frame, const gdcm::DataSet* shared, const gdcm::Tag& tag,
                           Kept& kept) {
    const gdcm::DataSet* m = frame ? item(*frame, tag, kept) : nullptr;
    return m ? m : shared ? item(*shared, tag, kept) : nullptr;
}

const gdcm::Tag kShared(0x5200, 0x9229), kPerFrame(0x5200, 0x9230), kPlanePosition(0x0020, 0x9113),
    kPlaneOrientation(0x0020, 0x9116), kPixelMeasures(0x0028, 0x9110), kValueTransform(0x0028, 0x9145),
    kPosition(0x0020, 0x0032), kOrientation(0x0020, 0x0037), kSpacing(0x0028, 0x0030),
    kSlope(0x0028, 0x1053), kIntercept(0x0028, 0x1052), kDoseScaling(0x3004, 0x000e),
    kFrameOffsets(0x3004, 0x000c), kBetween(0x0018, 0x0088), kThickness(0x0018, 0x0050);

// Reads `count` numbers of tag into out; false when present but not `count` finite numbers.
bool read(const gdcm::DataSet* ds, const gdcm::Tag& tag, double* out, int count, bool& present) {
    present = false;
    if (!ds) return true;
    const std::string s = text(*ds, tag);
    if (s.empty()) return true;
    present = numbers(s, out, count) == count;
    return present;
}

// A frame's rescale: its value transformation, the shared one, or the data set's own tags (an
// RT dose's DoseGridScaling as the slope).
bool rescaleOf(const gdcm::DataSet& ds, const gdcm::DataSet* frame, const gdcm::DataSet* shared, double out[2],
               Kept& kept) {
    const gdcm::DataSet* v = macro(frame, shared, kValueTransform, kept);
    if (!v) v = &ds;
    out[0] = 1.0, out[1] = 0.0;
    bool present;
    if (!read(v, kSlope, &out[0], 1, present)) return false;
    if (!present && !read(&ds, kDoseScaling, &out[0], 1, present)) return false;
    return read(v, kIntercept, &out[1], 1, present);
}

int intOf(const gdcm::StringFilter& sf, const gdcm::DataSet& ds, const gdcm::Tag& tag, int otherwise) {
    if (!ds.FindDataElement(tag) || ds.GetDataElement(tag).IsEmpty()) return otherwise;
    const std::string s = sf.ToString(tag);
    char* stop = nullptr;
    const long v = std::strtol(s.c_str(), &stop, 10);
    return stop == s.c_str() || v < -(1L << 30) || v > (1L << 30) ? otherwise : int(v);
}

bool hasDicomMagic(const char* file) {
    std::ifstream in(file, std::ios::binary);
    char head[132] = {};
    return in.read(head, sizeof head) && std::memcmp(head + 128, "DICM", 4) == 0;
}

}  // namespace

extern "C" int volt_dicom_header(const char* file, VoltDicomHeader* h, char* err, std::size_t errSize) {
    *h = VoltDicomHeader{};
    const bool magic = hasDicomMagic(file);
    std::ifstream in(file, std::ios::binary);
    gdcm::Reader reader;
    reader.SetStream(in);
    bool ok = false;
    try {
        // Skipping the pixel data's value: the stream stops where it begins.
        ok = in && reader.ReadUpToTag(kPixelData, {kPixelData});
    } catch (const std::exception&) {
        ok = false;
    }
    if (!ok) return magic ? failWith("its DICOM header cannot be read (broken or truncated)", err, errSize) : 1;
    const gdcm::File& f = reader.GetFile();
    const gdcm::DataSet& ds = f.GetDataSet();
    gdcm::StringFilter sf;
    sf.SetFile(f);
    copyText(h->transferSyntax, sizeof h->transferSyntax, text(f.GetHeader(), gdcm::Tag(0x0002, 0x0010)));
    const gdcm::TransferSyntax ts = f.GetHeader().GetDataSetTransferSyntax();
    h->compressed = ts.IsEncapsulated() || ts == gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian;
    in.clear();
    h->pixelOffset = double(in.tellg());
    in.seekg(0, std::ios::end);
    h->fileBytes = double(in.tellg());
    copyText(h->seriesUid, sizeof h->seriesUid, text(ds, gdcm::Tag(0x0020, 0x000e)));
    copyText(h->description, sizeof h->description, text(ds, gdcm::Tag(0x0008, 0x103e)));
    copyText(h->modality, sizeof h->modality, text(ds, gdcm::Tag(0x0008, 0x0060)));
    copyText(h->sopClassUid, sizeof h->sopClassUid, text(ds, gdcm::Tag(0x0008, 0x0016)));
    h->seriesNumber = intOf(sf, ds, gdcm::Tag(0x0020, 0x0011), -1);
    h->instanceNumber = intOf(sf, ds, gdcm::Tag(0x0020, 0x0013), -1);
    h->rows = intOf(sf, ds, gdcm::Tag(0x0028, 0x0010), 0);
    h->columns = intOf(sf, ds, gdcm::Tag(0x0028, 0x0011), 0);
    // Without the magic, a file GDCM parses is taken only if it looks like an image.
    if (!magic && (h->rows <= 0 || h->columns <= 0)) return 1;
    h->image = h->rows > 0 && h->columns > 0;
    h->frames = intOf(sf, ds, gdcm::Tag(0x0028, 0x0008), 1);
    h->samplesPerPixel = intOf(sf, ds, gdcm::Tag(0x0028, 0x0002), 1);
    h->bitsAllocated = intOf(sf, ds, gdcm::Tag(0x0028, 0x0100), 0);
    h->bitsStored = intOf(sf, ds, gdcm::Tag(0x0028, 0x0101), h->bitsAllocated);
    h->pixelSigned = intOf(sf, ds, gdcm::Tag(0x0028, 0x0103), 0) == 1;

    // Geometry: the data set's own tags, or an enhanced object's first frame and shared groups.
    Kept kept;
    const gdcm::DataSet* shared = item(ds, kShared, kept);
    const gdcm::DataSet* first = item(ds, kPerFrame, kept);
    bool present;
    const gdcm::DataSet* position = macro(first, shared, kPlanePosition, kept);
    const gdcm::DataSet* orientation = macro(first, shared, kPlaneOrientation, kept);
    const gdcm::DataSet* measures = macro(first, shared, kPixelMeasures, kept);
    auto bad = [&](const char* what) { return failWith(std::string(what) + " is not finite numbers", err, errSize); };
    if (!read(position ? position : &ds, kPosition, h->position, 3, present)) return bad("ImagePositionPatient");
    h->hasPosition = present;
    if (!read(orientation ? orientation : &ds, kOrientation, h->orientation, 6, present))
        return bad("ImageOrientationPatient");
    h->hasOrientation = present;
    if (!read(measures ? measures : &ds, kSpacing, h->spacing, 2, present)) return bad("PixelSpacing");
    h->hasSpacing = present;
    if (!read(measures ? measures : &ds, kBetween, &h->thickness, 1, present) ||
        (!present && !read(measures ? measures : &ds, kThickness, &h->thickness, 1, present)))
        return bad("SliceThickness or SpacingBetweenSlices");
    if (!present || !(h->thickness > 0.0)) h->thickness = 0.0;
    double rescale[2];
    if (!rescaleOf(ds, first, shared, rescale, kept)) return bad("RescaleSlope or RescaleIntercept");
    h->slope = rescale[0], h->intercept = rescale[1];
    if (h->frames > 1) {
        const bool perFrame = first && macro(first, nullptr, kPlanePosition, kept);
        h->framePositions = perFrame || ds.FindDataElement(kFrameOffsets) ? h->frames : 0;
    }
    return 0;
}

extern "C" int volt_dicom_frames(const char* file, int frames, double* positions, double* orientations,
                                 double* rescale, char* err, std::size_t errSize) {
    gdcm::Reader reader;
    reader.SetFileName(file);
    if (!reader.ReadUpToTag(kPixelData)) return failWith("its DICOM header cannot be read", err, errSize);
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    Kept kept;
    const gdcm::DataSet* shared = item(ds, kShared, kept);
    bool present;
    if (gdcm::SequenceOfItems* sq = sequence(ds, kPerFrame, kept)) {
        if (sq->GetNumberOfItems() != gdcm::SequenceOfItems::SizeType(frames))
            return failWith("its per-frame functional groups are not one a frame (" + std::to_string(frames) +
                                " frames)",
                            err, errSize);
        for (int i = 0; i < frames; ++i) {
            const gdcm::DataSet* frame = &sq->GetItem(std::size_t(i) + 1).GetNestedDataSet();
            const std::string which = "frame " + std::to_string(i + 1) + "'s ";
            if (!read(macro(frame, shared, kPlanePosition, kept), kPosition, positions + 3 * i, 3, present) || !present)
                return failWith(which + "ImagePositionPatient is missing or not three numbers", err, errSize);
            if (!read(macro(frame, shared, kPlaneOrientation, kept), kOrientation, orientations + 6 * i, 6, present) ||
                !present)
                return failWith(which + "ImageOrientationPatient is missing or not six numbers", err, errSize);
            if (!rescaleOf(ds, frame, shared, rescale + 2 * i, kept))
                return failWith(which + "rescale is not finite numbers", err, errSize);
        }
        return 0;
    }
    // An RT dose: frames at offsets along the normal from the first one's position.
    std::vector<double> offsets(std::size_t(frames) + 1);
    double position[3], orientation[6], scale[2];
    if (numbers(text(ds, kFrameOffsets), offsets.data(), frames + 1) != frames)
        return failWith("its GridFrameOffsetVector does not give one offset a frame (" + std::to_string(frames) +
                            " frames)",
                        err, errSize);
    if (!read(&ds, kPosition, position, 3, present) || !present || !read(&ds, kOrientation, orientation, 6, present) ||
        !present || !rescaleOf(ds, nullptr, shared, scale, kept))
        return failWith("its ImagePositionPatient or ImageOrientationPatient is missing", err, errSize);
    const double* r = orientation;
    const double* c = orientation + 3;
    const double n[3] = {r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2], r[0] * c[1] - r[1] * c[0]};
    for (int i = 0; i < frames; ++i) {
        // Relative offsets start at 0; absolute ones at the first frame's place along the normal:
        // either way each frame lies its offset's difference from the first's beyond it.
        const double along = offsets[std::size_t(i)] - offsets[0];
        for (int a = 0; a < 3; ++a) positions[3 * i + a] = position[a] + along * n[a];
        std::memcpy(orientations + 6 * i, orientation, sizeof orientation);
        rescale[2 * i] = scale[0], rescale[2 * i + 1] = scale[1];
    }
    return 0;
}

namespace {

// RLE Lossless frames by Volt's decoder (volume/DicomRle.h), one fragment each.
int rlePixels(const gdcm::DataElement& pixels, const VoltDicomHeader* h, void* out, std::size_t bytes,
              char* err, std::size_t errSize) {
    const gdcm::SequenceOfFragments* fragments = pixels.GetSequenceOfFragments();
    const std::size_t frames = std::size_t(std::max(1, h->frames));
    const std::size_t held = fragments ? fragments->GetNumberOfFragments() : 0;
    if (held != frames)
        return failWith("its RLE pixels are in " + std::to_string(held) +
                            " fragments, not one for each of its " + std::to_string(frames) + " frames",
                        err, errSize);
    if (h->bitsAllocated % 8 != 0 || h->bitsAllocated == 0)
        return failWith("its RLE samples of " + std::to_string(h->bitsAllocated) +
                            " bits are not whole bytes",
                        err, errSize);
    const int sampleBytes = h->bitsAllocated / 8;
    const std::size_t frameBytes = bytes / frames;
    for (std::size_t i = 0; i < frames; ++i) {
        const gdcm::ByteValue* bv = fragments->GetFragment(i).GetByteValue();
        const std::string why =
            bv ? volt::decodeRleFrame(reinterpret_cast<const unsigned char*>(bv->GetPointer()),
                                      bv->GetLength(), sampleBytes, frameBytes / std::size_t(sampleBytes),
                                      static_cast<unsigned char*>(out) + i * frameBytes)
               : std::string("its RLE frame is empty");
        if (!why.empty())
            return failWith(frames > 1 ? "frame " + std::to_string(i + 1) + ": " + why : why, err, errSize);
    }
    return 0;
}

}  // namespace

extern "C" int volt_dicom_pixels(const char* file, const VoltDicomHeader* h, void* out, std::size_t bytes,
                                 char* err, std::size_t errSize) {
    gdcm::Reader reader;
    reader.SetFileName(file);
    bool ok = false;
    try {
        ok = reader.Read();
    } catch (const std::exception&) {
        ok = false;
    }
    if (!ok) return failWith("its pixels cannot be read", err, errSize);
    const gdcm::File& f = reader.GetFile();
    const gdcm::DataSet& ds = f.GetDataSet();
    if (!ds.FindDataElement(kPixelData)) return failWith("it has no pixel data", err, errSize);
    const gdcm::DataElement& pixels = ds.GetDataElement(kPixelData);
    // An uncompressed element shorter than its image: the file ends inside its pixels.
    if (const gdcm::ByteValue* bv = pixels.GetByteValue(); bv && bv->GetLength() < bytes)
        return failWith("truncated: its pixels need " + std::to_string(bytes) + " bytes, it holds " +
                            std::to_string(bv->GetLength()),
                        err, errSize);
    if (f.GetHeader().GetDataSetTransferSyntax() == gdcm::TransferSyntax::RLELossless)
        return rlePixels(pixels, h, out, bytes, err, errSize);
    // The image as the header describes it: GDCM's codecs decode the element into it.
    gdcm::Image image;
    image.SetNumberOfDimensions(h->frames > 1 ? 3 : 2);
    image.SetDimension(0, unsigned(h->columns));
    image.SetDimension(1, unsigned(h->rows));
    if (h->frames > 1) image.SetDimension(2, unsigned(h->frames));
    const int stored = h->bitsStored > 0 && h->bitsStored <= h->bitsAllocated ? h->bitsStored : h->bitsAllocated;
    image.SetPixelFormat(gdcm::PixelFormat(1, (unsigned short)h->bitsAllocated, (unsigned short)stored,
                                           (unsigned short)(stored - 1), (unsigned short)h->pixelSigned));
    image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    image.SetTransferSyntax(f.GetHeader().GetDataSetTransferSyntax());
    image.SetDataElement(pixels);
    if (image.GetBufferLength() != bytes)
        return failWith("its pixels decode to " + std::to_string(image.GetBufferLength()) +
                            " bytes where its header says " + std::to_string(bytes),
                        err, errSize);
    try {
        if (!image.GetBuffer(static_cast<char*>(out)))
            return failWith("its pixels cannot be decoded (transfer syntax " +
                                std::string(gdcm::TransferSyntax::GetTSString(image.GetTransferSyntax())) + ")",
                            err, errSize);
    } catch (const std::exception&) {
        return failWith("its pixels cannot be decoded", err, errSize);
    }
    // GDCM 3.0 swaps big-endian pixel data as 16-bit words whatever their size, which leaves a
    // 32-bit sample's halves exchanged (pydicom's rtdose_expb.dcm): they are put back.
    if (image.GetTransferSyntax() == gdcm::TransferSyntax::ExplicitVRBigEndian && h->bitsAllocated == 32) {
        unsigned char* p = static_cast<unsigned char*>(out);
        for (std::size_t i = 0; i + 4 <= bytes; i += 4) std::swap_ranges(p + i, p + i + 2, p + i + 2);
    }
    return 0;
}

extern "C" int volt_dicom_directory(const char* dicomdir, void (*add)(void*, const char*), void* context, char* err,
                                    std::size_t errSize) {
    gdcm::Reader reader;
    reader.SetFileName(dicomdir);
    if (!reader.Read()) return failWith("not a readable DICOMDIR", err, errSize);
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    const gdcm::Tag records(0x0004, 0x1220), referenced(0x0004, 0x1500);
    if (!ds.FindDataElement(records)) return failWith("a DICOMDIR without directory records", err, errSize);
    Kept kept;
    gdcm::SequenceOfItems* sq = sequence(ds, records, kept);
    for (gdcm::SequenceOfItems::SizeType i = 1; sq && i <= sq->GetNumberOfItems(); ++i) {
        std::string path = text(sq->GetItem(i).GetNestedDataSet(), referenced);
        if (path.empty()) continue;
        for (char& ch : path)
            if (ch == '\\') ch = '/';
        add(context, path.c_str());
    }
    return 0;
}
