// The maximum (minimum) along a batch of rays in AVX-512 lanes (ExtremeProjection::extremeLanes),
// one ray a lane, each lane taking the batch's next ray once its own is done, in two passes that
// each keep every lane at the same kind of step:
// 1. the walks through the macrocells: each step tests every lane's macrocell against its ray's
//    floor and the constant macrocells it crossed before (the bounds gathered from the bricks'
//    records, BrickField::Copies) and steps past it, keeping those that may hold the extreme in a
//    list for the ray;
// 2. the walks through the cells of each ray's kept macrocells, in order: each step gathers every
//    lane's cell's corners from the bricks' copies and, where they may beat its best, works out
//    the cubic along its ray and the cubic's largest value (Cubic::maxOn, alone only where that
//    needs roots); a kept macrocell whose bound is no more than the best by then is passed over.
// Each lane takes extreme()'s steps and does its arithmetic in the same order, with no fused
// multiply-adds (render/CMakeLists.txt), so the results are the same bits. (One loop whose lanes
// switched between the two kinds of step took 1.2 times as long: docs/performance.md.)

#include "render/ExtremeProjection.h"

#include "render/Lanes.h"
#include "render/MacrocellWalk.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace volt {

using namespace lanes;
using openvdb::Vec3d;

namespace {

// The lanes' rays and walks, a packet's worth in each array.
struct Walks {
    // The ray (index space) and GridRay's 1 / d; the search's floor and best so far (both times
    // the sign), and the t of the best.
    alignas(64) double o[3][kPacket], d[3][kPacket], inverse[3][kPacket];
    alignas(64) double floor[kPacket], best[kPacket], tAt[kPacket];
    // The macrocell walk, as MacrocellCursor keeps it, and the record of its macrocell's brick.
    alignas(64) double t[kPacket], t1[kPacket], next[3][kPacket], delta[3][kPacket];
    alignas(64) std::int32_t macro[3][kPacket], step[3][kPacket], stride[3][kPacket], brick[kPacket];
    alignas(64) std::uint32_t slot[kPacket];
    // The walk through a macrocell's cells, as walkCells keeps it, up to where the macrocell ends.
    alignas(64) double cellT[kPacket], cellEnd[kPacket], cellNext[3][kPacket], cellDelta[3][kPacket];
    alignas(64) std::int32_t cell[3][kPacket];
    // A step's cell: its corners (times the sign) and where the ray leaves it.
    alignas(64) float corners[8][kPacket];
    alignas(64) double cellOut[kPacket];
    // A step's macrocell: its bound (times the sign) and where the ray leaves it.
    alignas(64) double bound[kPacket], tOut[kPacket];
    // The first pass's: the greatest value (times the sign) of the constant macrocells the ray has
    // crossed so far, over more than a millionth of a voxel (so that the walk through their cells
    // visits one inside them, past any cell before that rounding put first). The search finds
    // exactly that value there (the cubic of 8 equal corners is that constant), so no macrocell
    // after them bounded by it holds the first extreme: past a level set's first stretch of
    // background, the rest of its ray. And the ray's voxels per unit of t.
    alignas(64) double constant[kPacket], speed[kPacket];
};

// A macrocell that the first pass keeps for the second: where the ray enters and leaves it, its
// bound (times the sign), which it is and its brick's record.
struct Kept {
    double t, tOut, bound;
    std::int32_t macro[3];
    std::uint32_t slot;
};

VOLT_AVX512_BEGIN

static_assert(kPacket == 2 * kLanes);  // a vector of doubles is half a packet

[[gnu::always_inline]] inline Ints intsOf(Longs m) { return __builtin_convertvector(m, Ints); }
[[gnu::always_inline]] inline Longs longsOf(Ints m) { return __builtin_convertvector(m, Longs); }

// std::min(a, b) and std::max(a, b) as they choose.
[[gnu::always_inline]] inline Doubles minOf(Doubles a, Doubles b) { return b < a ? b : a; }
[[gnu::always_inline]] inline Doubles maxOf(Doubles a, Doubles b) { return a < b ? b : a; }

// The axis a walk steps on, as walkCells and MacrocellCursor::next choose it.
struct Axis {
    Longs x, y, z;
};
[[gnu::always_inline]] inline Axis axisOf(Doubles tx, Doubles ty, Doubles tz) {
    const Longs xFirst = tx < ty, bx = xFirst & (tx < tz), by = ~xFirst & (ty < tz);
    return {bx, by, ~bx & ~by};
}

// MacrocellCursor::exit() in lanes at..at + 7.
[[gnu::always_inline]] inline Doubles exitOf(const Walks& w, int at) {
    return minOf(minOf(load<Doubles>(w.next[0] + at), load<Doubles>(w.next[1] + at)),
                 minOf(load<Doubles>(w.next[2] + at), load<Doubles>(w.t1 + at)));
}

// MacrocellCursor::next(tOut) for the lanes of `go` in half h; the lanes whose walk ends.
[[gnu::always_inline]] inline std::uint32_t stepMacrocells(Walks& w, int h, Longs go, Doubles tOut,
                                                           const Unsigneds dims[3]) {
    const int at = h * kLanes;
    const Doubles t1 = load<Doubles>(w.t1 + at);
    const Longs on = go & ~(tOut >= t1);
    store(w.t + at, on ? tOut : load<Doubles>(w.t + at));
    const Doubles tx = load<Doubles>(w.next[0] + at), ty = load<Doubles>(w.next[1] + at),
                  tz = load<Doubles>(w.next[2] + at);
    const Axis s = axisOf(tx, ty, tz);
    const Longs axis[3] = {s.x & on, s.y & on, s.z & on};
    Unsigneds before[3], after[3];
    Ints inside = intsOf(on);
    for (int a = 0; a < 3; ++a) {
        const Doubles n = load<Doubles>(w.next[a] + at);
        store(w.next[a] + at, n + (axis[a] ? load<Doubles>(w.delta[a] + at) : Doubles{}));
        before[a] = load<Unsigneds>(w.macro[a] + at);
        after[a] = before[a] + (Unsigneds)(intsOf(axis[a]) ? load<Ints>(w.step[a] + at) : Ints{});
        store(w.macro[a] + at, after[a]);
        inside &= after[a] < dims[a];
    }
    // Into the next brick when the step leaves this one's pair of macrocells on its axis.
    const Ints brick = load<Ints>(w.brick + at), stride0 = load<Ints>(w.stride[0] + at),
               stride1 = load<Ints>(w.stride[1] + at), stride2 = load<Ints>(w.stride[2] + at);
    const Ints cross0 = (Ints)((after[0] ^ before[0]) >> 1) != 0,
               cross1 = (Ints)((after[1] ^ before[1]) >> 1) != 0,
               cross2 = (Ints)((after[2] ^ before[2]) >> 1) != 0;
    store(w.brick + at, (Ints)((Unsigneds)brick + (Unsigneds)(cross0   ? stride0
                                                              : cross1 ? stride1
                                                              : cross2 ? stride2
                                                                       : Ints{})));
    return bitsOf(go & ~longsOf(inside), h);
}

VOLT_AVX512_END

}  // namespace

VOLT_AVX512_BEGIN

void ExtremeProjection::extremeLanes(const Stretch* rays, int count, double& near, double* value,
                                     double* tAt) const {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    const BrickField& field = *field_;
    const BrickField::Copies view = field.copies();
    const double sign = sign_;
    const openvdb::Coord macroDims = field.macroDims();
    const Unsigneds dims[3] = {Unsigneds{} + std::uint32_t(macroDims[0]),
                               Unsigneds{} + std::uint32_t(macroDims[1]),
                               Unsigneds{} + std::uint32_t(macroDims[2])};
    const Unsigneds origin[3] = {Unsigneds{} + std::uint32_t(view.origin[0]),
                                 Unsigneds{} + std::uint32_t(view.origin[1]),
                                 Unsigneds{} + std::uint32_t(view.origin[2])};
    const std::uint32_t hiOrLo = sign > 0.0 ? 1u : 0u;  // Block's float that bounds: hi, or lo
    Walks w{};         // lanes past the batch's rays compute on zeros, not on whatever the stack held
    int ray[kPacket];  // each lane's: rays[ray[l]]
    // Each ray's floor, from where the batch's middle ray peaks (searched alone first: the
    // batch's rays are a few blocks of 4x4 pixels, and their own peaks are only the second
    // pass's), and its kept macrocells, in the list of the lane that walks it: kept[lane[k]][first[k]]
    // up to [last[k]], the first `size` of each list in use.
    thread_local std::vector<Kept> kept[kPacket];
    double floor[kBatch];
    int lane[kBatch], first[kBatch], last[kBatch], size[kPacket] = {};

    // The middle ray, searched alone, is not the lanes' again.
    const int middle = count / 2;
    value[middle] = extreme(rays[middle].o, rays[middle].d, rays[middle].t0, rays[middle].t1, tAt[middle]);
    near = tAt[middle];
    int taken = 0;
    auto nextRay = [&] {  // the batch's next ray for the lanes, or -1
        if (taken == middle) ++taken;
        return taken < count ? taken++ : -1;
    };
    // The first pass.
    auto walkNext = [&](int l) {
        const int k = nextRay();
        if (k < 0) return false;
        const Stretch& r = rays[k];
        const MacrocellCursor at(field, GridRay(r.o, r.d), r.t0, r.t1);
        ray[l] = k, lane[k] = l, first[k] = size[l];
        for (int a = 0; a < 3; ++a) {
            w.delta[a][l] = at.tDelta[a];
            w.step[a][l] = at.step[a], w.stride[a][l] = std::int32_t(at.stride[a]);
        }
        w.next[0][l] = at.tx, w.next[1][l] = at.ty, w.next[2][l] = at.tz;
        w.macro[0][l] = std::int32_t(at.x), w.macro[1][l] = std::int32_t(at.y),
        w.macro[2][l] = std::int32_t(at.z);
        w.brick[l] = std::int32_t(at.brick);
        w.t[l] = at.t, w.t1[l] = at.t1;
        w.floor[l] = floor[k] = floorNear(r.o, r.d, r.t0, r.t1, near);
        w.constant[l] = -kInfinity, w.speed[l] = r.d.length();
        return true;
    };
    std::uint32_t walking = 0;
    for (int l = 0; l < kPacket; ++l)
        if (walkNext(l)) walking |= 1u << l;
    while (walking) {
        // Each lane's macrocell's brick's record (built first where it is not yet) and bound.
        std::uint32_t unready = 0;
        for (int h = 0; h < 2; ++h) {
            const int at = h * kLanes;
            const Ints m = intsOf(lanesOf(walking, h));
            const Unsigneds slot = gather(view.slots, load<Unsigneds>(w.brick + at), m);
            store(w.slot + at, slot);
            unready |= bitsOf(longsOf(m & ~((slot - 1u) < BrickField::kReady)), h);
        }
        for (std::uint32_t left = unready; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            const std::size_t brick = std::size_t(w.brick[l]);
            field.macrocellOf(brick, 0);
            w.slot[l] = std::atomic_ref<std::uint32_t>(const_cast<std::uint32_t&>(view.slots[brick]))
                            .load(std::memory_order_acquire);
        }
        std::uint32_t keeps = 0;
        for (int h = 0; h < 2; ++h) {
            const int at = h * kLanes;
            const Longs m = lanesOf(walking, h);
            const Unsigneds sub = (load<Unsigneds>(w.macro[0] + at) & 1u) |
                                  (load<Unsigneds>(w.macro[1] + at) & 1u) << 1 |
                                  (load<Unsigneds>(w.macro[2] + at) & 1u) << 2;
            // The macrocell's bound (hi, or lo for the minimum) and its other end.
            const Unsigneds index = (load<Unsigneds>(w.slot + at) * 8u + sub) * 5u;
            Doubles bound = __builtin_convertvector(
                        gather(view.macrocells, (Ints)(index + hiOrLo), intsOf(m)), Doubles),
                    other = __builtin_convertvector(
                        gather(view.macrocells, (Ints)(index + (1u - hiOrLo)), intsOf(m)), Doubles);
            if (sign < 0.0) bound = -bound, other = -other;
            const Doubles tOut = exitOf(w, at), constant = load<Doubles>(w.constant + at);
            store(w.bound + at, bound), store(w.tOut + at, tOut);
            // Kept where its bound is not below the floor nor the constants crossed, and the ray
            // has a stretch in it.
            const Doubles t = load<Doubles>(w.t + at);
            const Longs crosses = m & (t < tOut);
            keeps |= bitsOf(crosses & ~(bound < load<Doubles>(w.floor + at)) & ~(bound <= constant), h);
            const Longs constantHere =
                m & (other == bound) & ((tOut - t) * load<Doubles>(w.speed + at) > 1e-6);
            store(w.constant + at, constantHere ? maxOf(constant, bound) : constant);
        }
        for (std::uint32_t left = keeps; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            std::vector<Kept>& list = kept[l];
            if (size[l] == int(list.size())) list.resize(std::max<std::size_t>(64, 2 * list.size()));
            list[size[l]++] = {
                w.t[l], w.tOut[l], w.bound[l], {w.macro[0][l], w.macro[1][l], w.macro[2][l]}, w.slot[l]};
        }
        std::uint32_t ended = 0;
        for (int h = 0; h < 2; ++h)
            ended |= stepMacrocells(w, h, lanesOf(walking, h), load<Doubles>(w.tOut + h * kLanes), dims);
        for (std::uint32_t left = ended; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            last[ray[l]] = size[l];
            if (!walkNext(l)) walking &= ~(1u << l);
        }
    }

    // The second pass: lane l's next macrocell is kept[lane[k]][next[l]] of its ray k's.
    int next[kPacket];
    taken = 0;
    auto start = [&](int l) {
        const int k = nextRay();
        if (k < 0) return false;
        const Stretch& r = rays[k];
        const GridRay g(r.o, r.d);
        ray[l] = k, next[l] = first[k];
        for (int a = 0; a < 3; ++a) {
            w.o[a][l] = r.o[a], w.d[a][l] = r.d[a], w.inverse[a][l] = g.inverse[a];
            w.cellDelta[a][l] = r.d[a] > 0.0 ? g.inverse[a] : r.d[a] < 0.0 ? -g.inverse[a] : kInfinity;
            w.step[a][l] = r.d[a] > 0.0 ? 1 : r.d[a] < 0.0 ? -1 : 0;
        }
        w.floor[l] = floor[k];
        w.best[l] = -kInfinity, w.tAt[l] = r.t0;
        return true;
    };
    // Lane l into its ray's next kept macrocell whose bound may beat its best, there to start
    // walking its cells, or on to its next ray's; false where no ray is left.
    std::uint32_t entering = 0;
    auto enter = [&](int l) {
        for (;;) {
            const int k = ray[l];
            const Kept* list = kept[lane[k]].data();
            while (next[l] < last[k] && list[next[l]].bound <= w.best[l]) ++next[l];
            if (next[l] < last[k]) {
                const Kept& m = list[next[l]++];
                w.cellT[l] = m.t, w.cellEnd[l] = m.tOut, w.slot[l] = m.slot;
                for (int a = 0; a < 3; ++a) w.macro[a][l] = m.macro[a];
                entering |= 1u << l;
                return true;
            }
            if (w.best[l] == -kInfinity) {  // the floor's point was not reached after all: alone
                const Stretch& r = rays[k];
                value[k] = extreme(r.o, r.d, r.t0, r.t1, tAt[k]);
            } else {
                value[k] = sign * w.best[l], tAt[k] = w.tAt[l];
            }
            near = tAt[k];
            if (!start(l)) return false;
        }
    };
    std::uint32_t inCells = 0;
    for (int l = 0; l < kPacket; ++l)
        if (start(l) && enter(l)) inCells |= 1u << l;
    while (inCells) {
        // The entering lanes' walks through their macrocells' cells, from where the ray enters.
        for (int h = 0; h < 2; ++h) {
            const int at = h * kLanes;
            const Longs enters = lanesOf(entering, h);
            if (!bitsOf(enters, h)) continue;
            const Doubles t = load<Doubles>(w.cellT + at);
            for (int a = 0; a < 3; ++a) {
                const Doubles d = load<Doubles>(w.d[a] + at), inverse = load<Doubles>(w.inverse[a] + at);
                const Doubles p = load<Doubles>(w.o[a] + at) + d * t;
                const Ints truncated = __builtin_convertvector(p, Ints);
                // floorInt(p); unsigned, so that lanes not entering wrap instead of overflowing.
                const Ints cell = (Ints)((Unsigneds)truncated +
                                         (Unsigneds)intsOf(p < __builtin_convertvector(truncated, Doubles)));
                // The face ahead: cell + 1 going up, cell going down.
                const Doubles face =
                    __builtin_convertvector((Ints)((Unsigneds)cell - (Unsigneds)intsOf(d > 0.0)), Doubles);
                const Doubles tNext = (d > 0.0) | (d < 0.0) ? t + (face - p) * inverse : kInfinity;
                store(w.cellNext[a] + at, enters ? tNext : load<Doubles>(w.cellNext[a] + at));
                store(w.cell[a] + at, intsOf(enters) ? cell : load<Ints>(w.cell[a] + at));
            }
        }
        entering = 0;
        // Each lane's cell's corners, from its macrocell's brick's copy where the cell is in it
        // (alone where rounding put the walk's first cell in the brick before).
        std::uint32_t alone = 0;
        for (int h = 0; h < 2; ++h) {
            const int at = h * kLanes;
            const Ints m = intsOf(lanesOf(inCells, h));
            if (!bitsOf(longsOf(m), h)) continue;
            Unsigneds local[3];
            Ints inBrick = m;
            for (int a = 0; a < 3; ++a) {
                local[a] = load<Unsigneds>(w.cell[a] + at) - origin[a];
                inBrick &= (local[a] >> 3) == (load<Unsigneds>(w.macro[a] + at) >> 1);
            }
            constexpr int kStored = BrickField::kStored, sx = kStored * kStored, sy = kStored;
            const Ints first = (Ints)((load<Unsigneds>(w.slot + at) & (Unsigneds)inBrick) *
                                          std::uint32_t(BrickField::kStoredSamples) +
                                      ((local[0] & 7) * kStored + (local[1] & 7)) * kStored + (local[2] & 7));
            const float* s = view.copies;
            const Longs c04 = gatherPairs(s, first, inBrick), c15 = gatherPairs(s + sx, first, inBrick),
                        c26 = gatherPairs(s + sy, first, inBrick),
                        c37 = gatherPairs(s + sx + sy, first, inBrick);
            store(w.corners[0] + at, lowOf(c04)), store(w.corners[4] + at, highOf(c04));
            store(w.corners[1] + at, lowOf(c15)), store(w.corners[5] + at, highOf(c15));
            store(w.corners[2] + at, lowOf(c26)), store(w.corners[6] + at, highOf(c26));
            store(w.corners[3] + at, lowOf(c37)), store(w.corners[7] + at, highOf(c37));
            alone |= bitsOf(longsOf(m & ~inBrick), h);
        }
        for (std::uint32_t left = alone; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            float c[8];
            field.corners(w.cell[0][l], w.cell[1][l], w.cell[2][l], c);
            for (int i = 0; i < 8; ++i) w.corners[i][l] = c[i];
        }
        // Each cell's cubic where its corners may beat the best, its largest value where no
        // roots are needed; then on to the next cell.
        std::uint32_t roots = 0;
        for (int h = 0; h < 2; ++h) {
            const int at = h * kLanes;
            const Longs m = lanesOf(inCells, h);
            if (!bitsOf(m, h)) continue;
            Floats c[8];
            for (int i = 0; i < 8; ++i) {
                c[i] = load<Floats>(w.corners[i] + at);
                if (sign < 0.0) c[i] = -c[i];
                store(w.corners[i] + at, c[i]);
            }
            Floats top = c[0];
            for (int i = 1; i < 8; ++i) top = top < c[i] ? c[i] : top;
            const Doubles cellTop = __builtin_convertvector(top, Doubles);
            const Doubles floor = load<Doubles>(w.floor + at), best = load<Doubles>(w.best + at);
            const Longs visits = m & ~((cellTop < floor) | (cellTop <= best));
            const Doubles cIn = load<Doubles>(w.cellT + at), end = load<Doubles>(w.cellEnd + at);
            const Doubles tx = load<Doubles>(w.cellNext[0] + at), ty = load<Doubles>(w.cellNext[1] + at),
                          tz = load<Doubles>(w.cellNext[2] + at);
            const Doubles cOut = minOf(minOf(tx, ty), minOf(tz, end));
            store(w.cellOut + at, cOut);
            if (bitsOf(visits, h)) {
                // alongRay(c, o + d cIn - cell, d), term by term.
                Doubles q[3], e[3];
                for (int a = 0; a < 3; ++a) {
                    e[a] = load<Doubles>(w.d[a] + at);
                    q[a] = (load<Doubles>(w.o[a] + at) + e[a] * cIn) -
                           __builtin_convertvector(load<Ints>(w.cell[a] + at), Doubles);
                }
                Doubles v[8];
                for (int i = 0; i < 8; ++i) v[i] = __builtin_convertvector(c[i], Doubles);
                const Doubles A = v[0], B = v[1] - A, C = v[2] - A, D = v[4] - A;
                const Doubles E = v[3] - v[2] - B, F = v[5] - v[4] - B, G = v[6] - v[4] - C;
                const Doubles H = v[7] - v[6] - v[5] + v[4] - E;
                const Doubles x = q[0], y = q[1], z = q[2];
                const Doubles fx = B + E * y + (F + H * y) * z, fy = C + E * x + (G + H * x) * z,
                              fz = D + F * x + (G + H * x) * y;
                const Doubles k0 = A + B * x + (C + E * x) * y + (D + F * x + (G + H * x) * y) * z;
                const Doubles k1 = fx * e[0] + fy * e[1] + fz * e[2];
                const Doubles k2 =
                    e[0] * e[1] * (E + H * z) + e[0] * e[2] * (F + H * y) + e[1] * e[2] * (G + H * x);
                const Doubles k3 = H * e[0] * e[1] * e[2];
                // Cubic::maxOn(0, cOut - cIn, s, wanted) up to its roots.
                const Doubles s0{}, s1 = cOut - cIn;
                const Doubles span = s1 - s0, f0 = ((k3 * s0 + k2) * s0 + k1) * s0 + k0,
                              d1 = ((3.0 * k3 * s0 + 2.0 * k2) * s0 + k1) * span,
                              d2 = (3.0 * k3 * s0 + k2) * span * span, d3 = k3 * span * span * span;
                constexpr double kThird = 1.0 / 3.0;
                const Doubles b1 = f0 + d1 * kThird, b2 = f0 + (2.0 * d1 + d2) * kThird,
                              f1 = f0 + d1 + d2 + d3;
                const Doubles ends = maxOf(f0, f1), inner = maxOf(b1, b2);
                const Doubles s = f0 >= f1 ? s0 : s1;
                const Doubles wanted = maxOf(best, floor);
                const Longs monotone = inner <= ends;
                const Doubles found = monotone ? ends : inner;
                roots |= bitsOf(visits & ~monotone & ~(inner < wanted), h);
                const Longs better = visits & monotone & (found > best) & (found >= wanted);
                store(w.best + at, better ? found : best);
                store(w.tAt + at, better ? cIn + s : load<Doubles>(w.tAt + at));
            }
        }
        for (std::uint32_t left = roots; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            float c[8];
            for (int i = 0; i < 8; ++i) c[i] = w.corners[i][l];
            const Vec3d o(w.o[0][l], w.o[1][l], w.o[2][l]), d(w.d[0][l], w.d[1][l], w.d[2][l]);
            const openvdb::Coord cell(w.cell[0][l], w.cell[1][l], w.cell[2][l]);
            const double cIn = w.cellT[l], best = w.best[l];
            const double wanted = std::max(best, w.floor[l]);
            double s;
            const double found =
                alongRay(c, o + d * cIn - cell.asVec3d(), d).maxOn(0.0, w.cellOut[l] - cIn, s, wanted);
            if (found > best && found >= wanted) w.best[l] = found, w.tAt[l] = cIn + s;
        }
        // walkCells' step, and the lanes whose macrocell's stretch is done on to the next.
        std::uint32_t done = 0;
        for (int h = 0; h < 2; ++h) {
            const int at = h * kLanes;
            const Longs m = lanesOf(inCells, h);
            if (!bitsOf(m, h)) continue;
            const Doubles t = load<Doubles>(w.cellOut + at), end = load<Doubles>(w.cellEnd + at);
            const Axis s = axisOf(load<Doubles>(w.cellNext[0] + at), load<Doubles>(w.cellNext[1] + at),
                                  load<Doubles>(w.cellNext[2] + at));
            const Longs axis[3] = {s.x & m, s.y & m, s.z & m};
            for (int a = 0; a < 3; ++a) {
                const Doubles n = load<Doubles>(w.cellNext[a] + at);
                store(w.cellNext[a] + at, n + (axis[a] ? load<Doubles>(w.cellDelta[a] + at) : Doubles{}));
                store(w.cell[a] + at,
                      load<Ints>(w.cell[a] + at) + (intsOf(axis[a]) ? load<Ints>(w.step[a] + at) : Ints{}));
            }
            store(w.cellT + at, m ? t : load<Doubles>(w.cellT + at));
            done |= bitsOf(m & ~(t < end), h);
        }
        for (std::uint32_t left = done; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            if (!enter(l)) inCells &= ~(1u << l);
        }
    }
}

VOLT_AVX512_END

}  // namespace volt
