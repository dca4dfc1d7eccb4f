// The kernel of render/IsosurfaceLanes.cpp, included there once for each CPU path inside that
// path's namespace and `#pragma GCC target` (so that the gathers' intrinsics, and every function
// that inlines them, are compiled for that path), with kGatherBits: the width of the gathers
// the path has (0: none, 256: AVX2, 512: AVX-512). Defines step(), one step of every marching lane.

constexpr int kLanes = 8;  // a vector of doubles; a packet is two
static_assert(kPacket == 2 * kLanes);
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

// Lanes h * 8 + {0..7} of a mask as a vector of all-ones and zeros, and back.
[[gnu::always_inline]] inline Longs lanesOf(std::uint32_t bits, int h) {
    const Longs one = Longs{} + 1, shift = Longs{0, 1, 2, 3, 4, 5, 6, 7} + h * kLanes;
    return -((Longs{} + std::int64_t(bits)) >> shift & one);
}
[[gnu::always_inline]] inline std::uint32_t bitsOf(Longs lanes, int h) {
    const Longs shift = Longs{0, 1, 2, 3, 4, 5, 6, 7} + h * kLanes;
    const Longs bits = (lanes & 1) << shift;
    std::int64_t sum = 0;
    for (int l = 0; l < kLanes; ++l) sum |= bits[l];
    return static_cast<std::uint32_t>(sum);
}

// base[index] in the lanes where `take` is all ones, 0 elsewhere (nothing loaded there): one
// gather instruction where the path has them.
[[gnu::always_inline]] inline Unsigneds gather(const std::uint32_t* base, Ints index, Ints take) {
    if constexpr (kGatherBits > 0) {
        return (Unsigneds)_mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int*>(base),
                                                      (__m256i)index, (__m256i)take, 4);
    } else {
        Unsigneds r{};
        for (int l = 0; l < kLanes; ++l) r[l] = take[l] ? base[index[l]] : 0u;
        return r;
    }
}
// The two floats at base + index, base + index + 1 in the lanes where `take` is all ones (0
// elsewhere), as the low and high halves of 64 bits: a cell's corners come in such pairs along
// z, so a sample gathers 4 pairs, not 8 floats.
[[gnu::always_inline]] inline Longs gatherPairs(const float* base, Ints index, Ints take) {
    if constexpr (kGatherBits == 512) {
        return (Longs)_mm512_mask_i32gather_epi64(_mm512_setzero_si512(), __mmask8(_mm256_movemask_ps((__m256)take)),
                                                  (__m256i)index, base, 4);
    } else if constexpr (kGatherBits == 256) {
        using Index4 = std::int32_t __attribute__((vector_size(16)));
        using Longs4 = std::int64_t __attribute__((vector_size(32)));
        const Longs wide = __builtin_convertvector(take, Longs);
        const Index4 lo = __builtin_shufflevector(index, index, 0, 1, 2, 3),
                     hi = __builtin_shufflevector(index, index, 4, 5, 6, 7);
        const Longs4 takeLo = __builtin_shufflevector(wide, wide, 0, 1, 2, 3),
                     takeHi = __builtin_shufflevector(wide, wide, 4, 5, 6, 7);
        const auto* at = reinterpret_cast<const long long*>(base);
        const Longs4 a = (Longs4)_mm256_mask_i32gather_epi64(_mm256_setzero_si256(), at, (__m128i)lo, (__m256i)takeLo, 4);
        const Longs4 b = (Longs4)_mm256_mask_i32gather_epi64(_mm256_setzero_si256(), at, (__m128i)hi, (__m256i)takeHi, 4);
        return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7);
    } else {
        Longs r{};
        for (int l = 0; l < kLanes; ++l)
            if (take[l]) std::memcpy(&r[l], base + index[l], sizeof r[l]);
        return r;
    }
}
// The low and high floats of each lane's pair.
[[gnu::always_inline]] inline Floats lowOf(Longs pair) { return (Floats)__builtin_convertvector(pair, Ints); }
[[gnu::always_inline]] inline Floats highOf(Longs pair) {
    return (Floats)__builtin_convertvector(pair >> 32, Ints);
}

struct LaneSample {
    Doubles tb, fb, p[3];
    Longs unresolved;  ///< lanes marching whose sample is sample()'s to take
};

// Where each marching lane samples next - its macrocell's entry, or a stride on (bisection's) -
// and the field there, less the isovalue, where the copies hold it.
[[gnu::always_inline]] inline LaneSample sampleLanes(Lanes& lanes, const BrickField::Copies& view,
                                                     int h, Longs entry, Longs marching, double iso) {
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
    // As BrickField::sample(): the cell by rounding p - 0.5 with the 1.5 * 2^52 trick.
    constexpr double kRound = 6755399441055744.0;
    Ints cell[3];
    Floats f[3];
    Ints inside = __builtin_convertvector(marching, Ints);
    for (int a = 0; a < 3; ++a) {
        s.p[a] = load<Doubles>(lanes.o[a] + at) + load<Doubles>(lanes.d[a] + at) * s.tb;
        const Doubles r = (s.p[a] - 0.5) + kRound;
        cell[a] = __builtin_convertvector((Longs)r, Ints) - view.origin[a];
        f[a] = __builtin_convertvector(s.p[a] - (r - kRound), Floats);
        inside &= (Unsigneds)cell[a] < (Unsigneds{} + std::uint32_t(view.bricks[a] * BrickField::kBrick));
    }
    // The lane's last brick's slot where it samples the same brick again (most steps), else
    // the brick's slot now.
    const Ints brick = ((cell[2] >> 3) * view.bricks[1] + (cell[1] >> 3)) * view.bricks[0] + (cell[0] >> 3);
    const Ints lastBrick = load<Ints>(lanes.brick + at), same = inside & (brick == lastBrick);
    Unsigneds slot = load<Unsigneds>(lanes.slot + at);
    const Ints wanted = inside & ~same;
    bool any = false;
    for (int l = 0; l < kLanes; ++l) any |= wanted[l] != 0;
    if (any) slot = same ? slot : gather(view.slots, brick, wanted);
    const Ints ready = inside & ((slot - 1u) < BrickField::kReady);
    store(lanes.brick + at, ready ? brick : Ints{} - 1);
    store(lanes.slot + at, slot);
    constexpr int kStored = BrickField::kStored, sx = kStored * kStored, sy = kStored;
    const Ints first = (Ints)slot * int(BrickField::kStoredSamples) +
                       ((cell[0] & 7) * kStored + (cell[1] & 7)) * kStored + (cell[2] & 7);
    const float* c = view.copies;
    const Longs c04 = gatherPairs(c, first, ready), c15 = gatherPairs(c + sx, first, ready),
                c26 = gatherPairs(c + sy, first, ready), c37 = gatherPairs(c + sx + sy, first, ready);
    const Floats c0 = lowOf(c04), c4 = highOf(c04), c1 = lowOf(c15), c5 = highOf(c15), c2 = lowOf(c26),
                 c6 = highOf(c26), c3 = lowOf(c37), c7 = highOf(c37);
    // BrickField::trilinear, term by term.
    const Floats gx = 1.0f - f[0], gy = 1.0f - f[1], gz = 1.0f - f[2];
    const Floats w00 = gy * gz, w10 = f[1] * gz, w01 = gy * f[2], w11 = f[1] * f[2];
    const Floats value = ((c0 * gx + c1 * f[0]) * w00 + (c2 * gx + c3 * f[0]) * w10) +
                         ((c4 * gx + c5 * f[0]) * w01 + (c6 * gx + c7 * f[0]) * w11);
    s.fb = __builtin_convertvector(value, Doubles) - iso;
    s.unresolved = marching & ~__builtin_convertvector(ready, Longs);
    return s;
}

Steps step(Lanes& lanes, const BrickField& field, std::uint32_t entryBits, std::uint32_t marchBits, double iso) {
    const BrickField::Copies view = field.copies();
    LaneSample s[2];
    std::uint32_t unresolved = 0;
    for (int h = 0; h < 2; ++h) {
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
        const int at = h * kLanes;
        const Longs entry = lanesOf(entryBits, h), marching = lanesOf(marchBits, h), striding = marching & ~entry;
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
