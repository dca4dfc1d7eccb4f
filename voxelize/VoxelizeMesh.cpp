#include "voxelize/VoxelizeMesh.h"

#include "util/InputChecks.h"
#include "util/MemoryBudget.h"
#include "util/Stopwatch.h"
#include "voxelize/BandSampler.h"
#include "mesh/EdgeIndex.h"
#include "mesh/HoleFill.h"
#include "mesh/MeshDistance.h"
#include "mesh/MeshRepair.h"
#include "voxelize/SampleShape.h"
#include "mesh/Shell.h"
#include "mesh/WindingNumber.h"

#include <tbb/parallel_invoke.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace volt {

using openvdb::Vec3d;
using openvdb::Vec3I;

namespace {

// Open edges closer than this many voxels to open edges running the other way close the surface
// between them: the winding number drifts from such a gap by about gap / (2 pi distance), too
// little to change a voxel's side (mesh/Rims.h).
constexpr double kSeamGap = 0.25;
// How far, in voxels, a point's winding number is carried to others (MeshField::windingNear).
constexpr double kClearance = 32.0;
// Closer than this many voxels to a face, a voxel is on it.
constexpr double kOnFace = 1e-9;
// The winding number's tree splits triangles longer than this many voxels.
constexpr double kPieceVoxels = 12.0;

// Angle-weighted pseudo-normals (Baerentzen and Aanaes 2005) tell which side of the surface a
// point is on, from its closest point: the face's normal inside a face, the sum of the two
// faces' normals on an edge, the angle-weighted sum on a vertex.
class PseudoNormals {
public:
    explicit PseudoNormals(const SolidMesh& m)
        : mesh_(m), face_(m.triangles.size()), vertex_(angleWeightedVertexNormals(m.positions, m.triangles)) {
        for (std::size_t t = 0; t < m.triangles.size(); ++t) {
            const Vec3I& tri = m.triangles[t];
            face_[t] = (m.positions[tri[1]] - m.positions[tri[0]])
                           .cross(m.positions[tri[2]] - m.positions[tri[0]])
                           .unitSafe();
            for (int k = 0; k < 3; ++k) edge_[key(tri[k], tri[(k + 1) % 3])] += face_[t];
        }
    }

    /// The pseudo-normal at the point of triangle t with barycentric coordinates b.
    Vec3d at(std::size_t t, const double b[3]) const {
        const Vec3I& tri = mesh_.triangles[t];
        int nonzero[3], count = 0;
        for (int k = 0; k < 3; ++k)
            if (b[k] >= 1e-9) nonzero[count++] = k;
        if (count == 3) return face_[t];
        if (count == 2) {
            const auto it = edge_.find(key(tri[nonzero[0]], tri[nonzero[1]]));
            return it != edge_.end() ? it->second : face_[t];
        }
        return vertex_[tri[nonzero[0]]];
    }

private:
    static std::uint64_t key(unsigned a, unsigned b) {
        return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    }
    const SolidMesh& mesh_;
    std::vector<Vec3d> face_, vertex_;
    std::unordered_map<std::uint64_t, Vec3d> edge_;
};

struct MeshField {
    static constexpr bool kHasColor = true;
    const TriangleMesh& source;
    const SolidMesh& mesh;
    const MeshDistance& distanceTree;
    const WindingNumber* winding;  ///< where some triangle is not clean
    const PseudoNormals& normals;
    const EdgeIndex& rims;
    const Filter& filter;
    double voxelSize;
    std::uint64_t run;  ///< this sampling's number: what a thread remembers of another is stale

    /// A closest point, and the winding number's side where a cluster decided it (-1: not yet).
    struct Probe : MeshDistance::Closest {
        signed char inside = -1;
    };
    // Successive probes of one thread are near each other: the last answer is the hint.
    Probe probe(const Vec3d& p) const {
        static thread_local MeshDistance::Closest last;
        last = distanceTree.closest(p, &last);
        return {last};
    }
    // The voxels of a cell share the search for the triangles near them, and one evaluation of
    // the winding number: it is constant between faces except around rims, so a voxel's value is
    // the center's plus the jumps of the faces between them. Only voxels near a rim, near the
    // 0.5 threshold or on a face's edge evaluate it themselves; the cost of the sign follows the
    // cells, not the voxels.
    struct Cluster {
        const MeshField& field;
        const MeshDistance::NearSet& near;
        Vec3d center;
        double radius, band;
        double reach;  ///< of `near`: every triangle closer than this to the center is in it
        mutable double centerWinding = std::numeric_limits<double>::quiet_NaN();
        mutable signed char rimNear = -1;
        mutable bool facesFound = false, sharesFound = false, centerCarried = false;

        Probe probe(const Vec3d& p) const {
            Probe c{field.distanceTree.closestAmong(p, near, band)};
            // A voxel on a face has density one half on either side (voxel()): no side needed.
            if (c.distance <= kOnFace * field.voxelSize)
                c.inside = 0;
            else if (c.distance < band && !field.mesh.clean[c.triangle])
                c.inside = windingSide(p);
            return c;
        }
        bool inside(const Vec3d& p, const Probe& c) const {
            if (p != center || field.mesh.clean[c.triangle] || c.inside >= 0) return field.inside(p, c);
            const double w = windingAtCenter();
            return std::abs(w - 0.5) > WindingNumber::kCoarseMargin ? w > 0.5 : field.winding->inside(p);
        }
        double windingAtCenter() const {
            if (std::isnan(centerWinding)) centerWinding = field.windingNear(center, radius, &centerCarried);
            return centerWinding;
        }
        // The winding number at p from the center's. Between faces it changes only around rims:
        // away from them (two radii) p adds the jumps of the faces between, and it drifts by
        // 1/12 at most (asin(1/2) / 2 pi). Near a rim, or where the segment grazes an edge, p
        // adds the change in the shares of the triangles within twice its distance from the
        // center; those beyond turn it by 1/12 at most. With the coarse value's error that stays
        // within the margin; closer to 0.5, or where the near set does not reach two radii, p
        // evaluates it itself.
        bool windingSide(const Vec3d& p) const {
            if (rimNear < 0)
                rimNear = field.distanceTree.anyOf(
                    near, [&](std::size_t t) { return field.rimWithin(t, center, 2.0 * radius); });
            if (!rimNear) {
                static thread_local MeshDistance::FaceSet faces;
                if (!facesFound) {
                    field.distanceTree.facesIn(
                        near, openvdb::BBoxd(center - Vec3d(radius), center + Vec3d(radius)), faces);
                    facesFound = true;
                }
                if (const auto jumps = field.distanceTree.crossings(center, p, faces)) {
                    const double w = windingAtCenter() + *jumps;
                    if (std::abs(w - 0.5) > WindingNumber::kCoarseMargin) return w > 0.5;
                    return field.winding->inside(p);
                }
            }
            if (2.0 * radius <= reach) {
                // Only the triangles within twice p's distance from the center matter to p.
                static thread_local std::vector<double> centerShares;  // of the nearest, in order
                if (!sharesFound) {
                    // A carried center value has used up the drift this path would add to it.
                    windingAtCenter();
                    if (centerCarried)
                        centerWinding = (*field.winding)(center, WindingNumber::kCoarseBeta),
                        centerCarried = false;
                    centerShares.clear();
                    field.distanceTree.eachNearest(
                        near, 2.0 * radius, [&](std::size_t, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
                            centerShares.push_back(WindingNumber::share(center, a, b, c));
                        });
                    sharesFound = true;
                }
                double w = windingAtCenter();
                field.distanceTree.eachNearest(
                    near, 2.0 * (p - center).length(),
                    [&](std::size_t k, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
                        w += WindingNumber::share(p, a, b, c) - centerShares[k];
                    });
                if (std::abs(w - 0.5) > WindingNumber::kCoarseMargin) return w > 0.5;
            }
            return field.winding->inside(p);
        }
    };
    // A voxel's closest triangle, when closer than the band, is within band + radius of the
    // center; and within its distance, at most the center's plus the radius. The radius also
    // covers every face between the center and a voxel.
    Cluster cluster(const Vec3d& center, const Probe& c, double radius, double band) const {
        static thread_local MeshDistance::NearSet near;
        const double reach = std::min(band, c.distance + radius) + radius;
        distanceTree.near(center, reach, near);
        return {*this, near, center, radius, band, reach};
    }
    // Whether a rim edge of triangle t is closer than `limit` to p. From a rim at least twice
    // a cell's radius away the winding number turns by at most asin(1/2) / 2 pi = 1/12 between
    // the cell's center and a voxel.
    bool rimWithin(std::size_t t, const Vec3d& p, double limit) const {
        const char edges = mesh.rim[t];
        for (int k = 0; k < 3 && edges; ++k) {
            if (!(edges >> k & 1)) continue;
            const Vec3d& a = mesh.positions[mesh.triangles[t][k]];
            const Vec3d ab = mesh.positions[mesh.triangles[t][(k + 1) % 3]] - a;
            const double s = std::clamp((p - a).dot(ab) / ab.lengthSqr(), 0.0, 1.0);
            if ((p - a - ab * s).lengthSqr() < limit * limit) return true;
        }
        return false;
    }
    // On a clean component the pseudo-normal's side is exact at any distance.
    bool inside(const Vec3d& p, const Probe& c) const {
        if (mesh.clean[c.triangle]) return (p - c.point).dot(normals.at(c.triangle, c.barycentric)) < 0.0;
        if (c.inside >= 0) return c.inside > 0;
        bool carried;
        const double w = windingNear(p, 0.0, &carried);
        return std::abs(w - 0.5) > WindingNumber::kCoarseMargin ? w > 0.5 : (*winding)(p) > 0.5;
    }
    // The coarse winding number at p, or - for the points within `radius` of it - the last one
    // this thread evaluated plus the jumps of the faces between, where no rim is within twice
    // their distance: then it drifts by 1/12 at most, as across a cell, so one evaluation serves
    // the cells of a region free of rims. *carried says which.
    double windingNear(const Vec3d& p, double radius, bool* carried) const {
        struct Known {
            Vec3d at;
            double value, clearance;  ///< the nearest rim, or kClearance voxels when farther
            std::uint64_t run = 0;
        };
        static thread_local Known known;
        if (known.run == run && 2.0 * ((p - known.at).length() + radius) <= known.clearance) {
            static thread_local MeshDistance::FaceSet along;
            distanceTree.facesAlong(known.at, p, along);
            if (const auto jumps = distanceTree.crossings(known.at, p, along)) {
                *carried = true;
                return known.value + *jumps;
            }
        }
        *carried = false;
        const double value = (*winding)(p, WindingNumber::kCoarseBeta);
        known = {p, value, std::min(rims.distance(p, kClearance * voxelSize), kClearance * voxelSize), run};
        return value;
    }

    BandVoxel voxel(const Vec3d& p, const Probe& c) const {
        const double* b = c.barycentric;
        const double side = (p - c.point).dot(normals.at(c.triangle, b));
        double density;
        if (mesh.clean[c.triangle]) {
            density = filter.density((side < 0.0 ? -c.distance : c.distance) / voxelSize);
        } else {
            // Where the winding number and the pseudo-normal disagree, the closest surface is
            // not the solid's boundary (a face inside an overlapping component, say): the voxel
            // is wholly on the winding number's side. A voxel center on the surface itself is at
            // one half, whichever its side.
            const bool in = c.inside >= 0 ? c.inside > 0 : winding->inside(p);
            const bool behind = c.distance <= kOnFace * voxelSize ? in : side < 0.0;
            if (in == behind)
                density = filter.density((in ? -c.distance : c.distance) / voxelSize);
            else
                density = in ? 1.0 : 0.0;
        }
        BandVoxel v{static_cast<float>(density)};
        if (density > 0.0 && source.hasColor()) v.color = source.colorAt(mesh.source[c.triangle], b[1], b[2]);
        return v;
    }

    openvdb::Vec3s color(const Vec3d&, const Probe& c) const {
        return source.colorAt(mesh.source[c.triangle], c.barycentric[1], c.barycentric[2]);
    }
};

// The solid with the holes of the triangles in `fill` patched (mesh/HoleFill.h) and repaired
// again, so that patched parts are closed; a patch triangle takes its color from a triangle on
// its hole's border.
SolidMesh patchedSolid(const SolidMesh& solid, const std::vector<char>& fill, double h, VoxelizeReport& r) {
    const HolePatches p = patchHoles(solid, fill, h);
    r.patchedHoles = p.holes;
    r.unpatchedHoles = p.skipped;
    if (p.triangles.empty()) return solid;
    TriangleMesh joined;
    joined.positions = solid.positions;
    joined.positions.insert(joined.positions.end(), p.positions.begin(), p.positions.end());
    joined.triangles = solid.triangles;
    joined.triangles.insert(joined.triangles.end(), p.triangles.begin(), p.triangles.end());
    std::vector<std::size_t> origin = solid.source;
    for (std::size_t b : p.border) origin.push_back(solid.source[b]);
    SolidMesh out = repairForSolid(joined, {.rimTolerance = kSeamGap * h, .findSheets = false});
    for (std::size_t& s : out.source) s = origin[s];
    return out;
}

// The solid parts: exact signs on clean components, the winding number elsewhere.
Volume sampleSolid(const TriangleMesh& mesh, SolidMesh& solid, const BandSettings& band, VoxelizeReport& r,
                   Stopwatch& clock) {
    const double h = band.voxelSize;
    std::unique_ptr<MeshDistance> distanceTree;
    std::unique_ptr<PseudoNormals> normals;
    tbb::parallel_invoke(
        [&] { distanceTree = std::make_unique<MeshDistance>(solid.positions, solid.triangles); },
        [&] { normals = std::make_unique<PseudoNormals>(solid); });
    r.selfIntersecting = excludeSelfIntersecting(solid, *distanceTree);
    // The winding number is needed only where the pseudo-normals cannot decide.
    std::unique_ptr<WindingNumber> winding;
    if (std::find(solid.clean.begin(), solid.clean.end(), 0) != solid.clean.end())
        winding = std::make_unique<WindingNumber>(solid.positions, solid.triangles, kPieceVoxels * h);
    std::vector<std::pair<Vec3d, Vec3d>> rimEdges;
    for (std::size_t t = 0; t < solid.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (solid.rim[t] >> k & 1)
                rimEdges.emplace_back(solid.positions[solid.triangles[t][k]],
                                      solid.positions[solid.triangles[t][(k + 1) % 3]]);
    const EdgeIndex rims(std::move(rimEdges), kClearance * h);
    static std::atomic<std::uint64_t> runs{0};
    r.analysisSeconds += clock.lap();
    Volume volume;
    sampleBand(MeshField{mesh, solid, *distanceTree, winding.get(), *normals, rims, band.filter, h, ++runs},
               band, volume, "voxelize");
    r.samplingSeconds += clock.lap();
    return volume;
}

}  // namespace

Volume voxelizeMesh(const TriangleMesh& mesh, const VoxelizeSettings& settings, const std::string& path,
                    VoxelizeReport* report) {
    VoxelizeReport r;
    r.path = path;
    r.triangles = mesh.triangles.size();
    Stopwatch clock;
    auto fail = [&](const std::string& what) -> Volume { throw MeshError(path + ": " + what); };
    mesh.validate(path);
    const openvdb::BBoxd bounds = mesh.bounds();
    const double longest = std::max({bounds.extents()[0], bounds.extents()[1], bounds.extents()[2]});
    if (!(longest > 0.0)) fail("the mesh has no extent");
    double h;
    if (settings.voxelSize)
        h = *settings.voxelSize;
    else if (settings.resolution)
        h = longest / *settings.resolution;
    else
        h = longest / 256.0;
    try {
        requireVoxelSize(h);
    } catch (const std::invalid_argument& e) {
        fail(e.what());
    }
    const double thickness = settings.shell
                                 ? *settings.shell
                                 : settings.sheetThickness.value_or(defaultShellVoxels(settings.filter) * h);
    if (!(thickness > 0.0) || !std::isfinite(thickness)) fail("the shell thickness must be positive");

    SolidMesh repaired =
        repairForSolid(mesh, {.rimTolerance = kSeamGap * h, .minSolidThickness = thickness}, &r.repair);
    if (repaired.triangles.empty()) fail("every triangle of the mesh is degenerate");
    // Parts with open edges: the rule's sheets, unless the settings say otherwise; the solids
    // among them have their holes patched (never a sheet's, even made solid).
    std::vector<char> open(repaired.triangles.size(), 0), patch(repaired.triangles.size(), 0);
    {
        std::vector<char> partOpen(repaired.triangles.size(), 0);
        for (std::size_t t = 0; t < repaired.triangles.size(); ++t) partOpen[repaired.part[t]] |= repaired.rim[t] != 0;
        for (std::size_t t = 0; t < repaired.triangles.size(); ++t) open[t] = partOpen[repaired.part[t]];
    }
    using Open = VoxelizeSettings::OpenParts;
    const bool classify = !settings.shell && settings.openParts == Open::Classify;
    std::vector<char> filledPart(repaired.triangles.size(), 0);  // by the rule: for the notice
    for (std::size_t t = 0; t < repaired.triangles.size(); ++t) {
        const bool filled = open[t] && !repaired.sheet[t];
        if (classify && filled) filledPart[repaired.part[t]] = 1;
        patch[t] = filled && repaired.patchable[t] && !settings.shell && settings.openParts != Open::Shells;
        if (settings.shell)
            repaired.sheet[t] = 1;
        else if (settings.openParts == Open::Solids)
            repaired.sheet[t] = 0;
        else if (settings.openParts == Open::Shells)
            repaired.sheet[t] = open[t];
    }
    SolidMesh solid = selectTriangles(repaired, repaired.sheet, false);
    const SolidMesh sheets = selectTriangles(repaired, repaired.sheet, true);
    r.filledParts = std::size_t(std::count(filledPart.begin(), filledPart.end(), 1));
    if (std::find(patch.begin(), patch.end(), 1) != patch.end()) {
        std::vector<char> fill;  // of the solid's triangles
        for (std::size_t t = 0; t < repaired.triangles.size(); ++t)
            if (!repaired.sheet[t]) fill.push_back(patch[t]);
        solid = patchedSolid(solid, fill, h, r);
    }
    r.repairSeconds = clock.lap();

    // Refuse before allocating: the band holds about area / h^2 * 2R voxels (a shell's, its
    // thickness more); with leaf overhead and a color grid each costs about 60 bytes, and
    // merging the threads' trees doubles it.
    auto area = [](const SolidMesh& m) {
        double sum = 0.0;
        for (const Vec3I& t : m.triangles)
            sum +=
                0.5 *
                (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).length();
        return sum;
    };
    const bool color = settings.color && mesh.hasColor();
    const double voxels = (area(solid) * (2.0 * settings.filter.radius + 1.0) +
                           area(sheets) * (2.0 * settings.filter.radius + 1.0 + thickness / h)) /
                          (h * h);
    const double bytes = voxels * (color ? 60.0 : 20.0) * 2.0;
    const double limit = settings.maxMemoryBytes.value_or(defaultMemoryLimit());
    if (!(bytes < 1e18))
        fail("at voxel size " + shortNumber(h) +
             " the volume would need more memory than any machine has; use a coarser " +
             "--resolution, a larger --voxel-size or a thinner shell");
    if (bytes > limit)
        fail("at voxel size " + shortNumber(h) + " the volume would need about " + formatGiB(bytes) +
             ", more than the " + formatGiB(limit) +
             " allowed; use a coarser --resolution or a larger --voxel-size");

    BandSettings band;
    band.voxelSize = h;
    band.filter = settings.filter;
    band.color = color;
    const double reach =
        settings.filter.radius + 1.0 + (sheets.triangles.empty() ? 0.0 : 0.5 * thickness / h);
    try {
        band.boxIS = bandBoxIS(bounds, h, settings.paddingVoxels.value_or(reach), 1e15);
    } catch (const std::invalid_argument& e) {
        fail(e.what());
    }
    Volume volume;
    if (!solid.triangles.empty()) volume = sampleSolid(mesh, solid, band, r, clock);
    if (!sheets.triangles.empty()) {
        const Volume shell = sampleShell(mesh, sheets, band, thickness);
        if (volume.density)
            unite(volume, shell);
        else
            volume = shell;
        r.samplingSeconds += clock.lap();
    }
    // Components by how they were signed (clean is final after sampleSolid).
    std::unordered_map<int, char> exact;
    for (std::size_t t = 0; t < solid.triangles.size(); ++t) {
        auto [it, added] = exact.emplace(solid.component[t], solid.clean[t]);
        it->second &= solid.clean[t];
    }
    r.exactParts = std::size_t(std::count_if(exact.begin(), exact.end(), [](const auto& e) { return e.second; }));
    r.windingParts = exact.size() - r.exactParts;
    r.shellParts = std::unordered_set<int>(sheets.component.begin(), sheets.component.end()).size();
    if (classify) r.sheetShells = r.repair.sheetParts;
    r.shellThickness = sheets.triangles.empty() ? 0.0 : thickness;
    r.voxelSize = h;
    r.dimensions = volume.density->evalActiveVoxelDim();
    r.activeVoxels = volume.density->activeVoxelCount();
    if (report) *report = r;
    return volume;
}

}  // namespace volt
