// The bisection march of a batch of rays in vector lanes (Isosurface::marchLanes): each lane
// walks its own ray's macrocells, and takes the batch's next ray once its own is done; every
// step of the loop takes one sample for each lane that is marching, all of them together in
// AVX-512 (util/CpuPath.h): the cells' corners gathered from the bricks' copies, the trilinear
// weights and the strides in lanes. Each lane takes the samples that Isosurface::bisection takes
// for its ray, with the same arithmetic (no fused multiply-adds: CMakeLists.txt), so the hits are
// the same bits.

#include "render/Isosurface.h"

#include "render/Lanes.h"
#include "render/MacrocellWalk.h"
#include "util/CpuPath.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace volt {

using openvdb::Vec3d;

namespace {

using namespace lanes;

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

// The kernel in AVX-512 (the only path where the lanes pay: lanesPay() in util/CpuPath.h), so
// that the gathers' intrinsics and every function that inlines them are compiled for it.
VOLT_AVX512_BEGIN

static_assert(kPacket == 2 * kLanes);  // a vector of doubles is half a packet

struct LaneSample {
    Doubles tb, fb, p[3];
    Longs unresolved;  ///< lanes marching whose sample is sample()'s to take
};

// Where each marching lane samples next - its macrocell's entry, or a stride on (bisection's) -
// and the field there, less the isovalue, where the copies hold it.
[[gnu::always_inline]] inline LaneSample sampleLanes(Lanes& lanes, const BrickField::Copies& view, int h,
                                                     Longs entry, Longs marching, double iso) {
    const int at = h * kLanes;
    const Doubles ta = load<Doubles>(lanes.ta + at), fa = load<Doubles>(lanes.fa + at),
                  end = load<Doubles>(lanes.end + at), perValue = load<Doubles>(lanes.perValue + at),
                  minStride = load<Doubles>(lanes.minStride + at);
    // tb = min(end, ta + max(minStride, |fa| perValue)), as std::min and std::max choose.
    const Doubles x = (fa < 0.0 ? -fa : fa) * perValue;
    const Doubles stride = minStride < x ? x : minStride;
    const Doubles next = ta + stride;
    LaneSample s;
    s.tb = entry ? ta : (next < end ? next : end);
    for (int a = 0; a < 3; ++a) s.p[a] = load<Doubles>(lanes.o[a] + at) + load<Doubles>(lanes.d[a] + at) * s.tb;
    const Cells c = cellsOf(s.p, view, __builtin_convertvector(marching, Ints));
    // The lane's last brick's slot where it samples the same brick again (most steps), else
    // the brick's slot now.
    const Ints brick = (Ints)brickOf(c, view) & c.inside;
    const Ints lastBrick = load<Ints>(lanes.brick + at), same = c.inside & (brick == lastBrick);
    Unsigneds slot = load<Unsigneds>(lanes.slot + at);
    const Ints wanted = c.inside & ~same;
    if (_mm256_movemask_ps((__m256)wanted)) slot = same ? slot : gather(view.slots, (Unsigneds)brick, wanted);
    const Ints ready = readyOf(c, slot);
    store(lanes.brick + at, ready ? brick : Ints{} - 1);
    store(lanes.slot + at, slot);
    const Floats value = trilinear(view, c, slot, ready);
    s.fb = __builtin_convertvector(value, Doubles) - iso;
    s.unresolved = marching & ~__builtin_convertvector(ready, Longs);
    return s;
}

// One step of every marching lane: `entry` lanes sample where their macrocell begins, the others
// of `marching` stride on from their last sample. Writes tb and fb for each; a lane that found no
// crossing moves ta and fa there.
Steps step(Lanes& lanes, const BrickField& field, const BrickField::Copies& view, std::uint32_t entryBits,
           std::uint32_t marchBits, double iso) {
    LaneSample s[2];
    std::uint32_t unresolved = 0;
    // A half with no lane marching is passed over: near a batch's end, steps have one (on Figure
    // 2, 16% of them; 43% before the lanes took the batch's next ray).
    auto idle = [&](int h) { return ((marchBits >> (h * kLanes)) & 0xffu) == 0; };
    for (int h = 0; h < 2; ++h) {
        if (idle(h)) continue;
        s[h] = sampleLanes(lanes, view, h, lanesOf(entryBits, h), lanesOf(marchBits, h), iso);
        unresolved |= bitsOf(s[h].unresolved, h);
    }
    // The few lanes whose brick is not built yet, or whose cell lies past the bricks: alone.
    for (std::uint32_t left = unresolved; left; left &= left - 1) {
        const int l = __builtin_ctz(left), h = l / kLanes, i = l % kLanes;
        s[h].fb[i] = double(field.sample(openvdb::Vec3d(s[h].p[0][i], s[h].p[1][i], s[h].p[2][i]))) - iso;
    }
    Steps out;
    for (int h = 0; h < 2; ++h) {
        if (idle(h)) continue;
        const int at = h * kLanes;
        const Longs entry = lanesOf(entryBits, h), marching = lanesOf(marchBits, h),
                    striding = marching & ~entry;
        const Doubles ta = load<Doubles>(lanes.ta + at), fa = load<Doubles>(lanes.fa + at),
                      end = load<Doubles>(lanes.end + at);
        const Longs crossed = striding & ((fa > 0.0) != (s[h].fb > 0.0));
        const Longs moved = striding & ~crossed;
        const Doubles taNext = moved ? s[h].tb : ta;
        store(lanes.ta + at, taNext);
        store(lanes.fa + at, (entry | moved) ? s[h].fb : fa);
        store(lanes.tb + at, s[h].tb);
        store(lanes.fb + at, s[h].fb);
        out.crossed |= bitsOf(crossed, h);
        out.ended |= bitsOf((entry | moved) & (taNext >= end), h);
    }
    return out;
}

VOLT_AVX512_END

}  // namespace

bool Isosurface::marchesInLanes() const {
    return lanesPay() && clip.planes.empty() && settings_.interpolation == Interpolation::Trilinear &&
           settings_.method == IsoMethod::Bisection && field_->copies().copies;
}

void Isosurface::marchLanes(const Ray* rays, Hit* hits, const int* which, int count, const PacketRay* inGrid,
                            const double* start, bool* found) const {
    const double iso = settings_.isovalue;
    const BrickField::Copies view = field_->copies();
    Lanes lanes;
    std::fill(lanes.brick, lanes.brick + kPacket, -1);
    struct Lane {
        int k = 0;  ///< the lane's ray: rays[which[k]]
        GridRay ray{Vec3d(0.0), Vec3d(0.0)};
        MacrocellCursor at;
        Vec3d absD;
        double s1 = 0.0, before = 0.0, carryT = 0.0, carryF = 0.0;
        bool anyHit = false;
    } lane[kPacket];
    std::uint32_t entry = 0, marching = 0;
    // Lane l into its next macrocell that may hold the isovalue (onward: past the one it is in),
    // there to take its entry sample or to go on from the sample its last macrocell ended on;
    // false where its ray's walk has ended.
    auto enter = [&](int l, bool onward) {
        Lane& w = lane[l];
        auto passes = [&](const BrickField::Block& b) { return passesOver(b); };
        for (const BrickField::Block* kept; (kept = w.at.nextKept(*field_, passes, onward)); onward = true) {
            const double tOut = w.at.exit();
            const BrickField::Block& b = *kept;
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
            return true;
        }
        return false;
    };
    // Lane l to the next of the rays that has a macrocell to march (a lane that finishes its ray
    // takes another, so that the lanes stay busy while there are rays left); false where none.
    int next = 0;
    auto take = [&](int l) {
        while (next < count) {
            const int k = next++;
            const Ray& ray = rays[which[k]];
            Lane& w = lane[l];
            // As intersectFrom(): [tMin, tMax] and the box's span, from start[k] (max is exact, so
            // the order does not matter).
            const double t0 = std::max(inGrid[k].t0, start[k]), t1 = inGrid[k].t1;
            if (!(t0 < t1)) continue;
            w.k = k;
            w.ray = GridRay(inGrid[k].o, inGrid[k].d);
            const Vec3d& d = w.ray.d;
            if (ray.part || !walksFlat(w.ray, t0, t1)) {
                found[which[k]] |= intersectFrom(ray, hits[which[k]], start[k]);  // walked alone
                continue;
            }
            for (int a = 0; a < 3; ++a) lanes.o[a][l] = w.ray.o[a], lanes.d[a][l] = d[a];
            lanes.minStride[l] = settings_.stepVoxels / d.length();
            w.absD = Vec3d(std::abs(d[0]), std::abs(d[1]), std::abs(d[2]));
            w.s1 = t1;
            w.anyHit = ray.anyHit;
            w.carryT = std::numeric_limits<double>::quiet_NaN();
            w.at = MacrocellCursor(*field_, w.ray, t0, t1);
            if (enter(l, false)) return;
        }
    };
    for (int l = 0; l < kPacket; ++l) take(l);
    while (marching) {
        const Steps steps = step(lanes, *field_, view, entry, marching, iso);
        entry = 0;
        for (std::uint32_t left = steps.crossed; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            Lane& w = lane[l];
            const double tHit =
                w.anyHit ? lanes.tb[l] : refine(w.ray, lanes.ta[l], lanes.fa[l], lanes.tb[l], lanes.fb[l]);
            marching &= ~(1u << l);
            if (tHit <= w.before) {  // else beyond the search: another's
                const int r = which[w.k];
                hits[r].t = tHit, hits[r].object = this, hits[r].part = -1;
                found[r] = true;
            }
            take(l);
        }
        for (std::uint32_t left = steps.ended & ~steps.crossed; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            Lane& w = lane[l];
            w.carryT = lanes.ta[l], w.carryF = lanes.fa[l];
            marching &= ~(1u << l);
            if (!enter(l, true)) take(l);
        }
    }
}

}  // namespace volt
