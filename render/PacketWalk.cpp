#include "render/PacketWalk.h"

#include "util/CpuPath.h"

#include <cstring>

namespace volt {

namespace {

// Always inlined, no call between paths sees a vector argument (GCC warns that a 128-byte vector
// argument's ABI depends on AVX-512).
#pragma GCC diagnostic ignored "-Wpsabi"

// The packet's lanes as GCC vector extensions of 8 doubles, two for the 16 rays, which each
// path's wrapper compiles to its own registers (4 SSE registers a vector, 2 AVX2, 1 AVX-512;
// wider vectors GCC splits clumsily). Without contracting a * b + c into one rounding
// (CMakeLists.txt: -ffp-contract=off), every path computes the same bits.
constexpr int kLanes = 8;
static_assert(kPacket == 2 * kLanes, "two vectors a packet");
using Doubles = double __attribute__((vector_size(kLanes * sizeof(double))));
using Doubles4 = double __attribute__((vector_size(4 * sizeof(double))));
using Doubles2 = double __attribute__((vector_size(2 * sizeof(double))));

[[gnu::always_inline]] inline Doubles load(const double* x) {
    Doubles v;
    std::memcpy(&v, x, sizeof v);
    return v;
}

[[gnu::always_inline]] inline Doubles lesser(Doubles a, Doubles b) { return a < b ? a : b; }

// The least lane, by halves: 8 -> 4 -> 2 -> 1.
[[gnu::always_inline]] inline double least(Doubles v) {
    const Doubles4 c = __builtin_shufflevector(v, v, 0, 1, 2, 3), d = __builtin_shufflevector(v, v, 4, 5, 6, 7);
    const Doubles4 m4 = c < d ? c : d;
    const Doubles2 e = __builtin_shufflevector(m4, m4, 0, 1), f = __builtin_shufflevector(m4, m4, 2, 3);
    const Doubles2 m2 = e < f ? e : f;
    return m2[0] < m2[1] ? m2[0] : m2[1];
}

[[gnu::always_inline]] inline void body(const PacketLanes& lanes, double s0, double s1, double extents[4]) {
    constexpr double kInfinity = __builtin_inf();
    const Doubles infinity = Doubles{} + kInfinity;
    // Each half of the packet: where its rays enter and leave the slab, clipped to their parts.
    Doubles sa[2], sb[2];
    for (int h = 0; h < 2; ++h) {
        sa[h] = load(lanes.sLo + h * kLanes), sb[h] = load(lanes.sHi + h * kLanes);
        sa[h] = sa[h] < s0 ? Doubles{} + s0 : sa[h];
        sb[h] = sb[h] > s1 ? Doubles{} + s1 : sb[h];
    }
    const double* a[2] = {lanes.ai, lanes.aj};
    const double* b[2] = {lanes.bi, lanes.bj};
    for (int axis = 0; axis < 2; ++axis) {
        Doubles lo = infinity, hi = infinity;  // hi: the least of the negated
        for (int h = 0; h < 2; ++h) {
            const Doubles at = load(a[axis] + h * kLanes), bt = load(b[axis] + h * kLanes);
            const Doubles x0 = at + bt * sa[h], x1 = at + bt * sb[h];
            const auto crosses = sa[h] <= sb[h];
            lo = lesser(lo, crosses ? lesser(x0, x1) : infinity);
            hi = lesser(hi, crosses ? lesser(-x0, -x1) : infinity);
        }
        extents[2 * axis] = least(lo), extents[2 * axis + 1] = -least(hi);
    }
}

void baseline(const PacketLanes& lanes, double s0, double s1, double extents[4]) { body(lanes, s0, s1, extents); }
VOLT_TARGET_SSE4 void sse4(const PacketLanes& lanes, double s0, double s1, double extents[4]) { body(lanes, s0, s1, extents); }
VOLT_TARGET_AVX2 void avx2(const PacketLanes& lanes, double s0, double s1, double extents[4]) { body(lanes, s0, s1, extents); }
VOLT_TARGET_AVX512 void avx512(const PacketLanes& lanes, double s0, double s1, double extents[4]) {
    body(lanes, s0, s1, extents);
}

}  // namespace

void slabFootprint(const PacketLanes& lanes, double s0, double s1, double extents[4]) {
    using Kernel = void (*)(const PacketLanes&, double, double, double*);
    static const Kernel kernel = forCpu<Kernel>({baseline, sse4, avx2, avx512});
    kernel(lanes, s0, s1, extents);
}

}  // namespace volt
