#pragma once
// A packet of coherent rays (a block of camera rays) walking a BrickField's macrocells together,
// slab by slab along the axis they all travel, until one of the macrocells their frustum covers
// may hold what the caller looks for (Wald et al., "Ray Tracing Animated Scenes using Coherent
// Grid Traversal", 2006). Each ray then walks on alone from there: the empty space in front of a
// surface, most of a camera ray's walk, is crossed once for the packet instead of once a ray.
//
//   double start[kPacket];
//   if (packetStarts(field, rays, n, [&](const BrickField::Block& b) { return b.hi < iso; }, start))
//       ... ray r need not look before start[r] (infinity: nowhere on its part) ...
//
// A slab's footprint is the union of the rays' extents in it on the two other axes, widened by a
// few ulps, so every macrocell a ray of the packet crosses before its start was tested and
// passed over: the walk after it finds what a walk over the whole ray finds.

#include "render/BrickField.h"
#include "render/CellWalk.h"
#include "render/Ray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace volt {

/// A ray of a packet in the field's index space, wanted over [t0, t1] (t0 > t1: not at all).
struct PacketRay {
    openvdb::Vec3d o, d;
    double t0, t1;
};

/// The packet's rays in lanes, for one axis of travel k (in macrocell units, q = p + e t): ray r
/// spans [sLo, sHi] along k, and on the other two axes i and j is at a + b s where q_k = s.
/// Lanes of rays not wanted have sLo > sHi.
struct PacketLanes {
    alignas(64) double sLo[kPacket], sHi[kPacket], ai[kPacket], bi[kPacket], aj[kPacket], bj[kPacket];
};

/// The rays' extents within the slab s in [s0, s1] on axes i and j, as {iLo, iHi, jLo, jHi}; lo >
/// hi where no ray crosses the slab. In the widest vector unit (util/CpuPath.h), the same bits on
/// every path.
void slabFootprint(const PacketLanes& lanes, double s0, double s1, double extents[4]);

/// Sets start[r] in [rays[r].t0, infinity] for each of the n <= kPacket rays: before it the ray
/// crosses only macrocells that skip() passes over (infinity: its whole part). Returns false,
/// setting nothing, where the packet cannot be walked together (its rays do not all travel the
/// same way along one axis, or its footprint in a slab grows past kMaxFootprint blocks) or need
/// not be (the first macrocells it crosses matter: each ray starts where it is).
///
/// The slabs are walked on the field's coarsest level first (BrickField::block()), and a slab
/// whose footprint holds a block that matters is walked again on the next finer level, down to
/// macrocells: a large empty region costs the packet a few steps, as the pyramid walk of one ray
/// (render/MacrocellWalk.h).
template <typename Skip>
bool packetStarts(const BrickField& field, const PacketRay* rays, int n, Skip skip, double* start) {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    const openvdb::Vec3d origin = field.origin().asVec3d();
    constexpr double perCell = 1.0 / BrickField::kMacroSize;  // a power of 2: exact
    // In macrocell units: q(t) = p + e t.
    openvdb::Vec3d p[kPacket], e[kPacket];
    openvdb::Vec3d sum(0.0);
    int wanted = 0;
    for (int r = 0; r < n; ++r) {
        p[r] = (rays[r].o - origin) * perCell, e[r] = rays[r].d * perCell;
        if (rays[r].t0 <= rays[r].t1) sum += e[r], ++wanted;
    }
    if (wanted == 0) {
        std::fill(start, start + n, kInfinity);
        return true;
    }
    // The axis of travel: the largest along the rays' mean, which every wanted ray must share.
    const int k = std::abs(sum[0]) >= std::abs(sum[1]) && std::abs(sum[0]) >= std::abs(sum[2]) ? 0
                  : std::abs(sum[1]) >= std::abs(sum[2])                                   ? 1
                                                                                            : 2;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const bool forward = sum[k] > 0.0;
    PacketLanes lanes;
    double lo = kInfinity, hi = -kInfinity;
    for (int r = 0; r < kPacket; ++r) {
        lanes.sLo[r] = kInfinity, lanes.sHi[r] = -kInfinity;
        lanes.ai[r] = lanes.bi[r] = lanes.aj[r] = lanes.bj[r] = 0.0;
        if (r >= n || rays[r].t0 > rays[r].t1) continue;
        if (forward ? !(e[r][k] > 0.0) : !(e[r][k] < 0.0)) return false;
        const double a = p[r][k] + e[r][k] * rays[r].t0, b = p[r][k] + e[r][k] * rays[r].t1;
        lanes.sLo[r] = std::min(a, b), lanes.sHi[r] = std::max(a, b);
        lanes.bi[r] = e[r][i] / e[r][k], lanes.ai[r] = p[r][i] - lanes.bi[r] * p[r][k];
        lanes.bj[r] = e[r][j] / e[r][k], lanes.aj[r] = p[r][j] - lanes.bj[r] * p[r][k];
        lo = std::min(lo, lanes.sLo[r]), hi = std::max(hi, lanes.sHi[r]);
    }
    // Widening against rounding: a point on a face counts in both blocks.
    auto blocksOf = [](double x0, double x1, int size, int count, int& c0, int& c1) {
        const double slack = 1e-9 * (1.0 + std::abs(x0) + std::abs(x1));
        c0 = std::max(0, floorInt((x0 - slack) / size)), c1 = std::min(count - 1, floorInt((x1 + slack) / size));
        return c0 <= c1;
    };
    enum { kPassed, kFound, kTooWide };
    // Whether a block of slab m (its index along k) of a level matters within the rays' footprint.
    auto slab = [&](int level, int m) -> int {
        constexpr int kMaxFootprint = 64;
        const int size = 1 << field.shift(level);  // macrocells per block edge
        const openvdb::Coord count = field.levelDims(level);
        double extents[4];
        slabFootprint(lanes, double(m) * size, double(m + 1) * size, extents);
        int i0, i1, j0, j1;
        if (!(extents[0] <= extents[1] && blocksOf(extents[0], extents[1], size, count[i], i0, i1) &&
              blocksOf(extents[2], extents[3], size, count[j], j0, j1)))
            return kPassed;
        if ((i1 - i0 + 1) * (j1 - j0 + 1) > kMaxFootprint) return kTooWide;
        int c[3];
        c[k] = m;
        for (c[i] = i0; c[i] <= i1; ++c[i])
            for (c[j] = j0; c[j] <= j1; ++c[j])
                if (!skip(field.block(level, c[0], c[1], c[2]))) return kFound;
        return kPassed;
    };
    // Where the first macrocells the rays cross already matter (shadow rays leaving a surface),
    // the walk would come down every level to find that each ray starts where it is: the
    // caller's own start. (Most of Figure 2's shadow rays: its CPU time fell to 0.97.)
    const int firstSlab = std::clamp(floorInt(forward ? lo : hi), 0, field.levelDims(0)[k] - 1);
    if (slab(0, firstSlab) == kFound) return false;
    double face = 0.0;  // where the first slab that matters begins, in macrocells along k
    // Slabs first..last (block indices along k) of a level, in the order of travel.
    auto walk = [&](auto& self, int level, int first, int last) -> int {
        const int size = 1 << field.shift(level);  // macrocells per block edge
        for (int m = forward ? first : last;; m += forward ? 1 : -1) {
            const int found = slab(level, m);
            if (found == kTooWide) return kTooWide;
            if (found == kFound) {
                if (level == 0) {
                    face = forward ? m : m + 1;
                    return kFound;
                }
                // The slab again, on the next level's blocks.
                const int ratio = size >> field.shift(level - 1), fine = field.levelDims(level - 1)[k];
                const int result =
                    self(self, level - 1, m * ratio, std::min(fine - 1, (m + 1) * ratio - 1));
                if (result != kPassed) return result;
            }
            if (m == (forward ? last : first)) return kPassed;
        }
    };
    const int top = field.levelCount() - 1, topSize = 1 << field.shift(top);
    const int topCount = field.levelDims(top)[k];
    const int first = std::clamp(floorInt(lo / topSize), 0, topCount - 1),
              last = std::clamp(floorInt(hi / topSize), 0, topCount - 1);
    const int result = walk(walk, top, first, last);
    if (result == kTooWide) return false;
    for (int r = 0; r < n; ++r) {
        if (result == kPassed || rays[r].t0 > rays[r].t1) {
            start[r] = kInfinity;  // every block the packet crosses is passed over
            continue;
        }
        // Each ray from where it enters the slab (or from its own start, if later).
        const double tEnter = (face - p[r][k]) / e[r][k];
        start[r] = tEnter > rays[r].t1 ? kInfinity
                                       : std::max(rays[r].t0, tEnter - 1e-9 * (1.0 + std::abs(tEnter)));
    }
    return true;
}

}  // namespace volt
