#pragma once
// What the AVX-512 kernels share (render/IsosurfaceLanes.cpp, render/BatchLanes.cpp,
// render/CompositeLanes.cpp, render/ExtremeLanes.cpp): lanes as GCC vectors, 8 doubles or 8
// floats and ints, a packet's masks as lanes, and BrickField::sample() at 8 points at once from
// the bricks' copies (BrickField::copies()), with its arithmetic, so the same bits.
//
//   const lanes::Cells c = lanes::cellsOf(p, view, take);       // p: 3 Doubles, index space
//   const lanes::Unsigneds slot = lanes::gather(view.slots, lanes::brickOf(c, view), c.inside);
//   const lanes::Ints ready = lanes::readyOf(c, slot);          // the others: field.sample()'s
//   const lanes::Floats v = lanes::trilinear(view, c, slot, ready);
//
// Everything here is compiled for AVX-512 and always inlined: include it only in a kernel that is
// compiled between VOLT_AVX512_BEGIN and VOLT_AVX512_END and runs only on that path
// (util/CpuPath.h), since an intrinsic inlines only into code built for its instructions.

#include "render/BrickField.h"

#include <immintrin.h>

#include <cstdint>
#include <cstring>

// The helpers pass vectors by value; always inlined, no call sees one (GCC warns that a 64-byte
// vector argument's ABI depends on AVX-512).
#pragma GCC diagnostic ignored "-Wpsabi"

VOLT_AVX512_BEGIN

namespace volt::lanes {

constexpr int kLanes = 8;
using Doubles = double __attribute__((vector_size(kLanes * sizeof(double))));
using Longs = std::int64_t __attribute__((vector_size(kLanes * sizeof(double))));
using Floats = float __attribute__((vector_size(kLanes * sizeof(float))));
using Ints = std::int32_t __attribute__((vector_size(kLanes * sizeof(float))));
using Unsigneds = std::uint32_t __attribute__((vector_size(kLanes * sizeof(float))));

template <typename V, typename T>
[[gnu::always_inline]] inline V load(const T* x) {
    V v;
    std::memcpy(&v, x, sizeof v);
    return v;
}
template <typename V, typename T>
[[gnu::always_inline]] inline void store(T* x, V v) {
    std::memcpy(x, &v, sizeof v);
}

// Lanes h * 8 + {0..7} of a packet's mask of 16 bits as a vector of all-ones and zeros, and
// back: one instruction each way (AVX-512 DQ), where a loop over the lanes was 2% of Figure 2's
// CPU.
[[gnu::always_inline]] inline Longs lanesOf(std::uint32_t bits, int h) {
    return (Longs)_mm512_movm_epi64(__mmask8(bits >> (h * kLanes)));
}
[[gnu::always_inline]] inline std::uint32_t bitsOf(Longs lanes, int h) {
    return std::uint32_t(_mm512_movepi64_mask((__m512i)lanes)) << (h * kLanes);
}

// base[index] in the lanes where `take` is all ones, 0 elsewhere (nothing loaded there).
[[gnu::always_inline]] inline Unsigneds gather(const std::uint32_t* base, Unsigneds index, Ints take) {
    return (Unsigneds)_mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int*>(base),
                                                  (__m256i)index, (__m256i)take, 4);
}
// base[index] in the lanes where `take` is all ones, 0 elsewhere.
[[gnu::always_inline]] inline Floats gather(const float* base, Ints index, Ints take) {
    return (Floats)_mm256_mask_i32gather_ps(_mm256_setzero_ps(), base, (__m256i)index, (__m256)take, 4);
}
// The two floats at base + index, base + index + 1 in the lanes where `take` is all ones (0
// elsewhere), as the low and high halves of 64 bits: a cell's corners come in such pairs along
// z, so a sample gathers 4 pairs, not 8 floats.
[[gnu::always_inline]] inline Longs gatherPairs(const float* base, Ints index, Ints take) {
    return (Longs)_mm512_mask_i32gather_epi64(
        _mm512_setzero_si512(), __mmask8(_mm256_movemask_ps((__m256)take)), (__m256i)index, base, 4);
}
// The low and high floats of each lane's pair.
[[gnu::always_inline]] inline Floats lowOf(Longs pair) { return (Floats) __builtin_convertvector(pair, Ints); }
[[gnu::always_inline]] inline Floats highOf(Longs pair) {
    return (Floats) __builtin_convertvector(pair >> 32, Ints);
}

/// The cells that hold 8 points, relative to the bricks' origin, and the points' fractions in
/// them, as BrickField::sample() finds them; inside: the lanes of `take` whose cell is in the
/// bricks. Unsigned, where lanes not taken or outside hold anything: their arithmetic wraps
/// instead of overflowing, and they are masked off.
struct Cells {
    Unsigneds cell[3];
    Floats f[3];
    Ints inside;
};
[[gnu::always_inline]] inline Cells cellsOf(const Doubles p[3], const BrickField::Copies& view, Ints take) {
    // The cell by rounding p - 0.5 with the 1.5 * 2^52 trick.
    constexpr double kRound = 6755399441055744.0;
    Cells c;
    c.inside = take;
    for (int a = 0; a < 3; ++a) {
        const Doubles r = (p[a] - 0.5) + kRound;
        c.cell[a] = (Unsigneds)__builtin_convertvector((Longs)r, Ints) - std::uint32_t(view.origin[a]);
        c.f[a] = __builtin_convertvector(p[a] - (r - kRound), Floats);
        c.inside &= c.cell[a] < (Unsigneds{} + std::uint32_t(view.bricks[a]) * BrickField::kBrick);
    }
    return c;
}
/// The index of each lane's brick among the slots (anything where it is not inside).
[[gnu::always_inline]] inline Unsigneds brickOf(const Cells& c, const BrickField::Copies& view) {
    return ((c.cell[2] >> 3) * std::uint32_t(view.bricks[1]) + (c.cell[1] >> 3)) * std::uint32_t(view.bricks[0]) +
           (c.cell[0] >> 3);
}
/// The lanes inside whose brick's slot says its copy is ready; the others are sample()'s.
[[gnu::always_inline]] inline Ints readyOf(const Cells& c, Unsigneds slot) {
    return c.inside & ((slot - 1u) < BrickField::kReady);
}
/// BrickField::trilinear at the cells' fractions in the lanes of `ready` (0 elsewhere), term by
/// term, its corners gathered from the copy of each lane's slot.
[[gnu::always_inline]] inline Floats trilinear(const BrickField::Copies& view, const Cells& c, Unsigneds slot,
                                               Ints ready) {
    constexpr int kStored = BrickField::kStored, sx = kStored * kStored, sy = kStored;
    const Ints first = (Ints)((slot & (Unsigneds)ready) * std::uint32_t(BrickField::kStoredSamples) +
                              ((c.cell[0] & 7) * kStored + (c.cell[1] & 7)) * kStored + (c.cell[2] & 7));
    const float* s = view.copies;
    const Longs c04 = gatherPairs(s, first, ready), c15 = gatherPairs(s + sx, first, ready),
                c26 = gatherPairs(s + sy, first, ready), c37 = gatherPairs(s + sx + sy, first, ready);
    const Floats c0 = lowOf(c04), c4 = highOf(c04), c1 = lowOf(c15), c5 = highOf(c15), c2 = lowOf(c26),
                 c6 = highOf(c26), c3 = lowOf(c37), c7 = highOf(c37);
    const Floats fx = c.f[0], fy = c.f[1], fz = c.f[2];
    const Floats gx = 1.0f - fx, gy = 1.0f - fy, gz = 1.0f - fz;
    const Floats w00 = gy * gz, w10 = fy * gz, w01 = gy * fz, w11 = fy * fz;
    return ((c0 * gx + c1 * fx) * w00 + (c2 * gx + c3 * fx) * w10) +
           ((c4 * gx + c5 * fx) * w01 + (c6 * gx + c7 * fx) * w11);
}

}  // namespace volt::lanes

VOLT_AVX512_END
