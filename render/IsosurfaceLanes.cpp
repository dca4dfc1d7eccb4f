// The bisection march of a packet of rays in vector lanes (Isosurface::marchLanes): each lane
// walks its own ray's macrocells, and every step of the loop takes one sample for each lane
// that is marching, all of them together in the widest vector unit (util/CpuPath.h): the
// cells' corners gathered from the bricks' copies, the trilinear weights and the strides in
// lanes. Each lane takes the samples that Isosurface::bisection takes for its ray, with the same
// arithmetic (no fused multiply-adds: CMakeLists.txt), so the hits are the same bits.

#include "render/Isosurface.h"

#include "render/MacrocellWalk.h"
#include "util/CpuPath.h"

#include <immintrin.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace volt {

using openvdb::Vec3d;

namespace {

// Always inlined, no call between paths sees a vector argument (GCC warns that a 64-byte vector
// argument's ABI depends on AVX-512).
#pragma GCC diagnostic ignored "-Wpsabi"

// The marching lanes' state, a packet's worth in each array.
struct Lanes {
    alignas(64) double o[3][kPacket], d[3][kPacket];
    alignas(64) double ta[kPacket], fa[kPacket];  ///< the last sample: where, and its value less the isovalue
    alignas(64) double end[kPacket];              ///< where the macrocell's march ends
    alignas(64) double perValue[kPacket];         ///< 1 / the macrocell's bound on the slope along the ray
    alignas(64) double minStride[kPacket];
    alignas(64) double tb[kPacket], fb[kPacket];  ///< the sample a step took
    alignas(64) std::int32_t brick[kPacket];      ///< the brick of the lane's last sample (-1: none)
    alignas(64) std::uint32_t slot[kPacket];      ///< and its slot
};
/// Lanes whose step found a crossing in [ta, tb], and lanes that reached their macrocell's end.
struct Steps {
    std::uint32_t crossed = 0, ended = 0;
};


// One step of every marching lane: `entry` lanes sample where their macrocell begins, the
// others of `marching` stride on from their last sample. Writes tb and fb for each; a lane that
// found no crossing moves ta and fa there. Each path's step() is the kernel compiled for it.
namespace baseline {
constexpr int kGatherBits = 0;
#include "render/IsosurfaceLanesKernel.inl"
}  // namespace baseline
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v2")
namespace sse4 {
constexpr int kGatherBits = 0;
#include "render/IsosurfaceLanesKernel.inl"
}  // namespace sse4
#pragma GCC pop_options
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v3")
namespace avx2 {
constexpr int kGatherBits = 256;
#include "render/IsosurfaceLanesKernel.inl"
}  // namespace avx2
#pragma GCC pop_options
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v4")
namespace avx512 {
constexpr int kGatherBits = 512;
#include "render/IsosurfaceLanesKernel.inl"
}  // namespace avx512
#pragma GCC pop_options

Steps step(Lanes& lanes, const BrickField& field, std::uint32_t entry, std::uint32_t marching, double iso) {
    using Kernel = Steps (*)(Lanes&, const BrickField&, std::uint32_t, std::uint32_t, double);
    static const Kernel kernel = forCpu<Kernel>({baseline::step, sse4::step, avx2::step, avx512::step});
    return kernel(lanes, field, entry, marching, iso);
}

}  // namespace

bool Isosurface::lanesPay() {
    // Only AVX-512 pays: its masks and gathers make the lanes quicker than rays marched one by
    // one, where on the narrower paths the lanes took Figure 2 from 0.456 s to 0.65-0.68 s
    // (AVX2's gathers included; docs/performance.md).
    static const bool pays = cpuPath() == CpuPath::Avx512;
    return pays;
}

bool Isosurface::marchesInLanes() const {
    return lanesPay() && clip.planes.empty() && settings_.interpolation == Interpolation::Trilinear &&
           settings_.method == IsoMethod::Bisection && field_->copies().copies;
}

void Isosurface::marchLanes(const Ray* rays, Hit* hits, const int* which, int count, const PacketRay* inGrid,
                            const double* start, bool* found) const {
    const double iso = settings_.isovalue;
    auto skip = [&](const BrickField::Block& b) { return b.lo > iso || iso > b.hi; };
    Lanes lanes;
    std::fill(lanes.brick, lanes.brick + kPacket, -1);
    struct Lane {
        GridRay ray{Vec3d(0.0), Vec3d(0.0)};
        MacrocellCursor at;
        Vec3d absD;
        double s1 = 0.0, before = 0.0, carryT = 0.0, carryF = 0.0;
        bool anyHit = false;
    } lane[kPacket];
    std::uint32_t entry = 0, marching = 0;
    // Lane l into its next macrocell that may hold the isovalue (onward: past the one it is in),
    // there to take its entry sample or to go on from the sample its last macrocell ended on.
    auto enter = [&](int l, bool onward) {
        Lane& w = lane[l];
        for (;; onward = true) {
            if (onward && !w.at.next(w.at.exit())) return;  // its walk has ended
            const double tOut = w.at.exit();
            const BrickField::Block& b = w.at.block(*field_);
            if (skip(b)) continue;
            // As intersectFrom's visit: the march samples up to where the macrocell ends, even
            // where the search ends before.
            double end = tOut;
            if (tOut >= w.s1 && !w.anyHit) end = std::max(end, macrocellSpan(w.ray, w.at.t, tOut, w.at.t).t1);
            w.before = tOut;
            lanes.ta[l] = w.at.t, lanes.end[l] = end;
            lanes.perValue[l] = 1.0 / double(b.alongRay(w.absD));
            if (w.at.t == w.carryT) {
                lanes.fa[l] = w.carryF;
                if (w.at.t >= end) continue;  // nothing to sample here, and the same to carry on
            } else {
                entry |= 1u << l;
            }
            marching |= 1u << l;
            return;
        }
    };
    for (int k = 0; k < count; ++k) {
        const Ray& ray = rays[which[k]];
        Lane& w = lane[k];
        // As intersectFrom(): [tMin, tMax] and the box's span, from start[k] (max is exact, so
        // the order does not matter).
        const double t0 = std::max(inGrid[k].t0, start[k]), t1 = inGrid[k].t1;
        if (!(t0 < t1)) continue;
        w.ray = GridRay(inGrid[k].o, inGrid[k].d);
        const Vec3d& d = w.ray.d;
        if (ray.part || !walksFlat(w.ray, t0, t1)) {
            found[which[k]] |= intersectFrom(ray, hits[which[k]], start[k]);  // walked alone
            continue;
        }
        for (int a = 0; a < 3; ++a) lanes.o[a][k] = w.ray.o[a], lanes.d[a][k] = d[a];
        lanes.minStride[k] = settings_.stepVoxels / d.length();
        w.absD = Vec3d(std::abs(d[0]), std::abs(d[1]), std::abs(d[2]));
        w.s1 = t1;
        w.anyHit = ray.anyHit;
        w.carryT = std::numeric_limits<double>::quiet_NaN();
        w.at = MacrocellCursor(*field_, w.ray, t0, t1);
        enter(k, false);
    }
    while (marching) {
        const Steps steps = step(lanes, *field_, entry, marching, iso);
        entry = 0;
        for (std::uint32_t left = steps.crossed; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            Lane& w = lane[l];
            const double tHit =
                w.anyHit ? lanes.tb[l] : refine(w.ray, lanes.ta[l], lanes.fa[l], lanes.tb[l], lanes.fb[l]);
            marching &= ~(1u << l);
            if (tHit > w.before) continue;  // beyond the search: another's
            Hit& hit = hits[which[l]];
            hit.t = tHit, hit.object = this, hit.part = -1;
            found[which[l]] = true;
        }
        for (std::uint32_t left = steps.ended & ~steps.crossed; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            Lane& w = lane[l];
            w.carryT = lanes.ta[l], w.carryF = lanes.fa[l];
            marching &= ~(1u << l);
            enter(l, true);
        }
    }
}

}  // namespace volt
