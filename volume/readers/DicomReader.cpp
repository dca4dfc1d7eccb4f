// DICOM (https://www.dicomstandard.org), as scanners export it: a folder of files (searched
// through its subfolders), a DICOMDIR, one file of a series, or one multi-frame file. The headers
// are read through GDCM (the plugin of volume/DicomPlugin.h); which files make the volume, in
// what order and where, is decided here:
// - files that are not DICOM, and DICOM objects without pixels, are passed over; a DICOM file
//   that cannot be read is refused by name;
// - the images are grouped into series by SeriesInstanceUID (a multi-frame file is one of its
//   own); with several, --select N chooses one, and without it the error lists them;
// - slices are ordered by ImagePositionPatient along the normal of ImageOrientationPatient,
//   never by file name or InstanceNumber; they must share size, type and orientation and lie
//   evenly along one line (a tilted gantry's slant is kept in the transform), else the
//   positions that disagree are named: Volt does not resample a series;
// - the transform maps voxel (column, row, slice) to RAS+ millimetres, as the NIfTI reader's
//   sform does (DICOM's patient frame is LPS+: x and y change sign), so that one scan in both
//   formats lands in one place;
// - RescaleSlope and RescaleIntercept are applied (CT in Hounsfield units); when they differ
//   between slices the values are rescaled slice by slice into float32.

#include "util/InputChecks.h"
#include "util/Plugin.h"
#include "util/Progress.h"
#include "util/QuietStderr.h"
#include "volume/DicomCheck.h"
#include "volume/DicomPlugin.h"
#include "volume/MappedFile.h"
#include "volume/ScanImport.h"

#include <fcntl.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace volt {
namespace fs = std::filesystem;

namespace {

struct Plugin {
    decltype(&volt_dicom_header) header;
    decltype(&volt_dicom_frames) frames;
    decltype(&volt_dicom_pixels) pixels;
    decltype(&volt_dicom_directory) directory;
};

const Plugin& plugin() {
    static const Plugin p = [] {
        const char* file = "libvolt_dicom.so";
        void* lib = loadPlugin(file, "the DICOM plugin");
        auto get = [&](auto& f, const char* name) { pluginFunction(f, lib, file, name); };
        Plugin q;
        get(q.header, "volt_dicom_header"), get(q.frames, "volt_dicom_frames"), get(q.pixels, "volt_dicom_pixels");
        get(q.directory, "volt_dicom_directory");
        return q;
    }();
    return p;
}

using Vec3 = openvdb::Vec3d;

struct Image {
    fs::path file;
    VoltDicomHeader h;
};

// One slice of a volume: a file's image, or a frame of a multi-frame file.
struct Slice {
    const Image* image;
    int frame;
    Vec3 position;
    double orientation[6];
    double slope, intercept;
    double along = 0.0;  ///< the position along the slices' normal
};

struct Series {
    std::string key;  ///< the series' UID, or a multi-frame file's path
    std::vector<const Image*> images;
};

bool isDicomdir(const fs::path& p) {
    std::string name = p.filename().string();
    for (char& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
    return name == "DICOMDIR";
}

std::string where(const Vec3& p) {
    return "(" + shortNumber(p[0]) + ", " + shortNumber(p[1]) + ", " + shortNumber(p[2]) + ")";
}

std::string quoted(const char* s) { return printable(s, 60); }

// A file's header through GDCM once its elements are known to fit in it (volume/DicomCheck.h):
// volt_dicom_header's status (0 read, 1 not DICOM, 2 broken, with err).
int headerOf(const fs::path& file, VoltDicomHeader& h, char* err, std::size_t errSize) {
    {
        std::error_code ec;
        if (fs::file_size(file, ec) == 0 || ec) return 1;
        const MappedFile mapped(file, false);
        const DicomStructure s = checkDicomStructure(reinterpret_cast<const unsigned char*>(mapped.data()), mapped.size());
        if (s.shape == DicomShape::NotDicom) return 1;
        if (s.shape == DicomShape::Broken) {
            std::snprintf(err, errSize, "%s", s.problem.c_str());
            return 2;
        }
    }
    return plugin().header(file.c_str(), &h, err, errSize);
}

// The files the input stands for: a folder's, through its subfolders, in name order; a
// DICOMDIR's; a multi-frame file alone; or, for one slice, that file's folder (its series is
// then the file's).
std::vector<fs::path> candidates(const fs::path& input) {
    std::vector<fs::path> files;
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
        for (auto it = fs::recursive_directory_iterator(input, fs::directory_options::skip_permission_denied, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
            if (it->is_regular_file(ec)) files.push_back(it->path());
        if (ec) scanError(input, "cannot list its files (" + ec.message() + ")");
    } else if (isDicomdir(input)) {
        char err[512] = "";
        auto add = [](void* context, const char* path) {
            static_cast<std::vector<fs::path>*>(context)->push_back(path);
        };
        std::vector<fs::path> named;
        if (plugin().directory(input.c_str(), add, &named, err, sizeof err) != 0) scanError(input, err);
        for (const fs::path& p : named) {
            const fs::path full = input.parent_path() / p;
            if (fs::is_regular_file(full, ec)) files.push_back(full);
        }
    } else {
        VoltDicomHeader h;
        char err[512] = "";
        const int status = headerOf(input, h, err, sizeof err);
        if (status == 1) scanError(input, "not a DICOM file (no DICM at byte 128, and not a data set)");
        if (status == 2) scanError(input, err);
        if (!h.image) scanError(input, "a DICOM file without an image (" + plain(h.sopClassUid, 64) + ")");
        if (h.frames > 1) return {input};
        const fs::path folder = input.parent_path().empty() ? fs::path(".") : input.parent_path();
        for (const auto& e : fs::directory_iterator(folder, ec))
            if (e.is_regular_file(ec)) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// Asks the kernel to read the files ahead, all of them at once, while their headers are parsed
// and their pixels decoded: from a cold disk the import then waits about as long as reading the
// bytes does (a file at a time, each read would wait for its own).
void readAhead(const std::vector<fs::path>& files) {
    // The headers first, which the first pass reads; then the rest, in order.
    for (const bool whole : {false, true})
        for (const fs::path& f : files) {
            const int fd = ::open(f.c_str(), O_RDONLY | O_CLOEXEC);
            if (fd < 0) continue;
            ::posix_fadvise(fd, 0, whole ? 0 : 65536, POSIX_FADV_WILLNEED);
            ::close(fd);
        }
}

// Every candidate's header, in parallel; those that are not DICOM images are left out. A DICOM
// file whose header cannot be read is refused by name, or, beside a file given alone (whose
// series it may not belong to), passed over with a notice.
std::vector<Image> imagesOf(const std::vector<fs::path>& files, const fs::path& input) {
    readAhead(files);
    std::vector<Image> all(files.size());
    std::vector<int> status(files.size(), 1);
    std::vector<std::string> errors(files.size());
    tbb::parallel_for(std::size_t(0), files.size(), [&](std::size_t i) {
        char err[512] = "";
        all[i].file = files[i];
        try {
            status[i] = headerOf(files[i], all[i].h, err, sizeof err);
        } catch (const VolumeError&) {
            status[i] = 1;  // cannot be opened or mapped: not a file to read
        }
        if (status[i] == 2) errors[i] = err;
    });
    std::error_code ec;
    const bool beside = !fs::is_directory(input, ec) && !isDicomdir(input);
    std::vector<Image> images;
    std::size_t broken = 0;
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (status[i] == 2 && !beside) scanError(files[i], errors[i]);
        broken += status[i] == 2;
        if (status[i] == 0 && all[i].h.image) images.push_back(std::move(all[i]));
    }
    if (broken)
        notice(input.string() + ": passed over " + std::to_string(broken) +
               " DICOM file(s) beside it whose header cannot be read");
    return images;
}

// The images by series: a series UID's single-frame files, and each multi-frame file alone; in
// the order of their series numbers.
std::vector<Series> seriesOf(const std::vector<Image>& images) {
    std::map<std::string, Series> byKey;
    for (const Image& im : images) {
        const std::string key = im.h.frames > 1 ? "file:" + im.file.string() : std::string(im.h.seriesUid);
        Series& s = byKey[key];
        s.key = key;
        s.images.push_back(&im);
    }
    std::vector<Series> out;
    for (auto& [key, s] : byKey) out.push_back(std::move(s));
    std::stable_sort(out.begin(), out.end(), [](const Series& a, const Series& b) {
        return a.images[0]->h.seriesNumber < b.images[0]->h.seriesNumber;
    });
    return out;
}

int sliceCount(const Series& s) {
    int n = 0;
    for (const Image* im : s.images) n += std::max(1, im->h.frames);
    return n;
}

std::string describe(const Series& s, std::size_t index) {
    const VoltDicomHeader& h = s.images[0]->h;
    std::string line = "--select " + std::to_string(index) + ": series " +
                       (h.seriesNumber >= 0 ? std::to_string(h.seriesNumber) : std::string("(no number)"));
    if (*h.description) line += " " + quoted(h.description);
    if (*h.modality) line += " " + plain(h.modality, 16);
    line += ", " + std::to_string(h.columns) + "x" + std::to_string(h.rows) + " x " + std::to_string(sliceCount(s)) +
            (s.images.size() == 1 && h.frames > 1 ? " frames of " + s.images[0]->file.filename().string() : " slices");
    return line;
}

// The series to import: the one file's own, the selected one, or the only one.
const Series& chosen(const std::vector<Series>& series, const fs::path& input, const ImportOptions& options,
                     const std::vector<Image>& images) {
    std::error_code ec;
    if (!fs::is_directory(input, ec) && !isDicomdir(input)) {
        for (const Image& im : images)
            if (fs::equivalent(im.file, input, ec)) {
                for (const Series& s : series)
                    for (const Image* member : s.images)
                        if (member == &im) return s;
            }
        scanError(input, "is not a DICOM image");
    }
    if (series.empty()) scanError(input, "holds no DICOM images");
    if (options.select) {
        if (*options.select < 0 || std::size_t(*options.select) >= series.size())
            scanError(input, "holds " + std::to_string(series.size()) + " series; there is no series " +
                                 std::to_string(*options.select) + " (--select 0 to " +
                                 std::to_string(series.size() - 1) + ")");
        return series[std::size_t(*options.select)];
    }
    if (series.size() == 1) return series[0];
    for (std::size_t i = 0; i < series.size(); ++i) notice(input.string() + ": " + describe(series[i], i));
    scanError(input, "holds " + std::to_string(series.size()) +
                         " series (listed above); choose one with --select N");
}

// The type of an image's samples, once its pixels are known to be there and grey.
ScalarType checkedType(const Image& im) {
    const VoltDicomHeader& h = im.h;
    if (h.samplesPerPixel != 1)
        scanError(im.file, "is a color image (" + std::to_string(h.samplesPerPixel) +
                               " samples a pixel); Volt imports grayscale scans");
    const double need = double(h.rows) * double(h.columns) * std::max(1, h.frames) * (h.bitsAllocated / 8.0) *
                        std::max(1, h.samplesPerPixel);
    if (!h.compressed && h.pixelOffset + need > h.fileBytes)
        scanError(im.file, "truncated: its pixels need " + shortNumber(need) + " bytes, it holds " +
                               shortNumber(std::max(0.0, h.fileBytes - h.pixelOffset)) + " after its header");
    // No codec a transfer syntax names inflates by more than deflate's 1032 to 1 (times 8 for
    // a run of one-bit samples): a header that declares more pixels than that is not believed
    // before anything is allocated for them.
    if (h.compressed && need > h.fileBytes * 1032.0 * 8.0 + (1 << 20))
        scanError(im.file, "declares " + shortNumber(need) + " bytes of pixels, more than its " +
                               shortNumber(h.fileBytes) + " compressed bytes can hold");
    switch (h.bitsAllocated) {
    case 8: return h.pixelSigned ? ScalarType::Int8 : ScalarType::UInt8;
    case 16: return h.pixelSigned ? ScalarType::Int16 : ScalarType::UInt16;
    case 32: return h.pixelSigned ? ScalarType::Int32 : ScalarType::UInt32;
    default:
        scanError(im.file, "has " + std::to_string(h.bitsAllocated) +
                               " bits a pixel; Volt imports 8, 16 and 32-bit scans");
    }
}

// The series' slices, each with its place: every frame of a multi-frame file from its per-frame
// groups (or its GridFrameOffsetVector), every single-frame file from its own tags.
std::vector<Slice> slicesOf(const Series& s) {
    std::vector<Slice> slices;
    for (const Image* im : s.images) {
        const VoltDicomHeader& h = im->h;
        if (h.frames > 1 && h.framePositions == h.frames) {
            std::vector<double> p(3 * std::size_t(h.frames)), o(6 * std::size_t(h.frames)), r(2 * std::size_t(h.frames));
            char err[512] = "";
            if (plugin().frames(im->file.c_str(), h.frames, p.data(), o.data(), r.data(), err, sizeof err) != 0)
                scanError(im->file, err);
            for (int f = 0; f < h.frames; ++f) {
                Slice sl{im, f, Vec3(&p[3 * std::size_t(f)]), {}, r[2 * std::size_t(f)], r[2 * std::size_t(f) + 1]};
                std::copy_n(&o[6 * std::size_t(f)], 6, sl.orientation);
                slices.push_back(sl);
            }
            continue;
        }
        // A file without per-frame places: its frames stacked from its position, a slice's depth
        // apart along its normal (a multi-frame NM or secondary capture), or one slice.
        for (int f = 0; f < std::max(1, h.frames); ++f) {
            if (!h.hasPosition && s.images.size() > 1)
                scanError(im->file, "has no ImagePositionPatient, which places a slice in its series");
            Slice sl{im, f, Vec3(h.position), {1, 0, 0, 0, 1, 0}, h.slope, h.intercept};
            if (h.hasOrientation) std::copy_n(h.orientation, 6, sl.orientation);
            const Vec3 r(sl.orientation), c(sl.orientation + 3);
            if (!h.hasPosition) sl.position = Vec3(0.0);
            sl.position += r.cross(c) * (f * (h.thickness > 0.0 ? h.thickness : 1.0));
            slices.push_back(sl);
        }
    }
    return slices;
}

// Orders the slices along their normal and checks that they make one evenly spaced block; the
// transform from voxel (column, row, slice) to RAS+ millimetres.
Affine placeSlices(std::vector<Slice>& slices, const fs::path& input) {
    const Slice& s0 = slices[0];
    const VoltDicomHeader& h0 = s0.image->h;
    auto name = [](const Slice& s) {
        return s.image->file.filename().string() + (s.image->h.frames > 1 ? " frame " + std::to_string(s.frame + 1) : "");
    };
    for (const Slice& s : slices) {
        const VoltDicomHeader& h = s.image->h;
        if (h.rows != h0.rows || h.columns != h0.columns)
            scanError(input, "its slices differ in size: " + name(s0) + " is " + std::to_string(h0.columns) + "x" +
                                 std::to_string(h0.rows) + ", " + name(s) + " " + std::to_string(h.columns) + "x" +
                                 std::to_string(h.rows));
        if (h.bitsAllocated != h0.bitsAllocated || h.pixelSigned != h0.pixelSigned)
            scanError(input, "its slices differ in pixel type: " + name(s0) + " and " + name(s));
        for (int i = 0; i < 6; ++i)
            if (std::abs(s.orientation[i] - s0.orientation[i]) > 1e-4)
                scanError(input, "its slices differ in orientation: " + name(s0) + " and " + name(s) +
                                     " (a localizer's views in one series? Volt does not resample)");
        if (h.hasSpacing != h0.hasSpacing || std::abs(h.spacing[0] - h0.spacing[0]) > 1e-6 * h0.spacing[0] ||
            std::abs(h.spacing[1] - h0.spacing[1]) > 1e-6 * h0.spacing[1])
            scanError(input, "its slices differ in pixel spacing: " + name(s0) + " and " + name(s));
    }
    const Vec3 r(s0.orientation), c(s0.orientation + 3);
    if (std::abs(r.length() - 1.0) > 1e-3 || std::abs(c.length() - 1.0) > 1e-3 || std::abs(r.dot(c)) > 1e-3)
        scanError(s0.image->file, "its ImageOrientationPatient is not two perpendicular unit vectors");
    const Vec3 n = r.unit().cross(c.unit());
    for (Slice& s : slices) s.along = s.position.dot(n);
    std::stable_sort(slices.begin(), slices.end(), [](const Slice& a, const Slice& b) { return a.along < b.along; });

    const double dx = h0.hasSpacing ? h0.spacing[1] : 1.0, dy = h0.hasSpacing ? h0.spacing[0] : 1.0;
    if (!(dx > 0.0) || !(dy > 0.0)) scanError(s0.image->file, "its PixelSpacing is not positive");
    Vec3 step = n * (h0.thickness > 0.0 ? h0.thickness : std::min(dx, dy));
    const std::size_t count = slices.size();
    if (count > 1) {
        std::vector<double> gaps(count - 1);
        for (std::size_t k = 0; k + 1 < count; ++k) gaps[k] = slices[k + 1].along - slices[k].along;
        std::vector<double> sorted = gaps;
        std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
        const double typical = sorted[sorted.size() / 2];
        for (std::size_t k = 0; k + 1 < count; ++k) {
            const double tolerance = std::max(1e-3, 0.01 * std::abs(typical));
            if (gaps[k] < tolerance)
                scanError(input, "two slices lie at one place, " + shortNumber(slices[k].along) + " mm along the normal: " +
                                     name(slices[k]) + " and " + name(slices[k + 1]) +
                                     " (echoes or times of one series? Volt does not choose between them)");
            if (std::abs(gaps[k] - typical) > tolerance)
                scanError(input, "uneven slice spacing: " + name(slices[k]) + " at " + shortNumber(slices[k].along) +
                                     " mm and " + name(slices[k + 1]) + " at " + shortNumber(slices[k + 1].along) +
                                     " mm are " + shortNumber(gaps[k]) + " mm apart, the others " +
                                     shortNumber(typical) + " mm (a missing slice? Volt does not resample)");
        }
        // The slices' line: from the first to the last, which a tilted gantry slants off the normal.
        step = (slices.back().position - slices.front().position) / double(count - 1);
        for (std::size_t k = 0; k < count; ++k) {
            const Vec3 expected = slices.front().position + step * double(k);
            if ((slices[k].position - expected).length() > std::max(1e-3, 0.01 * step.length()))
                scanError(input, "its slices do not lie on one line: " + name(slices[k]) + " is at " +
                                     where(slices[k].position) + " mm, " + where(expected) + " in line with the others");
        }
    }
    // LPS+ to RAS+: x and y change sign.
    auto ras = [](const Vec3& v) { return Vec3(-v[0], -v[1], v[2]); };
    Affine m;
    const Vec3 columns[3] = {ras(r.unit() * dx), ras(c.unit() * dy), ras(step)};
    for (int a = 0; a < 3; ++a)
        for (int row = 0; row < 3; ++row) m.linear(row, a) = columns[a][row];
    m.offset = ras(slices.front().position);
    return m;
}

// Clears the bits above BitsStored (overlays in old files), sign-extending signed samples.
template <typename T>
void keepStoredBits(T* v, std::size_t n, int bits, bool isSigned) {
    constexpr int width = int(sizeof(T) * 8);
    if (bits <= 0 || bits >= width) return;
    using U = std::make_unsigned_t<T>;
    const U mask = U((U(1) << bits) - 1);
    for (std::size_t i = 0; i < n; ++i) {
        U u = U(U(v[i]) & mask);
        if (isSigned && (u >> (bits - 1)) & 1U) u = U(u | U(~mask));
        v[i] = T(u);
    }
}

void keepStoredBits(unsigned char* bytes, std::size_t n, ScalarType type, const VoltDicomHeader& h) {
    switch (type) {
    case ScalarType::UInt8: keepStoredBits(bytes, n, h.bitsStored, false); break;
    case ScalarType::Int8: keepStoredBits(reinterpret_cast<std::int8_t*>(bytes), n, h.bitsStored, true); break;
    case ScalarType::UInt16: keepStoredBits(reinterpret_cast<std::uint16_t*>(bytes), n, h.bitsStored, false); break;
    case ScalarType::Int16: keepStoredBits(reinterpret_cast<std::int16_t*>(bytes), n, h.bitsStored, true); break;
    case ScalarType::UInt32: keepStoredBits(reinterpret_cast<std::uint32_t*>(bytes), n, h.bitsStored, false); break;
    case ScalarType::Int32: keepStoredBits(reinterpret_cast<std::int32_t*>(bytes), n, h.bitsStored, true); break;
    default: break;
    }
}

double storedValue(const unsigned char* p, ScalarType type) {
    switch (type) {
    case ScalarType::UInt8: return *p;
    case ScalarType::Int8: return double(loadSwapped<std::int8_t>(p, false));
    case ScalarType::UInt16: return loadSwapped<std::uint16_t>(p, false);
    case ScalarType::Int16: return loadSwapped<std::int16_t>(p, false);
    case ScalarType::UInt32: return loadSwapped<std::uint32_t>(p, false);
    case ScalarType::Int32: return loadSwapped<std::int32_t>(p, false);
    default: return 0.0;
    }
}

// What the volume keeps of the series.
ScanArray& finish(ScanArray& scan, const VoltDicomHeader& h0, ScalarType stored) {
    scan.extra["source_type"] = toString(stored);
    scan.extra["units"] = "mm";
    if (*h0.modality) scan.extra["modality"] = h0.modality;
    if (std::string(h0.modality) == "CT") scan.extra["value_units"] = "HU";
    if (*h0.description) scan.extra["series_description"] = h0.description;
    if (h0.seriesNumber >= 0) scan.extra["series_number"] = std::to_string(h0.seriesNumber);
    return scan;
}

// Decodes the series' files into their slices' places: each file once (a multi-frame file's
// frames in the order of their positions), rescaled slice by slice when the slices' rescales
// differ. Holds copies of what it needs, as toVolume may call it after the reader returns.
struct Decoder {
    struct File {
        fs::path path;
        VoltDicomHeader h;
        std::vector<std::size_t> places;  ///< each frame's slice
    };
    std::vector<File> files;
    std::vector<std::size_t> fileOf;  ///< each slice's file
    std::vector<std::pair<double, double>> rescale;  ///< each slice's slope and intercept
    ScalarType stored;
    std::size_t pixels, storedSlice, outSlice;
    bool oneRescale = true;
    std::optional<Progress> progress;

    Decoder(const std::vector<Slice>& slices, ScalarType type, std::size_t perSlice)
        : fileOf(slices.size()), stored(type), pixels(perSlice), storedSlice(perSlice * sizeOf(type)) {
        std::map<const Image*, std::size_t> index;
        for (std::size_t k = 0; k < slices.size(); ++k) {
            const Slice& sl = slices[k];
            auto [it, added] = index.emplace(sl.image, files.size());
            if (added) files.push_back({sl.image->file, sl.image->h, std::vector<std::size_t>(std::size_t(std::max(1, sl.image->h.frames)))});
            files[it->second].places[std::size_t(sl.frame)] = k;
            fileOf[k] = it->second;
            rescale.emplace_back(sl.slope, sl.intercept);
            oneRescale &= sl.slope == slices[0].slope && sl.intercept == slices[0].intercept;
        }
        outSlice = pixels * (oneRescale ? sizeOf(type) : sizeof(float));
        progress.emplace("import", slices.size());
    }

    template <typename Place>
    void decode(std::size_t i, Place place) {
        const File& file = files[i];
        const std::size_t frames = file.places.size();
        // Straight into place when the file's frames are one run of slices in order, unscaled.
        bool inPlace = oneRescale;
        for (std::size_t f = 0; f < frames; ++f) inPlace &= file.places[f] == file.places[0] + f;
        std::vector<unsigned char> decoded;
        unsigned char* out = inPlace ? place(file.places[0]) : (decoded.resize(frames * storedSlice), decoded.data());
        char err[512] = "";
        if (plugin().pixels(file.path.c_str(), &file.h, out, frames * storedSlice, err, sizeof err) != 0)
            scanError(file.path, err);
        keepStoredBits(out, frames * pixels, stored, file.h);
        for (std::size_t f = 0; f < frames && !inPlace; ++f) {
            const auto [slope, intercept] = rescale[file.places[f]];
            unsigned char* to = place(file.places[f]);
            const unsigned char* from = decoded.data() + f * storedSlice;
            if (oneRescale) {
                std::memcpy(to, from, storedSlice);
            } else {
                float* values = reinterpret_cast<float*>(to);
                for (std::size_t p = 0; p < pixels; ++p)
                    values[p] = float(slope * storedValue(from + p * sizeOf(stored), stored) + intercept);
            }
        }
        if (progress) progress->advance(frames);
    }
};

}  // namespace

bool claimsDicom(const fs::path& input) {
    std::error_code ec;
    if (fs::is_directory(input, ec) || isDicomdir(input)) return true;
    unsigned char head[132] = {};
    std::FILE* f = std::fopen(input.c_str(), "rb");
    if (!f) return false;
    const bool magic = std::fread(head, 1, sizeof head, f) == sizeof head && std::memcmp(head + 128, "DICM", 4) == 0;
    std::fclose(f);
    return magic;
}

ScanArray readDicom(const fs::path& input, const ImportOptions& options) {
    const std::vector<Image> images = imagesOf(candidates(input), input);
    const std::vector<Series> series = seriesOf(images);
    const Series& s = chosen(series, input, options, images);
    const ScalarType stored = checkedType(*s.images[0]);
    for (const Image* im : s.images) checkedType(*im);
    std::vector<Slice> slices = slicesOf(s);
    ScanArray scan;
    scan.worldFromIndex = placeSlices(slices, input);
    const VoltDicomHeader& h0 = s.images[0]->h;
    scan.dims = {h0.columns, h0.rows, std::int64_t(slices.size())};

    auto decoder = std::make_shared<Decoder>(slices, stored, std::size_t(h0.columns) * std::size_t(h0.rows));
    scan.type = decoder->oneRescale ? stored : ScalarType::Float32;
    if (decoder->oneRescale) scan.slope = slices[0].slope, scan.intercept = slices[0].intercept;
    // libjpeg, under GDCM's JPEG baseline and extended codecs, prints its warnings on stderr
    // (a 12-bit image's "Unsupported JPEG data precision 12", though it decodes it): such files
    // are decoded one at a time, up front, with stderr held.
    bool noisy = false;
    for (const Image* im : s.images) noisy |= std::string_view(im->h.transferSyntax).starts_with("1.2.840.10008.1.2.4.5");
    const double total = double(decoder->outSlice) * double(slices.size());
    if (const std::string why = tooMuchMemory(2.0 * double(decoder->pixels) * double(slices.size()) * 4.0);
        !why.empty())
        scanError(input, "importing its " + std::to_string(slices.size()) + " slices " + why);
    if (!noisy && slices.size() == s.images.size()) {
        // A slice a file: decoded as toVolume asks for each slab of 8, so that no more than the
        // slabs being built are held besides the volume.
        scan.slabs = [decoder](std::int64_t z0, std::int64_t count, unsigned char* out) {
            for (std::int64_t k = z0; k < z0 + count; ++k)
                decoder->decode(decoder->fileOf[std::size_t(k)],
                                [&](std::size_t slice) { return out + std::size_t(std::int64_t(slice) - z0) * decoder->outSlice; });
        };
        return finish(scan, h0, stored);
    }
    if (const std::string why = tooMuchMemory(total + double(decoder->pixels) * double(slices.size()) * 4.0);
        !why.empty())
        scanError(input, "importing its " + std::to_string(slices.size()) + " slices " + why);
    scan.bytes.resize(std::size_t(total));
    std::optional<QuietStderr> quiet;
    if (noisy) quiet.emplace();
    decoder->progress.emplace("import", slices.size(), !noisy);
    auto decode = [&](std::size_t i) {
        decoder->decode(i, [&](std::size_t slice) { return scan.bytes.data() + slice * decoder->outSlice; });
    };
    if (noisy)
        for (std::size_t i = 0; i < decoder->files.size(); ++i) decode(i);
    else
        tbb::parallel_for(std::size_t(0), decoder->files.size(), decode);
    decoder->progress.reset();
    quiet.reset();
    return finish(scan, h0, stored);
}

}  // namespace volt
