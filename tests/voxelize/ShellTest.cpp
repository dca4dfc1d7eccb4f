// Open sheets and hollow objects as shells: which parts are told to be sheets, their mass and
// rendered volume against closed forms, and walls that stay closed where the winding number
// alone leaves holes.
#include "support/IsoVolume.h"
#include "support/SurfaceError.h"
#include "support/TestMeshes.h"
#include "volume/VolumeFile.h"
#include "mesh/MeshRepair.h"
#include "mesh/Shell.h"
#include "voxelize/VoxelizeMesh.h"

#include <gtest/gtest.h>
#include <openvdb/tools/Interpolation.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace volt {
namespace {

using openvdb::Vec3d;
using openvdb::Vec3I;

// Adds the quad a b c d (counter-clockwise seen from its front) with its own four vertices.
void addQuad(TriangleMesh& m, const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
    const unsigned base = unsigned(m.positions.size());
    m.positions.insert(m.positions.end(), {a, b, c, d});
    m.triangles.emplace_back(base, base + 1, base + 2);
    m.triangles.emplace_back(base, base + 2, base + 3);
}

// The faces of the cube [0, s]^3 but those named in `without` ("-z", "+z", ...), outward.
TriangleMesh boxFaces(double s, const std::vector<std::string>& without = {}) {
    TriangleMesh m;
    auto keep = [&](const char* face) {
        return std::find(without.begin(), without.end(), face) == without.end();
    };
    if (keep("-z")) addQuad(m, {0, 0, 0}, {0, s, 0}, {s, s, 0}, {s, 0, 0});
    if (keep("+z")) addQuad(m, {0, 0, s}, {s, 0, s}, {s, s, s}, {0, s, s});
    if (keep("-x")) addQuad(m, {0, 0, 0}, {0, 0, s}, {0, s, s}, {0, s, 0});
    if (keep("+x")) addQuad(m, {s, 0, 0}, {s, s, 0}, {s, s, s}, {s, 0, s});
    if (keep("-y")) addQuad(m, {0, 0, 0}, {s, 0, 0}, {s, 0, s}, {0, 0, s});
    if (keep("+y")) addQuad(m, {0, s, 0}, {0, s, s}, {s, s, s}, {s, s, 0});
    return m;
}

bool allSheet(const SolidMesh& m) {
    return std::all_of(m.sheet.begin(), m.sheet.end(), [](char s) { return s != 0; });
}
bool noSheet(const SolidMesh& m) {
    return std::none_of(m.sheet.begin(), m.sheet.end(), [](char s) { return s != 0; });
}

double mass(const Volume& v) {
    double sum = 0.0;
    for (auto it = v.density->cbeginValueOn(); it; ++it) sum += *it * it.getVoxelCount();
    return sum * v.density->transform().voxelVolume();
}

// An n x n grid of quads over the unit square, through p(u, v).
template <typename Surface>
TriangleMesh gridSurface(int n, Surface&& p) {
    TriangleMesh m;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double u0 = double(i) / n, u1 = double(i + 1) / n, v0 = double(j) / n, v1 = double(j + 1) / n;
            addQuad(m, p(u0, v0), p(u1, v0), p(u1, v1), p(u0, v1));
        }
    return m;
}

// An icosphere of radius 10 without the triangles whose centroid's direction d has cut(d).
template <typename Cut>
TriangleMesh cutSphere(Cut&& cut) {
    TriangleMesh m = test::icosphere(10.0, 4);
    std::erase_if(m.triangles, [&](const Vec3I& t) {
        return cut((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]).unitSafe());
    });
    return m;
}

TEST(Shells, OpenSheetsAreToldFromSolidsWithHoles) {
    // Sheets: a quad, a room's four walls (no floor, no ceiling: the openings are a third of the
    // closed box), a half-cylinder panel and a terrain patch.
    EXPECT_TRUE(allSheet(repairForSolid(boxFaces(1.0, {"-x", "+x", "-y", "+y", "+z"}), {})));
    EXPECT_TRUE(allSheet(repairForSolid(boxFaces(1.0, {"-z", "+z"}), {})));
    EXPECT_TRUE(allSheet(repairForSolid(gridSurface(24, [](double u, double v) {
                                            return Vec3d(std::cos(M_PI * u), std::sin(M_PI * u), 4.0 * v);
                                        }),
                                        {})));
    EXPECT_TRUE(allSheet(repairForSolid(gridSurface(40, [](double u, double v) {
                                            return Vec3d(10 * u, 10 * v, std::sin(9 * u) * std::cos(11 * v));
                                        }),
                                        {})));
    // Solids with holes: a sphere with a cap of 2% cut away, one of 30%, one with 30% of its
    // surface in many small round holes; a pipe twenty radii long; a box open on one side (in
    // between: it is filled, as a scan standing on an open base).
    for (const double share : {0.02, 0.3}) {
        const SolidMesh leaky = repairForSolid(cutSphere([&](const Vec3d& d) { return d[1] > 1.0 - 2.0 * share; }), {});
        EXPECT_TRUE(std::any_of(leaky.rim.begin(), leaky.rim.end(), [](char r) { return r != 0; }));
        EXPECT_TRUE(noSheet(leaky)) << share;
    }
    std::mt19937 rng(7);
    std::vector<Vec3d> holes;  // 20 caps of angular radius 0.25, 1.6% of the sphere each, apart
    while (holes.size() < 20) {
        const Vec3d d = test::randomDirection(rng);
        if (std::all_of(holes.begin(), holes.end(), [&](const Vec3d& c) { return d.dot(c) < std::cos(0.6); }))
            holes.push_back(d);
    }
    std::size_t cut = 0;
    TriangleMesh sieve = cutSphere([&](const Vec3d& d) {
        for (const Vec3d& c : holes)
            if (d.dot(c) > std::cos(0.25)) return ++cut, true;
        return false;
    });
    EXPECT_NEAR(double(cut) / 5120.0, 0.3, 0.03);
    RepairReport sieveReport;
    EXPECT_TRUE(noSheet(repairForSolid(sieve, {}, &sieveReport)));
    EXPECT_GE(sieveReport.holedParts, 1u);
    TriangleMesh pipe;
    constexpr int kSides = 24;
    for (int i = 0; i < kSides; ++i) {
        const double a = 2.0 * M_PI * i / kSides, b = 2.0 * M_PI * (i + 1) / kSides;
        addQuad(pipe, {std::cos(a), std::sin(a), 0}, {std::cos(b), std::sin(b), 0},
                {std::cos(b), std::sin(b), 20}, {std::cos(a), std::sin(a), 20});
    }
    EXPECT_TRUE(noSheet(repairForSolid(pipe, {.rimTolerance = 1e-9})));
    EXPECT_TRUE(noSheet(repairForSolid(boxFaces(1.0, {"+z"}), {})));
    // Six quads that meet only at T-junctions (the top split in two): closed once the seams
    // cancel, so not sheets though no face shares an edge with another part.
    TriangleMesh tee = boxFaces(1.0, {"+z"});
    addQuad(tee, {0, 0, 1}, {0.5, 0, 1}, {0.5, 1, 1}, {0, 1, 1});
    addQuad(tee, {0.5, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0.5, 1, 1});
    RepairReport report;
    const SolidMesh closed = repairForSolid(tee, {.rimTolerance = 1e-6}, &report);
    EXPECT_EQ(report.rimEdges, 0u);
    EXPECT_TRUE(noSheet(closed));
}

TEST(Shells, ThinShellsKeepTheirVolumeAsMass) {
    // Volume sampling keeps mass: a quad and a ring of four walls at the default thickness weigh
    // their area times it (less, for the walls, the overlaps along their four creases).
    initializeOpenVDB();
    VoxelizeSettings s;
    s.resolution = 128;
    const double h = 1.0 / 128.0, w = defaultShellVoxels(s.filter) * h;
    EXPECT_NEAR(defaultShellVoxels(s.filter), 2.4, 0.051);
    VoxelizeReport report;
    const Volume quad = voxelizeMesh(boxFaces(1.0, {"-x", "+x", "-y", "+y", "+z"}), s, "quad", &report);
    EXPECT_EQ(report.shellParts, 1u);
    EXPECT_NEAR(mass(quad) / w, 1.0, 0.02);
    const Volume walls = voxelizeMesh(boxFaces(1.0, {"-z", "+z"}), s, "walls");
    EXPECT_NEAR(mass(walls) / (4.0 * w), 1.0, 0.02);
    // Without square ends a quad weighs 12% more at 64 voxels (the ends' half cylinders, spread
    // by the filter): a quad's mass is a test of them.
    s.resolution = 64;
    EXPECT_NEAR(mass(voxelizeMesh(boxFaces(1.0, {"-x", "+x", "-y", "+y", "+z"}), s, "quad")) / (w * 2.0), 1.0,
                0.02);
}

TEST(Shells, HollowCubeIsItsParallelBodyLessTheInner) {
    // --shell on a closed cube of side a: the points within r = W / 2 of its faces, whose
    // volume is Steiner's a^3 + 6 a^2 r + 3 pi a r^2 + 4/3 pi r^3 less the cube (a - 2r)^3. A
    // shell wider than the filter renders at its true thickness.
    initializeOpenVDB();
    const double a = 10.0, W = 1.0, r = 0.5 * W;
    VoxelizeSettings s;
    s.voxelSize = 0.1;
    s.shell = W;
    VoxelizeReport report;
    const Volume v = voxelizeMesh(boxFaces(a), s, "cube", &report);
    EXPECT_EQ(report.shellParts, 1u);
    EXPECT_EQ(report.windingParts + report.exactParts, 0u);
    const double exact = a * a * a + 6 * a * a * r + 3 * M_PI * a * r * r + 4.0 / 3.0 * M_PI * r * r * r -
                         std::pow(a - 2 * r, 3);
    EXPECT_NEAR(test::isoVolume(*v.density) / exact, 1.0, 0.02);
    EXPECT_NEAR(mass(v) / exact, 1.0, 0.02);
    const openvdb::Coord middle = v.transform().worldToIndexCellCentered(Vec3d(0.5 * a));
    EXPECT_EQ(v.density->tree().getValue(middle), 0.0f);  // hollow
}

// The share of points on a room's walls and floor where the 0.5 isosurface does not enclose a
// thin wall: the trilinear density on the face below 0.5 (a hole), or not below it three
// voxels to either side (no wall but a solid).
double openWallShare(bool sheets) {
    initializeOpenVDB();
    // Four walls 10 x 3 and a floor, turned 17 degrees about z and moved off the grid.
    const double c = std::cos(0.3), sn = std::sin(0.3);
    auto place = [&](const Vec3d& p) {
        return Vec3d(c * p[0] - sn * p[1] + 0.37, sn * p[0] + c * p[1] + 0.21, p[2] + 0.13);
    };
    TriangleMesh room;
    auto wall = [&](Vec3d a, Vec3d b, Vec3d cc, Vec3d d) {
        addQuad(room, place(a), place(b), place(cc), place(d));
    };
    wall({0, 0, 0}, {0, 10, 0}, {10, 10, 0}, {10, 0, 0});
    wall({0, 0, 0}, {10, 0, 0}, {10, 0, 3}, {0, 0, 3});
    wall({10, 0, 0}, {10, 10, 0}, {10, 10, 3}, {10, 0, 3});
    wall({10, 10, 0}, {0, 10, 0}, {0, 10, 3}, {10, 10, 3});
    wall({0, 10, 0}, {0, 0, 0}, {0, 0, 3}, {0, 10, 3});
    VoxelizeSettings s;
    s.resolution = 96;
    if (!sheets) s.openParts = VoxelizeSettings::OpenParts::Solids;
    const Volume v = voxelizeMesh(room, s, "room");
    const double h = v.transform().voxelSize()[0];
    const openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler> sample(*v.density);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int open = 0, n = 0;
    for (std::size_t q = 0; q < room.triangles.size(); q += 2, ++n) {
        const Vec3d &a = room.positions[room.triangles[q][0]], &b = room.positions[room.triangles[q][1]],
                    &d = room.positions[room.triangles[q + 1][2]];
        const Vec3d normal = (b - a).cross(d - a).unit();
        for (int i = 0; i < 400; ++i) {
            // Away from the edges by four voxels, where walls meet and the room is open.
            const double margin = 4.0 * h;
            const Vec3d p =
                a + (b - a) * (margin / (b - a).length() + u(rng) * (1.0 - 2.0 * margin / (b - a).length())) +
                (d - a) * (margin / (d - a).length() + u(rng) * (1.0 - 2.0 * margin / (d - a).length()));
            const bool wallThere = sample.wsSample(p) >= 0.5 &&
                                   sample.wsSample(p + normal * (3.0 * h)) < 0.5 &&
                                   sample.wsSample(p - normal * (3.0 * h)) < 0.5;
            open += !wallThere;
        }
    }
    return open / (400.0 * n);
}

TEST(Shells, RoomWallsHaveNoHoles) {
    EXPECT_EQ(openWallShare(true), 0.0);
    // The winding number alone fills the open room, up to a ragged level where its 0.5
    // threshold crosses the walls: nowhere a thin wall.
    EXPECT_GT(openWallShare(false), 0.2);
}

}  // namespace
}  // namespace volt
