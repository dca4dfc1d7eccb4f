// LazyArray's memory, read from the kernel's own account of the mapping (/proc/self/smaps):
// written anywhere, only the small pages written are committed; written from the front, whole
// 2 MiB stretches become huge pages where the kernel has them, and every element keeps its value.
#include "util/LazyArray.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace volt {
namespace {

// The kilobytes of `field` (say "Rss:") that smaps gives the mapping holding address p.
long smapsKilobytes(const void* p, const std::string& field) {
    std::ifstream smaps("/proc/self/smaps");
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    bool inside = false;
    for (std::string line; std::getline(smaps, line);) {
        std::uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream range(line);
        if (range >> std::hex >> lo >> dash >> hi && dash == '-' && line.find(':') > line.find(' ')) {
            inside = lo <= at && at < hi;
            continue;
        }
        if (inside && line.rfind(field, 0) == 0) return std::stol(line.substr(field.size()));
    }
    return -1;
}

bool hugePagesOnAdvice() {
    std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string modes;
    std::getline(f, modes);
    return modes.find("[always]") != std::string::npos || modes.find("[madvise]") != std::string::npos;
}

TEST(LazyArray, WrittenAnywhereCommitsOnlyThePagesWritten) {
    const std::size_t n = std::size_t(64) << 20;  // 256 MiB of floats reserved
    LazyArray<float> a(n);
    ASSERT_EQ(smapsKilobytes(&a[0], "Rss:"), 0);
    for (const std::size_t i : {std::size_t(0), n / 3, n - 1}) a[i] = float(i);
    EXPECT_EQ(a[n / 3], float(n / 3));
    const long rss = smapsKilobytes(&a[0], "Rss:");
    EXPECT_GE(rss, 12);
    EXPECT_LE(rss, 3 * 4);  // three small pages, though the mapping is 256 MiB
}

TEST(LazyArray, WrittenFromTheFrontKeepsEveryValueOnHugePages) {
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    const std::size_t n = 5 * kHuge / sizeof(std::uint32_t) + 3;  // 10 MiB and 12 bytes
    LazyArray<std::uint32_t> a(n, LazyFill::FromFront);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(&a[0]) % kHuge, 0u);  // every whole 2 MiB can be one page
    for (std::size_t i = 0; i < n; ++i) a[i] = std::uint32_t(i * 2654435761u);
    std::uint64_t wrong = 0;
    for (std::size_t i = 0; i < n; ++i) wrong += a[i] != std::uint32_t(i * 2654435761u);
    EXPECT_EQ(wrong, 0u);
    const long rss = smapsKilobytes(&a[0], "Rss:");
    EXPECT_GE(rss, long(n * sizeof(std::uint32_t) / 1024));
    EXPECT_LE(rss, long(n * sizeof(std::uint32_t) / 1024) + 4);  // the mapping is the array, no more
    if (!hugePagesOnAdvice()) GTEST_SKIP() << "transparent huge pages are off on this machine";
    EXPECT_GE(smapsKilobytes(&a[0], "AnonHugePages:"), 2048);
}

}  // namespace
}  // namespace volt
