// Gaussian cube (.cube, .cube.gz; written by Gaussian, ORCA, Psi4, Quantum ESPRESSO, CP2K, ...):
// two comment lines; the atom count (negative: orbital numbers follow the atoms), the origin and
// optionally the number of values a point; three lines of a count and an axis vector (counts
// positive: Bohr; negative: Angstrom); a line per atom (Z, charge, x, y, z); then the values, the
// third axis fastest, several data sets interleaved at each point. The axes may be oblique (a
// crystal's cell): they become the volume's transform, in the file's units. `--select N` picks
// data set N (from 0); the values keep their signs.

#include "util/InputChecks.h"
#include "volume/ScanImport.h"

#include <charconv>
#include <cmath>

namespace volt {
namespace fs = std::filesystem;

namespace {

// The text, read number by number with the line and column of each, for errors.
class Cursor {
public:
    Cursor(const fs::path& path, const std::vector<unsigned char>& bytes)
        : path_(path), p_(reinterpret_cast<const char*>(bytes.data())), end_(p_ + bytes.size()) {}

    [[noreturn]] void fail(const std::string& message) const {
        throw VolumeError(path_.string() + ":" + std::to_string(line_) + ":" + std::to_string(col()) + ": " +
                          message);
    }
    /// The rest of the line, and the next line begun.
    std::string line() {
        const char* start = p_;
        while (p_ < end_ && *p_ != '\n') ++p_;
        std::string text(start, p_);
        if (p_ < end_) newline();
        return text;
    }
    /// The next number on this line (`sameLine`) or after any blank space.
    double number(const char* what, bool sameLine) {
        while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || (!sameLine && *p_ == '\n')))
            *p_ == '\n' ? newline() : void(++p_);
        if (p_ == end_ || *p_ == '\n')
            fail(std::string("expected ") + what + (p_ == end_ ? ", the file ends" : ""));
        double v = 0.0;
        const char* start = p_;
        const auto [next, ec] = std::from_chars(p_, end_, v);
        if (ec == std::errc::result_out_of_range) fail(std::string(what) + " is too large to be a number");
        if (ec != std::errc() || (next < end_ && !std::isspace(static_cast<unsigned char>(*next)))) {
            const char* token = start;
            while (token < end_ && token - start < 20 && !std::isspace(static_cast<unsigned char>(*token)))
                ++token;
            fail(std::string("expected ") + what + ", found " + printable(std::string(start, token)));
        }
        if (!std::isfinite(v)) fail(std::string(what) + " must be a finite number");
        p_ = next;
        return v;
    }
    long whole(const char* what, long lo, long hi, bool sameLine) {
        const double v = number(what, sameLine);
        if (v != std::floor(v) || v < double(lo) || v > double(hi))
            fail(std::string(what) + " must be a whole number from " + std::to_string(lo) + " to " +
                 std::to_string(hi));
        return long(v);
    }
    /// Whether anything but blank space is left on the line.
    bool moreOnLine() const {
        for (const char* q = p_; q < end_ && *q != '\n'; ++q)
            if (!std::isspace(static_cast<unsigned char>(*q))) return true;
        return false;
    }
    bool moreInFile() const {
        for (const char* q = p_; q < end_; ++q)
            if (!std::isspace(static_cast<unsigned char>(*q))) return true;
        return false;
    }

private:
    void newline() { ++p_, ++line_, lineStart_ = p_; }
    long col() const { return long(p_ - lineStart_) + 1; }

    const fs::path& path_;
    const char* p_;
    const char* end_;
    const char* lineStart_ = p_;
    long line_ = 1;
};

}  // namespace

ScanArray readCube(const fs::path& path, const ImportOptions& options) {
    const std::vector<unsigned char> bytes = readFileBytes(path);
    Cursor in(path, bytes);
    in.line(), in.line();  // two comment lines
    const long atoms = in.whole("the atom count", -1000000, 1000000, true);
    openvdb::Vec3d origin;
    for (int a = 0; a < 3; ++a) origin[a] = in.number("the origin", true);
    long sets = in.moreOnLine() ? in.whole("the values per point", 1, 1000000, true) : 1;
    in.line();
    ScanArray scan;
    int negative = 0;
    for (int a = 0; a < 3; ++a) {
        const long n = in.whole("a point count", -(1L << 30), 1L << 30, false);
        if (n == 0) in.fail("a point count must not be 0");
        negative += n < 0;
        scan.dims[a] = std::abs(n);
        for (int c = 0; c < 3; ++c) scan.worldFromIndex.linear(c, a) = in.number("an axis vector", true);
    }
    if (negative % 3)
        scanError(path,
                  "the point counts (lines 4 to 6) must all be positive (Bohr) or all negative (Angstrom)");
    scan.worldFromIndex.offset = origin;
    std::string atomList;
    for (long i = 0; i < std::abs(atoms); ++i) {
        const long z = in.whole("an atomic number", 0, 200, false);
        in.number("an atom's charge", true);
        openvdb::Vec3d p;
        for (int c = 0; c < 3; ++c) p[c] = in.number("an atom's position", true);
        if (i < 10000)
            atomList += (atomList.empty() ? "" : "; ") + std::to_string(z) + " " + shortNumber(p[0]) + " " +
                        shortNumber(p[1]) + " " + shortNumber(p[2]);
    }
    if (atoms < 0) {  // orbital numbers: a count, then the numbers
        sets = in.whole("the orbital count", 1, 1000000, false);
        for (long i = 0; i < sets; ++i) in.whole("an orbital number", -(1L << 30), 1L << 30, false);
    }
    if (options.select < 0 || options.select >= sets)
        scanError(path, "has " + std::to_string(sets) + " data set(s); there is no data set " +
                            std::to_string(options.select));
    const double points = double(scan.dims[0]) * double(scan.dims[1]) * double(scan.dims[2]);
    if (const std::string why = tooMuchMemory(points * 4.0 * 3.0); !why.empty())
        scanError(path, "a " + std::to_string(scan.dims[0]) + "x" + std::to_string(scan.dims[1]) + "x" +
                            std::to_string(scan.dims[2]) + " grid " + why);
    // At least a character and a space a value: a grid larger than the text is truncated.
    if (points * double(sets) * 2.0 > double(bytes.size()) + 2.0)
        scanError(path, "truncated: its " + shortNumber(points * double(sets)) + " values cannot fit in " +
                            std::to_string(bytes.size()) + " bytes");

    // The file's order: x slowest, z fastest; the array's: x fastest.
    scan.type = ScalarType::Float32;
    scan.bytes.resize(std::size_t(points) * sizeof(float));
    float* out = reinterpret_cast<float*>(scan.bytes.data());
    const std::size_t nx = scan.dims[0], ny = scan.dims[1], nz = scan.dims[2];
    for (std::size_t i = 0; i < nx; ++i)
        for (std::size_t j = 0; j < ny; ++j)
            for (std::size_t k = 0; k < nz; ++k)
                for (long s = 0; s < sets; ++s) {
                    const double v = in.number("a value", false);
                    if (s == options.select) out[i + nx * (j + ny * k)] = float(v);
                }
    if (in.moreInFile()) in.fail("more values than its grid holds");
    scan.extra["units"] = negative ? "angstrom" : "bohr";
    scan.extra["atoms"] = atomList;
    scan.extra["data_sets"] = std::to_string(sets);
    scan.extra["data_set"] = std::to_string(options.select);
    return scan;
}

}  // namespace volt
