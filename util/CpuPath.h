#pragma once
// Which vector unit Volt's kernels use, chosen once at run time: one binary runs the widest path
// this CPU has (AVX-512, AVX2, SSE4) or the baseline x86-64 one (SSE2), and VOLT_CPU forces a
// narrower one (VOLT_CPU=baseline|sse4|avx2|avx512) to compare them or to rule one out.
// `volt --version` names the path in use.
//
//   volt::CpuPath path = volt::cpuPath();             // throws on a VOLT_CPU this CPU cannot run
//   auto f = volt::forCpu<Fn>({baseline, sse4, avx2, avx512});
//
// A kernel is one always_inline body and four wrappers with the target attribute of their path
// (render/StepOpacity.cpp): the compiler inlines the body, and the inline functions it calls,
// into each wrapper with that path's instructions. A kernel that calls a path's intrinsics is
// compiled whole for it, between VOLT_AVX512_BEGIN and VOLT_AVX512_END
// (render/IsosurfaceLanes.cpp, render/BatchLanes.cpp, render/CompositeLanes.cpp and
// render/ExtremeLanes.cpp, through render/Lanes.h: AVX-512 only, where lanesPay()), since an
// intrinsic inlines only into code built for its instructions.

#include <array>

namespace volt {

enum class CpuPath { Baseline, Sse4, Avx2, Avx512 };

/// The path in use: VOLT_CPU's where it is set, else the widest this CPU runs. Throws
/// std::runtime_error "VOLT_CPU=...: ..." for a name not among the four, or for a path this CPU
/// lacks.
CpuPath cpuPath();
/// "baseline", "sse4", "avx2" or "avx512".
const char* cpuPathName(CpuPath path);
/// The widest path this CPU runs, whatever VOLT_CPU says.
CpuPath widestCpuPath();
/// Whether the kernels that work in vector lanes (the isosurface's packets, the composite's
/// batches and packets, the maximum's and minimum's packets) pay on the path in use: AVX-512's only, with its masks and gathers. On
/// the narrower paths the lanes took Figure 2 from 0.456 s to 0.65-0.68 s, AVX2's gathers
/// included (docs/performance.md).
bool lanesPay();

/// The variant of a kernel for the path in use, from its variants in the order of CpuPath.
template <typename F>
F forCpu(const std::array<F, 4>& variants) {
    return variants[static_cast<int>(cpuPath())];
}

}  // namespace volt

// The target attributes of the paths, for a kernel's wrappers. x86-64-v2 is SSE4.2 with POPCNT;
// v3 adds AVX2, FMA, BMI; v4 adds AVX-512 F, BW, CD, DQ and VL.
#define VOLT_TARGET_SSE4 [[gnu::target("arch=x86-64-v2")]]
#define VOLT_TARGET_AVX2 [[gnu::target("arch=x86-64-v3")]]
#define VOLT_TARGET_AVX512 [[gnu::target("arch=x86-64-v4")]]

// Everything between these two is compiled for AVX-512 (x86-64-v4): GCC's target pragma, or
// clang's attribute on every function, which `make fuzz` builds with.
#if defined(__clang__)
#define VOLT_AVX512_BEGIN \
    _Pragma("clang attribute push(__attribute__((target(\"arch=x86-64-v4\"))), apply_to = function)")
#define VOLT_AVX512_END _Pragma("clang attribute pop")
#else
#define VOLT_AVX512_BEGIN _Pragma("GCC push_options") _Pragma("GCC target(\"arch=x86-64-v4\")")
#define VOLT_AVX512_END _Pragma("GCC pop_options")
#endif
