#include "util/CpuPath.h"

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace volt {

namespace {

constexpr const char* kNames[] = {"baseline", "sse4", "avx2", "avx512"};

CpuPath choose() {
    const CpuPath widest = widestCpuPath();
    const char* wanted = std::getenv("VOLT_CPU");
    if (!wanted || !*wanted) return widest;
    for (int i = 0; i < 4; ++i) {
        if (std::strcmp(wanted, kNames[i]) != 0) continue;
        if (i > static_cast<int>(widest))
            throw std::runtime_error(std::string("VOLT_CPU=") + wanted + ": this CPU cannot run that path (its widest is " +
                                     kNames[static_cast<int>(widest)] + ")");
        return static_cast<CpuPath>(i);
    }
    throw std::runtime_error(std::string("VOLT_CPU=") + wanted + ": not a path (baseline, sse4, avx2 or avx512)");
}

}  // namespace

CpuPath widestCpuPath() {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512cd"))
        return CpuPath::Avx512;
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2"))
        return CpuPath::Avx2;
    if (__builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("popcnt")) return CpuPath::Sse4;
    return CpuPath::Baseline;
}

CpuPath cpuPath() {
    static const CpuPath path = choose();  // a throw leaves it unset: the next call throws again
    return path;
}

bool lanesPay() {
    static const bool pays = cpuPath() == CpuPath::Avx512;
    return pays;
}

const char* cpuPathName(CpuPath path) { return kNames[static_cast<int>(path)]; }

}  // namespace volt
