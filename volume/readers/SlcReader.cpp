// VolVis .slc: a text header (magic 11111, the three sizes, bits per voxel, the voxel spacing,
// unit type, data origin, modification, compression), an RGB icon ("W H X" then three planes
// of W*H bytes), then 8-bit slices - raw, or each "SIZE X" and SIZE bytes of run-length code
// (a byte c: c & 0x7f samples, copied literally when c & 0x80, else one repeated; 0 ends).

#include "util/InputChecks.h"
#include "volume/ScanImport.h"

#include <cmath>

#include <cctype>
#include <cstdlib>

namespace volt {
namespace fs = std::filesystem;

namespace {

// Reads the text fields of the header one at a time.
class Cursor {
public:
    Cursor(const std::vector<unsigned char>& bytes, const fs::path& path) : bytes_(bytes), path_(path) {}
    std::string word(const char* what) {
        while (at_ < bytes_.size() && std::isspace(bytes_[at_])) ++at_;
        const std::size_t start = at_;
        while (at_ < bytes_.size() && !std::isspace(bytes_[at_])) ++at_;
        if (start == at_) scanError(path_, std::string("truncated SLC header (no ") + what + ")");
        return std::string(bytes_.begin() + std::ptrdiff_t(start), bytes_.begin() + std::ptrdiff_t(at_));
    }
    long integer(const char* what) {
        const std::string w = word(what);
        char* end = nullptr;
        const long v = std::strtol(w.c_str(), &end, 10);
        if (*end || w.size() > 18)
            scanError(path_, std::string("SLC ") + what + " " + printable(w) + " is not an integer");
        return v;
    }
    double real(const char* what) {
        const std::string w = word(what);
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (*end || !std::isfinite(v))
            scanError(path_, std::string("SLC ") + what + " " + printable(w) + " is not a finite number");
        return v;
    }
    void expect(const char* marker, const char* what) {
        if (word(what) != marker)
            scanError(path_, std::string("SLC ") + what + " is not followed by '" + marker + "'");
        if (at_ < bytes_.size()) ++at_;  // the single separator before binary data
    }
    std::size_t remaining() const { return bytes_.size() - at_; }
    const unsigned char* take(std::size_t n, const char* what) {
        if (bytes_.size() - at_ < n)
            scanError(path_, std::string("truncated SLC file (in the ") + what + ")");
        const unsigned char* p = &bytes_[at_];
        at_ += n;
        return p;
    }

private:
    const std::vector<unsigned char>& bytes_;
    const fs::path& path_;
    std::size_t at_ = 0;
};

}  // namespace

ScanArray readSlc(const fs::path& path, const ImportOptions&) {
    const std::vector<unsigned char> bytes = readFileBytes(path);
    Cursor in(bytes, path);
    if (bytes.size() < 5 || std::string(bytes.begin(), bytes.begin() + 5) != "11111" ||
        in.word("magic number") != "11111")
        scanError(path, "not a VolVis SLC file (magic number is not 11111)");
    ScanArray scan;
    for (auto& d : scan.dims) d = in.integer("size");
    if (const long bits = in.integer("bits per voxel"); bits != 8)
        scanError(path, "SLC with " + std::to_string(bits) + " bits per voxel; the format stores 8");
    std::array<double, 3> spacing;
    for (auto& s : spacing) s = in.real("voxel spacing");
    for (const char* skipped : {"unit type", "data origin", "data modification"}) in.integer(skipped);
    const long compression = in.integer("compression");
    if (compression != 0 && compression != 1)
        scanError(path, "unknown SLC compression " + std::to_string(compression));
    scan.worldFromIndex = spacingTransform(spacing);
    for (auto d : scan.dims)
        if (d < 1 || d > 65536) scanError(path, "SLC size " + std::to_string(d) + " is out of range");

    const long iconW = in.integer("icon width"), iconH = in.integer("icon height");
    in.expect("X", "icon size");
    if (iconW < 0 || iconH < 0 || iconW > 4096 || iconH > 4096)
        scanError(path, "SLC icon size is out of range");
    in.take(3 * std::size_t(iconW) * std::size_t(iconH), "icon");

    const std::size_t plane = std::size_t(scan.dims[0]) * std::size_t(scan.dims[1]);
    // Raw slices hold a byte a sample, run-length code at most 127 samples a byte.
    const double samples = double(plane) * double(scan.dims[2]);
    if (samples > double(in.remaining()) * (compression == 0 ? 1.0 : 127.0))
        scanError(path, "truncated SLC file: " + std::to_string(scan.dims[0]) + "x" +
                            std::to_string(scan.dims[1]) + "x" + std::to_string(scan.dims[2]) +
                            " samples do not fit in its " + std::to_string(in.remaining()) +
                            " bytes of slices");
    if (const std::string why = tooMuchMemory(samples * 9.0); !why.empty())
        scanError(path, "importing it " + why);
    scan.bytes.resize(plane * std::size_t(scan.dims[2]));
    for (std::int64_t z = 0; z < scan.dims[2]; ++z) {
        unsigned char* out = &scan.bytes[std::size_t(z) * plane];
        if (compression == 0) {
            std::copy_n(in.take(plane, "slices"), plane, out);
            continue;
        }
        const long size = in.integer("compressed slice size");
        in.expect("X", "compressed slice size");
        if (size < 0) scanError(path, "negative SLC slice size");
        const unsigned char* code = in.take(std::size_t(size), "slices");
        std::size_t at = 0, filled = 0;
        for (;;) {
            if (at >= std::size_t(size))
                scanError(path, "SLC slice " + std::to_string(z) + " ends without its end code");
            const unsigned char c = code[at++];
            const std::size_t run = c & 0x7f;
            if (run == 0) break;
            const std::size_t need = (c & 0x80) ? run : 1;
            if (filled + run > plane || at + need > std::size_t(size))
                scanError(path, "SLC slice " + std::to_string(z) + " decodes past its size");
            if (c & 0x80)
                std::copy_n(code + at, run, out + filled);
            else
                std::fill_n(out + filled, run, code[at]);
            at += need;
            filled += run;
        }
        if (filled != plane)
            scanError(path, "SLC slice " + std::to_string(z) + " decodes to " + std::to_string(filled) +
                                " samples, not " + std::to_string(plane));
    }
    return scan;
}

}  // namespace volt
