// OFF (Geomview's Object File Format), ASCII, read by Volt itself: the header OFF, COFF, NOFF or
// CNOFF, the vertex, face and edge counts, the vertices (with normals after N, colors after C:
// bytes as sRGB, or floats in [0, 1] as linear; an alpha may follow), then one face a line,
// "n i0 ... i(n-1)" and an optional color, checked and not used. Counts are checked against what the file can hold before
// anything is allocated.
#include "mesh/MeshReader.h"
#include "util/WholeFile.h"

#include "util/ColorSpace.h"
#include "util/InputChecks.h"
#include "util/TextCursor.h"

#include <cmath>
#include <limits>

namespace volt {
namespace fs = std::filesystem;

namespace {

// OFF colors are floats in [0, 1], or bytes 0 to 255 when any component is above 1. True for bytes.
bool checkColor(const TextCursor& in, const double* rgba, int count) {
    bool bytes = false;
    for (int a = 0; a < count; ++a) bytes |= rgba[a] > 1.0;
    for (int a = 0; a < count; ++a)
        if (bytes ? !(rgba[a] >= 0.0 && rgba[a] <= 255.0 && rgba[a] == std::floor(rgba[a]))
                  : !(rgba[a] >= 0.0 && rgba[a] <= 1.0))
            in.fail("color component " + shortNumber(rgba[a]) + " is neither in [0, 1] nor a byte 0 to 255");
    return bytes;
}

}  // namespace

TriangleMesh readOff(const fs::path& path) {
    const std::string file = readWholeFile(path, raiseMeshError);
    TextCursor in(file, path.string(), '#', raiseMeshError);
    const std::string_view header = in.word();
    if (header.size() < 3 || header.substr(header.size() - 3) != "OFF")
        in.fail("not an OFF file (it does not start with OFF, COFF, NOFF or CNOFF)");
    const std::string_view prefix = header.substr(0, header.size() - 3);
    if (prefix != "" && prefix != "C" && prefix != "N" && prefix != "CN" && prefix != "NC")
        in.fail("the " + printable(header) + " variant of OFF is not supported (OFF, COFF, NOFF or CNOFF)");
    const bool colors = prefix.find('C') != std::string_view::npos,
               normals = prefix.find('N') != std::string_view::npos;
    // Every vertex and face takes at least two characters a number.
    const long long most = static_cast<long long>(file.size() / 2);
    const long long nv = in.integer("the vertex count", 0, most);
    const long long nf = in.integer("the face count", 0, most);
    in.integer("the edge count", 0, std::numeric_limits<long long>::max());
    if (double(nv) * (3 + 3 * normals + 3 * colors) + double(nf) * 4 > double(in.remaining()) / 2 + 1)
        in.fail(std::to_string(nv) + " vertices and " + std::to_string(nf) +
                " faces are more than the rest of the file holds");

    TriangleMesh mesh;
    std::vector<openvdb::Vec3s> vertexColors;
    mesh.positions.reserve(std::size_t(nv));
    for (long long v = 0; v < nv; ++v) {
        openvdb::Vec3d p;
        for (int a = 0; a < 3; ++a) p[a] = in.number("a vertex coordinate");
        mesh.positions.push_back(p);
        if (normals)
            for (int a = 0; a < 3; ++a) in.number("a normal component");
        if (colors) {
            double rgba[4] = {in.number("a color component"), in.numberOnLine("a color component"),
                              in.numberOnLine("a color component"), 1.0};
            const int count = in.moreOnLine() ? 4 : 3;
            if (count == 4) rgba[3] = in.numberOnLine("an alpha");
            const bool bytes = checkColor(in, rgba, count);
            openvdb::Vec3s c;
            for (int a = 0; a < 3; ++a) c[a] = bytes ? srgbToLinear(float(rgba[a] / 255.0)) : float(rgba[a]);
            vertexColors.push_back(c);
        }
        if (in.moreOnLine()) in.wordOnLine(), in.fail("more numbers on a vertex line than its header's variant takes");
    }
    std::vector<unsigned> corners;
    for (long long f = 0; f < nf; ++f) {
        const long long n = in.integer("a face's corner count", 3, nv);
        corners.clear();
        for (long long k = 0; k < n; ++k)
            corners.push_back(static_cast<unsigned>(in.integerOnLine("a vertex index", 0, nv - 1)));
        // An optional color of the face: Volt colors by vertex, but the numbers must be a color.
        double rgba[4];
        int count = 0;
        while (count < 4 && in.moreOnLine()) rgba[count++] = in.numberOnLine("a face color component");
        if (in.moreOnLine()) in.wordOnLine(), in.fail("more numbers on a face line than its corners and a color");
        if (count == 1 || count == 2) in.fail("a face color needs 3 or 4 components");
        if (count > 0) checkColor(in, rgba, count);
        appendFan(mesh, corners, colors ? &vertexColors : nullptr);
    }
    return mesh;
}

}  // namespace volt
