#pragma once
// Walking a ray through a BrickField's macrocells in ray order, passing over those - and, on long
// rays, whole blocks of the coarser levels (BrickField::block()) - where the caller says
// nothing in them matters.
//
//   walkMacrocells(field, GridRay(o, d), t0, t1,
//       [&](const BrickField::Block& b) { return b.hi < iso; },  // pass over this block
//       [&](const BrickField::Block& m, double tIn, double tOut) { ...; return false; });  // true stops
//
// Two walks, which visit the same macrocells over the same stretches: one steps from macrocell
// to macrocell, the other climbs the pyramid to step past coarser blocks. A step of the first
// is a few selects and one load, of the second a chain of dependent loads and branches, so the
// first is quicker until a ray crosses many macrocells; walkMacrocells chooses by the count.

#include "render/BrickField.h"
#include "render/CellWalk.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace volt {

// Where a walk from macrocell to macrocell is: the macrocell it is in, entered at t, and how it
// steps on. The ray is in the field's index space, t in [t0, t1] within the field's box; a point
// on the box's far faces belongs to the last macrocell. Resumable: the lanes of a packet's march
// (render/IsosurfaceLanes.cpp) each keep one.
struct MacrocellCursor {
    MacrocellCursor() = default;
    MacrocellCursor(const BrickField& field, const GridRay& ray, double t0, double t1) : t(t0), t1(t1) {
        constexpr int kSize = BrickField::kMacroSize;
        const openvdb::Coord dims = field.macroDims();
        const double perCell = 1.0 / kSize;  // a power of 2: exact
        const openvdb::Vec3d p = (ray.o - field.origin().asVec3d() + ray.d * t0) * perCell;
        // The walk keeps its brick's index and steps it as it crosses into the next brick.
        const std::ptrdiff_t brickStride[3] = {1, dims[0] / 2, std::ptrdiff_t(dims[0] / 2) * (dims[1] / 2)};
        int cell[3];
        double tNext[3];
        for (int a = 0; a < 3; ++a) {
            cell[a] = std::clamp(floorInt(p[a]), 0, dims[a] - 1);
            const double inverse = ray.inverse[a] * kSize;
            if (ray.d[a] > 0.0)
                step[a] = 1, tNext[a] = t0 + (cell[a] + 1 - p[a]) * inverse, tDelta[a] = inverse;
            else if (ray.d[a] < 0.0)
                step[a] = -1, tNext[a] = t0 + (cell[a] - p[a]) * inverse, tDelta[a] = -inverse;
            else
                step[a] = 0, tNext[a] = tDelta[a] = std::numeric_limits<double>::infinity();
            stride[a] = brickStride[a] * step[a];
        }
        tx = tNext[0], ty = tNext[1], tz = tNext[2];
        x = cell[0], y = cell[1], z = cell[2];
        nx = dims[0], ny = dims[1], nz = dims[2];
        brick = field.brickIndex(cell[0] >> 1, cell[1] >> 1, cell[2] >> 1);
    }
    /// Where the ray leaves the macrocell (or its walk ends).
    [[gnu::always_inline]] double exit() const { return std::min(std::min(tx, ty), std::min(tz, t1)); }
    [[gnu::always_inline]] const BrickField::Block& block(const BrickField& field) const {
        return field.macrocellOf(brick, (x & 1) | (y & 1) << 1 | (z & 1) << 2);
    }
    /// The first macrocell from this one on (past it, where onward) that skip(block) does not
    /// pass over; null where the walk ends first. The lanes' walks step on with it.
    template <typename Skip>
    [[gnu::always_inline]] const BrickField::Block* nextKept(const BrickField& field, Skip skip,
                                                             bool onward) {
        for (;; onward = true) {
            if (onward && !next(exit())) return nullptr;
            const BrickField::Block& b = block(field);
            if (!skip(b)) return &b;
        }
    }
    /// Into the next macrocell from this one, left at tOut = exit(); false where the walk ends.
    [[gnu::always_inline]] bool next(double tOut) {
        if (tOut >= t1) return false;
        t = tOut;
        // Selects, not branches, as in walkCells.
        const bool xFirst = tx < ty, bx = xFirst && tx < tz, by = !xFirst && ty < tz, bz = !bx && !by;
        tx += bx ? tDelta[0] : 0.0, ty += by ? tDelta[1] : 0.0, tz += bz ? tDelta[2] : 0.0;
        const unsigned x1 = x + (bx ? step[0] : 0), y1 = y + (by ? step[1] : 0), z1 = z + (bz ? step[2] : 0);
        // Into the next brick when the step leaves this one's pair of macrocells on its axis.
        brick += ((x1 ^ x) >> 1) ? stride[0] : ((y1 ^ y) >> 1) ? stride[1] : ((z1 ^ z) >> 1) ? stride[2] : 0;
        x = x1, y = y1, z = z1;
        return x < nx && y < ny && z < nz;  // out past a face by rounding (unsigned: below 0 too)
    }

    double t = 0.0, t1 = 0.0;  ///< where the ray entered the macrocell; where the walk ends
    // How it steps, open to the maximum's lanes (render/ExtremeLanes.cpp), which step a packet's
    // walks in vector lanes as next() does: where the ray leaves the macrocell on each axis and
    // the t between faces, the macrocell and the box's size in macrocells, the macrocell's
    // brick's index and how that steps on each axis.
    double tx = 0.0, ty = 0.0, tz = 0.0, tDelta[3] = {};
    int step[3] = {};
    std::ptrdiff_t stride[3] = {};
    unsigned x = 0, y = 0, z = 0, nx = 0, ny = 0, nz = 0;
    std::size_t brick = 0;
};

// Each macrocell along [t0, t1] that skip(macrocell) does not pass over, visit(macrocell, tIn,
// tOut) sees; true from visit stops the walk (and the walk returns true).
template <typename Skip, typename Visit>
bool walkMacrocellsFlat(const BrickField& field, const GridRay& ray, double t0, double t1, Skip skip,
                        Visit visit) {
    MacrocellCursor at(field, ray, t0, t1);
    // Not through nextKept(): this shape keeps the MIP's walk 4% quicker.
    while (true) {
        const double tOut = at.exit();
        const BrickField::Block& b = at.block(field);
        if (!skip(b) && visit(b, at.t, tOut)) return true;
        if (!at.next(tOut)) return false;
    }
}

// Where a walk that climbs the pyramid is: at each step it takes the coarsest block around its
// macrocell that skip(block) passes over, trying first one level above the last (neighbouring
// blocks tend to be alike), and steps past it. Resumable, as MacrocellCursor.
struct PyramidCursor {
    PyramidCursor() = default;
    PyramidCursor(const BrickField& field, const GridRay& ray, double t0, double t1)
        : t(t0), t1(t1), level(field.levelCount() - 1) {
        constexpr int kSize = BrickField::kMacroSize;
        const openvdb::Coord dims = field.macroDims();
        // In units of macrocells.
        const double perCell = 1.0 / kSize;  // a power of 2: exact
        p = (ray.o - field.origin().asVec3d()) * perCell, e = ray.d * perCell;
        for (int a = 0; a < 3; ++a) {
            inverse[a] = ray.inverse[a] * kSize;
            m[a] = cellOf(p[a] + e[a] * t0, 0, dims[a] - 1);
        }
    }
    /// The next macrocell the walk visits (in `block`, over [tIn, tOut]); false where it ends.
    template <typename Skip>
    [[gnu::always_inline]] bool next(const BrickField& field, Skip skip, const BrickField::Block*& block,
                                     double& tIn, double& tOut) {
        const int top = field.levelCount() - 1;
        while (!ended && t < t1) {
            int l = std::min(level + 1, top);
            while (l >= 0) {
                const int k = field.shift(l);
                if (skip(field.block(l, m[0] >> k, m[1] >> k, m[2] >> k))) break;
                --l;
            }
            const int k = l < 0 ? 0 : field.shift(l);  // the block stepped past: level l's, or the macrocell
            // Selects rather than branches on the exit axis, which for an oblique ray is a coin toss.
            double tExit = std::numeric_limits<double>::infinity();
            int axis = 0;
            for (int a = 0; a < 3; ++a) {
                const int face = ((m[a] >> k) + (e[a] > 0.0 ? 1 : 0)) << k;
                const double ta =
                    e[a] == 0.0 ? std::numeric_limits<double>::infinity() : (face - p[a]) * inverse[a];
                axis = ta < tExit ? a : axis;
                tExit = std::min(ta, tExit);
            }
            tExit = std::max(tExit, t);
            const bool visits = l < 0;
            if (visits) block = &field.macrocell(m[0], m[1], m[2]), tIn = t, tOut = std::min(tExit, t1);
            if (tExit >= t1) {
                ended = true;
                return visits;
            }
            // Into the next block: across the exit face on one axis, and where the ray is on the
            // others (kept inside the block left, against rounding).
            for (int a = 0; a < 3; ++a) {
                const int lo = (m[a] >> k) << k;
                const int across = e[a] > 0.0 ? lo + (1 << k) : lo - 1;
                m[a] = a == axis ? across : cellOf(p[a] + e[a] * tExit, lo, lo + (1 << k) - 1);
            }
            ended = m[axis] < 0 || m[axis] >= field.macroDims()[axis];
            t = tExit;
            level = l;
            if (visits) return true;
        }
        return false;
    }

private:
    // Positions are clamped into blocks that start at 0 or beyond, so truncation rounds them as
    // floor() would.
    static int cellOf(double x, int lo, int hi) { return std::clamp(static_cast<int>(x), lo, hi); }
    openvdb::Vec3d p, e;
    double inverse[3] = {}, t = 0.0, t1 = 0.0;
    int m[3] = {}, level = 0;
    bool ended = false;
};

// As walkMacrocellsFlat, through the pyramid (PyramidCursor).
template <typename Skip, typename Visit>
bool walkMacrocellsPyramid(const BrickField& field, const GridRay& ray, double t0, double t1, Skip skip,
                           Visit visit) {
    PyramidCursor at(field, ray, t0, t1);
    const BrickField::Block* block = nullptr;
    double tIn = 0.0, tOut = 0.0;
    while (at.next(field, skip, block, tIn, tOut))
        if (visit(*block, tIn, tOut)) return true;
    return false;
}

// Which of the two is the quicker for this ray (walksFlat), and that walk. For the maximum of the
// 181x217x181 head (rays of up to 65 macrocells; bench/VoltBench.cpp) the flat walk takes 0.82
// of the pyramid's time; of a sphere's shell in a 1405^3 box (up to 600, most of them empty) 1.4
// times it.
inline bool walksFlat(const GridRay& ray, double t0, double t1) {
    constexpr double kFlatSteps = 128.0;  // macrocells crossed, at most, for the flat walk
    const double steps =
        (std::abs(ray.d[0]) + std::abs(ray.d[1]) + std::abs(ray.d[2])) * (t1 - t0) / BrickField::kMacroSize;
    return steps <= kFlatSteps;
}
template <typename Skip, typename Visit>
bool walkMacrocells(const BrickField& field, const GridRay& ray, double t0, double t1, Skip skip,
                    Visit visit) {
    return walksFlat(ray, t0, t1) ? walkMacrocellsFlat(field, ray, t0, t1, skip, visit)
                                  : walkMacrocellsPyramid(field, ray, t0, t1, skip, visit);
}

}  // namespace volt
