#include "render/StepOpacity.h"

#include "util/CpuPath.h"

#include <cstdint>
#include <cstring>

namespace volt {

namespace {

// The helpers pass whole batches by value; always inlined, no call between paths sees them (GCC
// warns that a 64-byte vector argument's ABI depends on AVX-512).
#pragma GCC diagnostic ignored "-Wpsabi"

// Without contracting a * b + c into one rounding where the path has FMA, every path computes the
// same bits (CMakeLists.txt compiles this file with -ffp-contract=off), so images do not depend
// on the CPU.

// One batch in lanes: GCC's vector extensions, which each path's wrapper compiles to its own
// registers (4 SSE registers a batch, 2 AVX2, 1 AVX-512), the same arithmetic on every path. A
// cast between two such types of one size keeps the bits.
using Floats = float __attribute__((vector_size(kOpacityBatch * sizeof(float))));
using Ints = std::int32_t __attribute__((vector_size(kOpacityBatch * sizeof(float))));

[[gnu::always_inline]] inline Floats splat(float x) { return Floats{} + x; }

// log2 of x in (0, 1]: x = m 2^e with m in [sqrt(1/2), sqrt(2)), and log2(m) from the series of
// atanh in s = (m - 1) / (m + 1), |s| < 0.172, to s^9.
[[gnu::always_inline]] inline Floats log2Of(Floats x) {
    const Ints shifted = (Ints)x - 0x3f3504f3;  // 0x3f3504f3: sqrt(1/2)
    const Floats e = __builtin_convertvector(shifted >> 23, Floats);
    const Ints mBits = (shifted & 0x007fffff) + 0x3f3504f3;
    const Floats m = (Floats)mBits;
    const Floats s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
    const Floats series =
        2.0f + s2 * (2.0f / 3.0f + s2 * (2.0f / 5.0f + s2 * (2.0f / 7.0f + s2 * (2.0f / 9.0f))));
    return e + s * series * 1.44269504f;  // log(m) / log(2)
}

// 2^y for y in [-126, 0]: 2^n by the exponent's bits, 2^f for f in [-1/2, 1/2] by its Taylor
// polynomial to f^6.
[[gnu::always_inline]] inline Floats exp2Of(Floats y) {
    constexpr float kRound = 12582912.0f;  // 1.5 * 2^23: adding it rounds to a whole number
    const Floats n = (y + kRound) - kRound, f = (y - n) * 0.693147181f;  // f in natural units
    const Floats p =
        1.0f + f * (1.0f + f * (0.5f + f * (1.0f / 6 + f * (1.0f / 24 + f * (1.0f / 120 + f * (1.0f / 720))))));
    const Ints scaleBits = (__builtin_convertvector(n, Ints) + 127) << 23;
    return p * (Floats)scaleBits;
}

[[gnu::always_inline]] inline void body(const float* alpha, const float* voxels, float* opacity) {
    Floats a, v;
    std::memcpy(&a, alpha, sizeof a);
    std::memcpy(&v, voxels, sizeof v);
    // alpha <= 0 keeps all (log2 1 = 0); alpha >= 1 none, and x is kept off 0 for the log.
    constexpr float kLeast = 1.17549435e-38f;  // the least normal float
    Floats x = 1.0f - a;
    x = x < kLeast ? splat(kLeast) : x;
    x = x > 1.0f ? splat(1.0f) : x;
    Floats y = v * log2Of(x);
    y = y < -126.0f ? splat(-126.0f) : y;
    const Floats kept = a < 1.0f ? exp2Of(y) : splat(0.0f);
    const Floats result = 1.0f - kept;
    std::memcpy(opacity, &result, sizeof result);
}

void baseline(const float* alpha, const float* voxels, float* opacity) { body(alpha, voxels, opacity); }
VOLT_TARGET_SSE4 void sse4(const float* alpha, const float* voxels, float* opacity) { body(alpha, voxels, opacity); }
VOLT_TARGET_AVX2 void avx2(const float* alpha, const float* voxels, float* opacity) { body(alpha, voxels, opacity); }
VOLT_TARGET_AVX512 void avx512(const float* alpha, const float* voxels, float* opacity) {
    body(alpha, voxels, opacity);
}

}  // namespace

void stepOpacities(CpuPath path, const float* alpha, const float* voxels, float* opacity) {
    using Kernel = void (*)(const float*, const float*, float*);
    constexpr Kernel kKernels[] = {baseline, sse4, avx2, avx512};
    kKernels[static_cast<int>(path)](alpha, voxels, opacity);
}

}  // namespace volt
