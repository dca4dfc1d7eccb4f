#pragma once
// Walking a ray through a BrickField's macrocells in ray order, passing over whole blocks of the
// coarser levels (BrickField::levels()) where the caller says nothing in them matters.
//
//   walkMacrocells(field, GridRay(o, d), t0, t1,
//       [&](const BrickField::Block& b) { return b.hi < iso; },  // pass over this block
//       [&](const BrickField::Block& m, double tIn, double tOut) { ...; return false; });  // true stops

#include "render/BrickField.h"
#include "render/CellWalk.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace volt {

// The ray is in the field's index space, t in [t0, t1] within the field's box. At each step the
// walk takes the coarsest block around its macrocell that skip(block) passes over, trying first
// one level above the last (neighbouring blocks tend to be alike), and steps past it; where
// skip keeps even the macrocell, visit(macrocell, tIn, tOut) sees it. A point on the box's far
// faces belongs to the last block.
template <typename Skip, typename Visit>
bool walkMacrocells(const BrickField& field, const GridRay& ray, double t0, double t1, Skip skip, Visit visit) {
    const std::vector<BrickField::Ranges>& levels = field.levels();
    const BrickField::Ranges& macro = levels.front();
    const int top = static_cast<int>(levels.size()) - 1;
    // In units of macrocells.
    const double perCell = 1.0 / macro.size;  // a power of 2: exact
    const openvdb::Vec3d p = (ray.o - field.origin().asVec3d()) * perCell, e = ray.d * perCell;
    // Positions are clamped into blocks that start at 0 or beyond, so truncation rounds them as
    // floor() would.
    auto cellOf = [](double x, int lo, int hi) { return std::clamp(static_cast<int>(x), lo, hi); };
    double inverse[3];
    int m[3];
    for (int a = 0; a < 3; ++a) {
        inverse[a] = ray.inverse[a] * macro.size;
        m[a] = cellOf(p[a] + e[a] * t0, 0, macro.dims[a] - 1);
    }
    double t = t0;
    int level = top;
    while (t < t1) {
        int l = std::min(level + 1, top);
        while (l >= 0 && !skip(levels[l].at(m[0] >> l, m[1] >> l, m[2] >> l))) --l;
        const int k = std::max(l, 0);  // the block stepped past: level l, or the macrocell
        // Selects rather than branches on the exit axis, which for an oblique ray is a coin toss.
        double tExit = std::numeric_limits<double>::infinity();
        int axis = 0;
        for (int a = 0; a < 3; ++a) {
            const int face = ((m[a] >> k) + (e[a] > 0.0 ? 1 : 0)) << k;
            const double ta = e[a] == 0.0 ? std::numeric_limits<double>::infinity() : (face - p[a]) * inverse[a];
            axis = ta < tExit ? a : axis;
            tExit = std::min(ta, tExit);
        }
        tExit = std::max(tExit, t);
        if (l < 0 && visit(macro.at(m[0], m[1], m[2]), t, std::min(tExit, t1))) return true;
        if (tExit >= t1) return false;
        // Into the next block: across the exit face on one axis, and where the ray is on the
        // others (kept inside the block left, against rounding).
        for (int a = 0; a < 3; ++a) {
            const int lo = (m[a] >> k) << k;
            const int across = e[a] > 0.0 ? lo + (1 << k) : lo - 1;
            m[a] = a == axis ? across : cellOf(p[a] + e[a] * tExit, lo, lo + (1 << k) - 1);
        }
        if (m[axis] < 0 || m[axis] >= macro.dims[axis]) return false;
        t = tExit;
        level = l;
    }
    return false;
}

}  // namespace volt
