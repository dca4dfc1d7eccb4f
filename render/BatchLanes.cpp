// Batches of the composite's samples in AVX-512 lanes, 8 at a time (render/Lanes.h): the
// field's values at points along a ray (BrickField::samplesInLanes) and a transfer function's
// opacity and color at those values (TransferFunction::alphaAndColorsInLanes). Each lane does
// the scalar code's arithmetic, in the same order and with no fused multiply-adds
// (CMakeLists.txt), so the images are the same bytes on every path.

#include "render/BrickField.h"
#include "render/Lanes.h"
#include "render/TransferFunction.h"

#include <algorithm>
#include <cstdint>

namespace volt {

using namespace lanes;

VOLT_AVX512_BEGIN

namespace {

// The lanes of a batch from `first` on that are below count, as all ones.
[[gnu::always_inline]] inline Ints taken(int first, int count) {
    return (Ints{0, 1, 2, 3, 4, 5, 6, 7} + first) < count;
}

// Entries of a column (render/TransferFunction.h) at 8 indices: from registers where the column
// fits two of them, else gathered.
[[gnu::always_inline]] inline Doubles pick(const std::vector<double>& column, Longs index) {
    const double* c = column.data();
    if (column.size() <= 2 * kLanes)
        return (Doubles)_mm512_permutex2var_pd((__m512d)load<Doubles>(c), (__m512i)index,
                                               (__m512d)load<Doubles>(c + kLanes));
    return (Doubles)_mm512_mask_i64gather_pd(_mm512_setzero_pd(), 0xff, (__m512i)index, c, sizeof(double));
}

}  // namespace

void BrickField::samplesInLanes(const Copies& view, const openvdb::Vec3d& o, const openvdb::Vec3d& d,
                                const double* t, int count, float* values) const {
    for (int first = 0; first < count; first += kLanes) {
        const Doubles at = lanes::load<Doubles>(t + first);
        Doubles p[3];
        for (int a = 0; a < 3; ++a) p[a] = o[a] + d[a] * at;
        const Cells c = cellsOf(p, view, taken(first, count));
        const Unsigneds slot = gather(view.slots, brickOf(c, view), c.inside);
        const Ints ready = readyOf(c, slot);
        lanes::store(values + first, lanes::trilinear(view, c, slot, ready));
        // The few points whose brick is not built yet, or that lie past the bricks: alone.
        const int n = std::min(kLanes, count - first);
        for (int l = 0; l < n; ++l)
            if (!ready[l]) values[first + l] = sample(openvdb::Vec3d(p[0][l], p[1][l], p[2][l]));
    }
}

void TransferFunction::alphaAndColorsInLanes(const float* values, int count, float* alpha,
                                             double (&color)[3][kBatch]) const {
    // As locate(): the segment [i, i + 1] that holds the value, and the weight w of its upper end
    // (0 at or below the first point, 1 at or above the last).
    const std::int64_t n = static_cast<std::int64_t>(points_.size());
    const double front = points_.front().value, back = points_.back().value;
    for (int first = 0; first < count; first += kLanes) {
        const Doubles v = __builtin_convertvector(lanes::load<Floats>(values + first), Doubles);
        const Longs below = v <= front, above = v >= back;
        Longs i = Longs{};
        for (std::int64_t k = 1; k + 1 < n; ++k) i -= v > points_[k].value;  // a true lane is -1
        i = below ? Longs{} : above ? Longs{} + (n - 2) : i;
        const Doubles lo = pick(columns_[0], i), hi = pick(columns_[0], i + 1);
        const Doubles w = below ? Doubles{} : above ? Doubles{} + 1.0 : (v - lo) / (hi - lo);
        const Doubles u = 1.0 - w;
        for (int c = 0; c < 3; ++c)
            lanes::store(color[c] + first, pick(columns_[c + 1], i) * u + pick(columns_[c + 1], i + 1) * w);
        const Doubles a = pick(columns_[4], i) * u + pick(columns_[4], i + 1) * w;
        lanes::store(alpha + first, __builtin_convertvector(a, Floats));
    }
}

VOLT_AVX512_END

}  // namespace volt
