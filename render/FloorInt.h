#pragma once
// Rounding down to an int without the libm call, or the long SSE2 emulation of floor(), that
// std::floor costs on x86-64's baseline: the walks and trilinear sampling round down several
// times at every step.

namespace volt {

/// The largest integer <= x, for |x| < 2^31.
inline int floorInt(double x) {
    const int i = static_cast<int>(x);  // toward zero
    return i - (x < static_cast<double>(i));
}

}  // namespace volt
