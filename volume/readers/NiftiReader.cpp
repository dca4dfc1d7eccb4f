// NIfTI-1 (https://nifti.nimh.nih.gov/nifti-1): a 348-byte header, then the samples - in the
// same file from vox_offset ("n+1"), or in a .img beside the .hdr ("ni1"). Orientation from the
// sform when set, else the qform quaternion, else the voxel sizes alone; scl_slope/scl_inter
// applied to the values.

#include "util/InputChecks.h"
#include "volume/ScanImport.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace volt {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kHeaderSize = 348;

// Fields of the header, in its byte order.
class Header {
public:
    Header(const std::vector<unsigned char>& bytes, bool swap) : bytes_(bytes), swap_(swap) {}
    template <typename T>
    T at(std::size_t offset) const {
        return loadSwapped<T>(&bytes_[offset], swap_);
    }
    std::int16_t i16(std::size_t offset) const { return at<std::int16_t>(offset); }
    float f32(std::size_t offset) const { return at<float>(offset); }

private:
    const std::vector<unsigned char>& bytes_;
    bool swap_;
};

ScalarType niftiType(int code, const fs::path& path) {
    switch (code) {
    case 2: return ScalarType::UInt8;
    case 4: return ScalarType::Int16;
    case 8: return ScalarType::Int32;
    case 16: return ScalarType::Float32;
    case 64: return ScalarType::Float64;
    case 256: return ScalarType::Int8;
    case 512: return ScalarType::UInt16;
    case 768: return ScalarType::UInt32;
    case 1024: return ScalarType::Int64;
    case 1280: return ScalarType::UInt64;
    default: scanError(path, "NIfTI datatype " + std::to_string(code) + " is not a scalar type Volt imports");
    }
}

// The index-to-world map of the header (NIfTI's method 3, 2 or 1, in that order).
Affine orientation(const Header& h, const std::array<double, 3>& spacing) {
    Affine m = spacingTransform(spacing);
    if (h.i16(254) > 0) {  // sform: the three rows as given
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) (c < 3 ? m.linear(r, c) : m.offset[r]) = h.f32(280 + 16 * r + 4 * c);
    } else if (h.i16(252) > 0) {  // qform: a rotation quaternion, qfac and an offset
        const double b = h.f32(256), c = h.f32(260), d = h.f32(264);
        const double a = std::sqrt(std::max(0.0, 1.0 - (b * b + c * c + d * d)));
        const double qfac = h.f32(76) < 0.0f ? -1.0 : 1.0;
        const double rot[3][3] = {{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
                                  {2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)},
                                  {2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b}};
        const double scale[3] = {spacing[0], spacing[1], spacing[2] * qfac};
        for (int r = 0; r < 3; ++r) {
            for (int col = 0; col < 3; ++col) m.linear(r, col) = rot[r][col] * scale[col];
            m.offset[r] = h.f32(268 + 4 * r);
        }
    }
    return m;
}

}  // namespace

ScanArray readNifti(const fs::path& path, const ImportOptions& options) {
    const int frame = options.frame;
    std::vector<unsigned char> bytes = readFileBytes(path);
    if (bytes.size() < kHeaderSize)
        scanError(path, "truncated NIfTI header (" + std::to_string(bytes.size()) + " bytes)");
    std::int32_t size;
    std::memcpy(&size, bytes.data(), 4);
    const bool swap = size != std::int32_t(kHeaderSize);
    const Header h(bytes, swap);
    if (h.at<std::int32_t>(0) != std::int32_t(kHeaderSize))
        scanError(path, "not a NIfTI-1 file (header size is not 348)");
    const std::string magic(reinterpret_cast<const char*>(&bytes[344]), 3);
    if (magic != "n+1" && magic != "ni1") scanError(path, "not a NIfTI-1 file (no n+1 or ni1 magic)");

    const int rank = h.i16(40);
    if (rank < 1 || rank > 7) scanError(path, "NIfTI dim[0] is " + std::to_string(rank) + ", not 1 to 7");
    ScanArray scan;
    std::array<double, 3> spacing{1.0, 1.0, 1.0};
    for (int a = 0; a < 3; ++a) {
        scan.dims[a] = a < rank ? h.i16(42 + 2 * a) : 1;
        if (scan.dims[a] < 1)
            scanError(path, "NIfTI dimension " + std::to_string(a + 1) + " is not positive");
        const float p = std::abs(h.f32(80 + 4 * a));
        if (a < rank && !std::isfinite(p))
            scanError(path, "NIfTI pixdim[" + std::to_string(a + 1) + "] is not a finite number");
        spacing[a] = a < rank && p > 0.0f ? p : 1.0;
    }
    std::int64_t frames = 1;
    for (int a = 3; a < rank; ++a) frames *= std::max<std::int16_t>(1, h.i16(42 + 2 * a));
    if (frame < 0 || frame >= frames)
        scanError(path,
                  "has " + std::to_string(frames) + " volume(s); there is no frame " + std::to_string(frame));
    scan.type = niftiType(h.i16(70), path);
    scan.bigEndian = swap != (std::endian::native == std::endian::big);
    scan.worldFromIndex = orientation(h, spacing);
    const float slope = h.f32(112), intercept = h.f32(116);
    if (!std::isfinite(slope) || !std::isfinite(intercept))
        scanError(path, "NIfTI scl_slope or scl_inter is not a finite number");
    if (slope != 0.0f) scan.slope = slope, scan.intercept = intercept;  // a slope of 0 means no scaling

    const std::size_t volumeBytes =
        std::size_t(scan.dims[0] * scan.dims[1] * scan.dims[2]) * sizeOf(scan.type);
    std::vector<unsigned char> data;
    std::size_t offset = 0;
    if (magic == "n+1") {
        const float voxOffset = h.f32(108);
        if (!(voxOffset >= float(kHeaderSize) && voxOffset <= float(bytes.size())) ||
            voxOffset != std::floor(voxOffset))
            scanError(path, "NIfTI vox_offset " + shortNumber(voxOffset) +
                                " is not a byte offset between the header's end and the file's");
        offset = static_cast<std::size_t>(voxOffset);
        data = std::move(bytes);
    } else {  // the samples in a .img beside the .hdr, perhaps compressed
        fs::path img = path;
        if (img.extension() == ".gz") img.replace_extension();
        img.replace_extension(".img");
        std::error_code ec;
        if (!fs::exists(img, ec) && fs::exists(fs::path(img) += ".gz", ec)) img += ".gz";
        if (!fs::exists(img, ec))
            scanError(path, "its samples belong in " + img.filename().string() + ", which does not exist");
        data = readFileBytes(img);
    }
    if (double(offset) + double(frame + 1) * double(volumeBytes) > double(data.size()))
        scanError(path, "truncated: the samples need " +
                            shortNumber(double(offset) + double(frame + 1) * double(volumeBytes)) +
                            " bytes, the file has " + std::to_string(data.size()));
    offset += static_cast<std::size_t>(frame) * volumeBytes;
    if (data.size() < offset + volumeBytes)
        scanError(path, "truncated: the samples need " + std::to_string(offset + volumeBytes) +
                            " bytes, the file has " + std::to_string(data.size()));
    scan.bytes.assign(data.begin() + std::ptrdiff_t(offset),
                      data.begin() + std::ptrdiff_t(offset + volumeBytes));
    return scan;
}

}  // namespace volt
