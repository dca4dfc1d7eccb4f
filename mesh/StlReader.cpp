// STL, ASCII or binary, read by Volt itself. A file is binary when its size is exactly 84 bytes
// plus 50 for each triangle its header counts, ASCII when it starts with "solid" and is not;
// anything else is an error. Each corner is a vertex of its own; the mesh repair welds equal ones.
#include "mesh/MeshReader.h"
#include "util/WholeFile.h"

#include "util/InputChecks.h"
#include "util/TextCursor.h"

#include <cmath>
#include <cstring>

namespace volt {
namespace fs = std::filesystem;

namespace {

TriangleMesh readBinary(const std::string& file, const fs::path& path, std::uint32_t count) {
    TriangleMesh mesh;
    mesh.positions.reserve(std::size_t(count) * 3);
    mesh.triangles.reserve(count);
    for (std::uint32_t t = 0; t < count; ++t) {
        const char* record = file.data() + 84 + std::size_t(t) * 50;
        unsigned corners[3];
        for (int c = 0; c < 3; ++c) {
            float xyz[3];
            std::memcpy(xyz, record + 12 + 12 * c, 12);
            if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
                throw MeshError(path.string() + ": triangle " + std::to_string(t) +
                                " has a coordinate that is not a finite number");
            corners[c] = unsigned(mesh.positions.size());
            mesh.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
        }
        mesh.triangles.emplace_back(corners[0], corners[1], corners[2]);
    }
    return mesh;
}

TriangleMesh readAscii(const std::string& file, const fs::path& path) {
    TextCursor in(file, path.string(), 0, raiseMeshError);
    TriangleMesh mesh;
    auto expect = [&](std::string_view keyword) {
        const std::string_view w = in.word();
        if (w != keyword)
            in.fail("expected '" + std::string(keyword) + "', found " +
                    (w.empty() ? "the end of the file" : printable(w)));
    };
    while (!in.atEnd()) {
        expect("solid");
        in.skipLine();  // the solid's name
        for (;;) {
            const std::string_view w = in.word();
            if (w == "endsolid") {
                in.skipLine();
                break;
            }
            if (w != "facet")
                in.fail("expected 'facet' or 'endsolid', found " +
                        (w.empty() ? "the end of the file" : printable(w)));
            expect("normal");
            for (int a = 0; a < 3; ++a) in.number("a normal component");
            expect("outer");
            expect("loop");
            std::vector<unsigned> corners;
            for (std::string_view v = in.word(); v != "endloop"; v = in.word()) {
                if (v != "vertex")
                    in.fail("expected 'vertex' or 'endloop', found " +
                            (v.empty() ? "the end of the file" : printable(v)));
                openvdb::Vec3d p;
                for (int a = 0; a < 3; ++a) p[a] = in.number("a vertex coordinate");
                corners.push_back(unsigned(mesh.positions.size()));
                mesh.positions.push_back(p);
            }
            if (corners.size() < 3) in.fail("a facet needs at least 3 vertices");
            expect("endfacet");
            appendFan(mesh, corners, nullptr);
        }
    }
    return mesh;
}

}  // namespace

TriangleMesh readStl(const fs::path& path) {
    const std::string file = readWholeFile(path, raiseMeshError);
    std::uint32_t count = 0;
    if (file.size() >= 84) std::memcpy(&count, file.data() + 80, 4);
    if (file.size() >= 84 && file.size() == 84 + std::size_t(count) * 50)
        return readBinary(file, path, count);
    if (file.rfind("solid", 0) == 0) return readAscii(file, path);
    if (file.size() >= 84)
        throw MeshError(path.string() + ": a binary STL that counts " + std::to_string(count) +
                        " triangles needs " + std::to_string(84 + std::size_t(count) * 50) +
                        " bytes, the file has " + std::to_string(file.size()));
    throw MeshError(path.string() +
                    ": not an STL file (too short for binary, and it does not start with 'solid')");
}

}  // namespace volt
