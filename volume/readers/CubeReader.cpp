// Gaussian cube (.cube, .cube.gz; written by Gaussian, ORCA, Psi4, Quantum ESPRESSO, CP2K, ...):
// two comment lines; the atom count (negative: orbital numbers follow the atoms), the origin and
// optionally the number of values a point; three lines of a count and an axis vector (counts
// positive: Bohr; negative: Angstrom); a line per atom (Z, charge, x, y, z); then the values, the
// third axis fastest, several data sets interleaved at each point. The axes may be oblique (a
// crystal's cell): they become the volume's transform, in the file's units. `--select N` picks
// data set N (from 0); the values keep their signs.

#include "util/InputChecks.h"
#include "util/TextCursor.h"
#include "volume/ScanImport.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

namespace volt {
namespace fs = std::filesystem;

namespace {

// The most text a cube file can need, from its header once read: its atoms and data sets, and
// its points (lines 3 to 6); until then, a header's allowance.
double declaredBytes(std::string_view text) {
    std::size_t at = 0;
    long long first[6] = {0, 0, 0, 0, 0, 0}, sets = 1;
    for (int line = 0; line < 6; ++line) {
        const std::size_t end = text.find('\n', at);
        if (end == std::string_view::npos) return textBytesFor(0.0);
        const std::string row(text.substr(at, end - at));
        if (line >= 2) {
            double x[3];
            long long more = 1;
            const int read = std::sscanf(row.c_str(), "%lld %lf %lf %lf %lld", &first[line], &x[0], &x[1], &x[2], &more);
            if (read < 1) return textBytesFor(0.0);  // the parser says what is wrong
            if (line == 2 && read == 5) sets = more;  // the values a point
        }
        at = end + 1;
    }
    const double points = std::abs(double(first[3]) * double(first[4]) * double(first[5]));
    return textBytesFor(std::abs(double(first[2])) * 5.0 + points * double(std::max(sets, 1LL)));
}

}  // namespace

ScanArray readCube(const fs::path& path, const ImportOptions& options) {
    const int select = options.select.value_or(0);
    const std::vector<unsigned char> bytes = readFileBytes(path, declaredBytes);
    TextCursor in(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path.string(),
                  0, raiseVolumeError);
    in.restOfLine(), in.restOfLine();  // two comment lines
    const long long atoms = in.integer("the atom count", -1000000, 1000000);
    openvdb::Vec3d origin;
    for (int a = 0; a < 3; ++a) origin[a] = in.numberOnLine("the origin");
    long long sets = in.moreOnLine() ? in.integer("the values per point", 1, 1000000) : 1;
    ScanArray scan;
    int negative = 0;
    for (int a = 0; a < 3; ++a) {
        const long long n = in.integer("a point count", -(1LL << 30), 1LL << 30);
        if (n == 0) in.fail("a point count must not be 0");
        negative += n < 0;
        scan.dims[a] = std::abs(n);
        for (int c = 0; c < 3; ++c) scan.worldFromIndex.linear(c, a) = in.numberOnLine("an axis vector");
    }
    if (negative % 3)
        scanError(path,
                  "the point counts (lines 4 to 6) must all be positive (Bohr) or all negative (Angstrom)");
    scan.worldFromIndex.offset = origin;
    std::string atomList;
    for (long long i = 0; i < std::abs(atoms); ++i) {
        const long long z = in.integer("an atomic number", 0, 200);
        in.numberOnLine("an atom's charge");
        openvdb::Vec3d p;
        for (int c = 0; c < 3; ++c) p[c] = in.numberOnLine("an atom's position");
        if (i < 10000)
            atomList += (atomList.empty() ? "" : "; ") + std::to_string(z) + " " + shortNumber(p[0]) + " " +
                        shortNumber(p[1]) + " " + shortNumber(p[2]);
    }
    if (atoms < 0) {  // orbital numbers: a count, then the numbers
        sets = in.integer("the orbital count", 1, 1000000);
        for (long long i = 0; i < sets; ++i) in.integer("an orbital number", -(1LL << 30), 1LL << 30);
    }
    if (select < 0 || select >= sets)
        scanError(path, "has " + std::to_string(sets) + " data set(s); there is no data set " +
                            std::to_string(select));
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
                for (long long s = 0; s < sets; ++s) {
                    const double v = in.number("a value");
                    if (s == select) out[i + nx * (j + ny * k)] = float(v);
                }
    if (!in.atEnd()) in.word(), in.fail("more values than its grid holds");
    scan.extra["units"] = negative ? "angstrom" : "bohr";
    scan.extra["atoms"] = atomList;
    scan.extra["data_sets"] = std::to_string(sets);
    scan.extra["data_set"] = std::to_string(select);
    return scan;
}

}  // namespace volt
