// OFF (Geomview's Object File Format), ASCII, read by Volt itself: the header OFF, COFF, NOFF or
// CNOFF, the vertex, face and edge counts, the vertices (with normals after N, colors after C:
// bytes as sRGB, or floats in [0, 1] as linear), then one face a line, "n i0 ... i(n-1)" and an
// optional color that is skipped. Counts are checked against what the file can hold before
// anything is allocated.
#include "voxelize/MeshReader.h"

#include "util/ColorSpace.h"
#include "util/InputChecks.h"
#include "util/TextCursor.h"

#include <limits>

namespace volt {
namespace fs = std::filesystem;

TriangleMesh readOff(const fs::path& path) {
    const std::string file = readWholeFile(path);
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
            openvdb::Vec3s c;
            bool bytes = false;
            for (int a = 0; a < 3; ++a) {
                const double x = in.number("a color component");
                c[a] = float(x);
                bytes |= x > 1.0;
            }
            for (int a = 0; a < 3; ++a) c[a] = bytes ? srgbToLinear(c[a] / 255.0f) : c[a];
            for (std::string_view extra = in.wordOnLine(); !extra.empty(); extra = in.wordOnLine()) {
            }  // alpha
            vertexColors.push_back(c);
        }
    }
    std::vector<unsigned> corners;
    for (long long f = 0; f < nf; ++f) {
        const long long n = in.integer("a face's corner count", 3, nv);
        corners.clear();
        for (long long k = 0; k < n; ++k)
            corners.push_back(static_cast<unsigned>(in.integer("a vertex index", 0, nv - 1)));
        for (std::string_view extra = in.wordOnLine(); !extra.empty(); extra = in.wordOnLine()) {
        }  // the face's color
        appendFan(mesh, corners, colors ? &vertexColors : nullptr);
    }
    return mesh;
}

}  // namespace volt
