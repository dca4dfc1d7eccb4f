// The composite of a packet of rays in AVX-512 lanes (Compositing::compositeLanes), one ray a
// lane: each lane walks its own ray's macrocells, and every step of the loop takes the next
// sample of every lane's ray together - its place, its value (render/Lanes.h), its transfer
// function's opacity and color, the opacity for its step, and its share of its ray's color,
// front to back. One ray's sum is a chain of dependent multiplies; across a packet's rays the
// chains run side by side. Each lane does composite()'s arithmetic in the same order, with no
// fused multiply-adds (CMakeLists.txt), so the images are the same bytes as one ray at a time.

#include "render/Compositing.h"

#include "render/Lanes.h"
#include "render/MacrocellWalk.h"
#include "render/StepOpacity.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace volt {

using namespace lanes;
using openvdb::Vec3d;

VOLT_AVX512_BEGIN

static_assert(kPacket == 2 * kLanes && kPacket == kOpacityBatch && kPacket == TransferFunction::kBatch);

void Compositing::compositeLanes(const Vec3d* o, const Vec3d* d, const double* t0, const double* t1, int n,
                                 VolumeSegment* seen) const {
    const TransferFunction& tf = settings_.transfer;
    const BrickField& field = *field_;
    const BrickField::Copies view = field.copies();
    // Each lane's walk, and the macrocell it samples from tIn to tOut: samples i < count at
    // tIn + (i + 0.5) dt, as composite() places them, i counted in `index`.
    struct Walk {
        bool flat;  // walksFlat(): as composite()'s walk
        MacrocellCursor at;
        PyramidCursor climb;
    } walk[kPacket];
    alignas(64) double org[3][kPacket] = {}, dir[3][kPacket] = {}, speed[kPacket] = {}, tIn[kPacket] = {},
                       tOut[kPacket] = {}, dt[kPacket] = {}, index[kPacket] = {}, count[kPacket] = {};
    alignas(64) double sum[3][kPacket] = {}, through[kPacket], color[3][kPacket];
    alignas(64) float value[kPacket], alpha[kPacket], voxels[kPacket], opacity[kPacket];
    std::fill(through, through + kPacket, 1.0);
    std::fill(voxels, voxels + kPacket, 1.0f);
    // Lane l into its next macrocell that is not clear (onward: past the one it is in); false
    // where its walk has ended.
    auto clear = [&](const BrickField::Block& b) { return tf.clear(b.lo, b.hi); };
    auto enter = [&](int l, bool onward) {
        Walk& w = walk[l];
        if (!w.flat) {
            const BrickField::Block* b = nullptr;
            return w.climb.next(field, clear, b, tIn[l], tOut[l]);
        }
        if (!w.at.nextKept(field, clear, onward)) return false;
        tIn[l] = w.at.t, tOut[l] = w.at.exit();
        return true;
    };
    // The samples of the macrocells the lanes of `entered` have just entered, in lanes:
    // max(1, ceil(length / step)) of them, as composite()'s visit counts them.
    const double stepVoxels = settings_.stepVoxels;
    auto place = [&](std::uint32_t entered) {
        for (int h = 0; h < 2; ++h) {
            const int at = h * kLanes;
            const Longs m = lanesOf(entered, h);
            const Doubles from = load<Doubles>(tIn + at), length = load<Doubles>(tOut + at) - from,
                          v = load<Doubles>(speed + at);
            const Doubles up = (Doubles)_mm512_maskz_roundscale_pd(0xff, (__m512d)(length * v / stepVoxels),
                                                                   _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC);
            const Doubles samples = up > 1.0 ? up : 1.0;
            const Doubles step = length / samples;
            store(count + at, m ? samples : load<Doubles>(count + at));
            store(dt + at, m ? step : load<Doubles>(dt + at));
            store(index + at, m ? Doubles{} : load<Doubles>(index + at));
            store(voxels + at, __builtin_convertvector(m, Ints) ? __builtin_convertvector(step * v, Floats)
                                                                 : load<Floats>(voxels + at));
        }
    };
    std::uint32_t active = 0;
    for (int k = 0; k < n; ++k) {
        for (int a = 0; a < 3; ++a) org[a][k] = o[k][a], dir[a][k] = d[k][a];
        speed[k] = d[k].length();
        const GridRay ray(o[k], d[k]);
        walk[k].flat = walksFlat(ray, t0[k], t1[k]);
        if (walk[k].flat)
            walk[k].at = MacrocellCursor(field, ray, t0[k], t1[k]);
        else
            walk[k].climb = PyramidCursor(field, ray, t0[k], t1[k]);
        if (enter(k, false)) active |= 1u << k;
    }
    place(active);
    while (active) {
        Doubles p[2][3];
        std::uint32_t unresolved = 0;
        for (int h = 0; h < 2; ++h) {
            const int at = h * kLanes;
            const Doubles t =
                load<Doubles>(tIn + at) + (load<Doubles>(index + at) + 0.5) * load<Doubles>(dt + at);
            for (int a = 0; a < 3; ++a) p[h][a] = load<Doubles>(org[a] + at) + load<Doubles>(dir[a] + at) * t;
            const Cells c = cellsOf(p[h], view, __builtin_convertvector(lanesOf(active, h), Ints));
            const Unsigneds slot = gather(view.slots, brickOf(c, view), c.inside);
            const Ints ready = readyOf(c, slot);
            store(value + at, trilinear(view, c, slot, ready));
            unresolved |= bitsOf(__builtin_convertvector(~ready, Longs), h);
        }
        // The few samples whose brick is not built yet, or that lie past the bricks: alone.
        for (std::uint32_t left = unresolved & active; left; left &= left - 1) {
            const int l = __builtin_ctz(left), h = l / kLanes, i = l % kLanes;
            value[l] = field.sample(Vec3d(p[h][0][i], p[h][1][i], p[h][2][i]));
        }
        tf.alphaAndColors(CpuPath::Avx512, value, kPacket, alpha, color);
        stepOpacities(CpuPath::Avx512, alpha, voxels, opacity);
        // FrontToBack::add of each lane's sample where its opacity is above 0, up to early ray
        // termination; then the lanes whose macrocell has no samples left.
        std::uint32_t ended = 0, done = 0;
        for (int h = 0; h < 2; ++h) {
            const int at = h * kLanes;
            const Doubles a = __builtin_convertvector(load<Floats>(opacity + at), Doubles);
            const Longs adds = lanesOf(active, h) & ~(a <= 0.0);
            const Doubles before = load<Doubles>(through + at);
            for (int c = 0; c < 3; ++c) {
                const Doubles s = load<Doubles>(sum[c] + at);
                store(sum[c] + at, adds ? s + load<Doubles>(color[c] + at) * (before * a) : s);
            }
            const Doubles after = adds ? before * (1.0 - a) : before;
            store(through + at, after);
            const Doubles next = load<Doubles>(index + at) + 1.0;
            store(index + at, next);
            ended |= bitsOf(adds & (after < 1e-3), h);
            done |= bitsOf(next >= load<Doubles>(count + at), h);
        }
        active &= ~ended;
        std::uint32_t entered = 0;
        for (std::uint32_t left = active & done; left; left &= left - 1) {
            const int l = __builtin_ctz(left);
            if (enter(l, true))
                entered |= 1u << l;
            else
                active &= ~(1u << l);
        }
        if (entered) place(entered);
    }
    for (int k = 0; k < n; ++k) {
        FrontToBack out;
        out.color = Vec3(sum[0][k], sum[1][k], sum[2][k]);
        out.through = through[k];
        seen[k] = out.result();
    }
}

VOLT_AVX512_END

}  // namespace volt
