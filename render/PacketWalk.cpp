#include "render/PacketWalk.h"

#include "util/CpuPath.h"

#include <cstring>

namespace volt {

namespace {

// Always inlined, no call between paths sees a vector argument (GCC warns that a 128-byte vector
// argument's ABI depends on AVX-512).
#pragma GCC diagnostic ignored "-Wpsabi"

// The packet's lanes as GCC vector extensions, which each path's wrapper compiles to its own
// registers (8 SSE registers a lane array, 4 AVX2, 2 AVX-512); without contracting a * b + c
// into one rounding (CMakeLists.txt: -ffp-contract=off), every path computes the same bits.
using Doubles = double __attribute__((vector_size(kPacket * sizeof(double))));

[[gnu::always_inline]] inline Doubles load(const double* x) {
    Doubles v;
    std::memcpy(&v, x, sizeof v);
    return v;
}

[[gnu::always_inline]] inline void body(const PacketLanes& lanes, double m, double extents[4]) {
    constexpr double kInfinity = __builtin_inf();
    const Doubles sLo = load(lanes.sLo), sHi = load(lanes.sHi);
    Doubles sa = sLo, sb = sHi;
    sa = sa < m ? Doubles{} + m : sa;
    sb = sb > m + 1.0 ? Doubles{} + (m + 1.0) : sb;
    const auto crosses = sa <= sb;
    const double* a[2] = {lanes.ai, lanes.aj};
    const double* b[2] = {lanes.bi, lanes.bj};
    for (int axis = 0; axis < 2; ++axis) {
        const Doubles at = load(a[axis]), bt = load(b[axis]);
        const Doubles x0 = at + bt * sa, x1 = at + bt * sb;
        Doubles lo = x0 < x1 ? x0 : x1, hi = x0 < x1 ? x1 : x0;
        lo = crosses ? lo : Doubles{} + kInfinity;
        hi = crosses ? hi : Doubles{} - kInfinity;
        double l = lo[0], h = hi[0];
        for (int r = 1; r < kPacket; ++r) l = lo[r] < l ? lo[r] : l, h = hi[r] > h ? hi[r] : h;
        extents[2 * axis] = l, extents[2 * axis + 1] = h;
    }
}

void baseline(const PacketLanes& lanes, double m, double extents[4]) { body(lanes, m, extents); }
VOLT_TARGET_SSE4 void sse4(const PacketLanes& lanes, double m, double extents[4]) { body(lanes, m, extents); }
VOLT_TARGET_AVX2 void avx2(const PacketLanes& lanes, double m, double extents[4]) { body(lanes, m, extents); }
VOLT_TARGET_AVX512 void avx512(const PacketLanes& lanes, double m, double extents[4]) {
    body(lanes, m, extents);
}

}  // namespace

void slabFootprint(const PacketLanes& lanes, double m, double extents[4]) {
    using Kernel = void (*)(const PacketLanes&, double, double*);
    static const Kernel kernel = forCpu<Kernel>({baseline, sse4, avx2, avx512});
    kernel(lanes, m, extents);
}

}  // namespace volt
