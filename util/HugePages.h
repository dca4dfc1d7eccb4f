#pragma once
// An allocator for large arrays written once and then read (images, the renderer's brick copies
// of volumes). Blocks of 2 MiB or more are fresh pages, aligned to 2 MiB and advised to use
// transparent huge pages, so that touching them first costs a page fault per 2 MiB instead of one
// per 4 KiB: on a virtual machine, where a fault costs microseconds, that was a tenth of a 512^2
// render. Smaller blocks come from the heap as usual.
//
// Every block comes back zeroed (the kernel zeroes fresh pages as they are first touched), and
// elements are default-initialized: a vector of n floats costs no pass of its own, its pages are
// first touched by whatever writes them (the render's threads, in parallel), and it reads 0 where
// nothing was written. A vector that shrinks and grows again within its capacity keeps what its
// elements held.
//
//   std::vector<float, HugePageAllocator<float>> pixels(width * height * 3);   // all 0
//
// heapOnHugePages() does the same for the main thread's malloc heap, where OpenVDB puts the nodes
// of a grid it reads: call it once at the start of a program. threadHeapOnHugePages() does it for
// the calling thread's own heap, on a thread that builds a large structure of small blocks.

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace volt {

template <typename T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr std::size_t kHugePage = std::size_t(2) << 20;

    HugePageAllocator() = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) {
            // (An over-aligned T, such as a cache line, gets its alignment.)
            constexpr std::size_t align = std::max(alignof(T), alignof(std::max_align_t));
            const std::size_t rounded = (bytes + align - 1) / align * align;
            if (void* p = std::aligned_alloc(align, rounded)) return static_cast<T*>(std::memset(p, 0, rounded));
            throw std::bad_alloc();
        }
        // Mapped with a huge page to spare, then trimmed to start on a 2 MiB boundary.
        const std::size_t rounded = mapped(bytes);
        void* p = ::mmap(nullptr, rounded + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        auto* at = static_cast<char*>(p);
        const std::size_t head = (kHugePage - reinterpret_cast<std::uintptr_t>(at) % kHugePage) % kHugePage;
        if (head) ::munmap(at, head);
        ::munmap(at + head + rounded, kHugePage - head);  // head < kHugePage: the tail is never empty
        at += head;
        ::madvise(at, rounded, MADV_HUGEPAGE);  // advice only: without it the pages are merely small
        return reinterpret_cast<T*>(at);
    }
    void deallocate(T* p, std::size_t n) noexcept {
        if (n * sizeof(T) < kHugePage)
            std::free(p);
        else
            ::munmap(p, mapped(n * sizeof(T)));
    }
    /// Default-initialized: the block's zeros stand (a vector(n) writes nothing).
    template <typename U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }

    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const noexcept {
        return true;
    }

private:
    static std::size_t mapped(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }
};

// The heap grows by 64 MiB at a time, and that first 64 MiB is advised onto huge pages: reading
// a grid of 3000 leaves went from 50 to 15-25 ms. Memory is committed only as it is touched.
inline void heapOnHugePages() {
    constexpr std::size_t kStep = std::size_t(64) << 20;
    constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;
    mallopt(M_TOP_PAD, static_cast<int>(kStep));
    void* probe = std::malloc(120 << 10);  // below the mmap threshold, above the free top: grows
    if (!probe) return;
    const auto lo = (reinterpret_cast<std::uintptr_t>(probe) + kHugePage - 1) & ~(kHugePage - 1);
    const auto hi = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHugePage - 1);
    std::free(probe);
    if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
}

// glibc gives each thread's arena heaps of 64 MiB aligned to 64 MiB (free() finds a block's heap
// by masking its address), and the arena's first heap is advised onto huge pages: the topology of
// a 2048^3 level set that OpenVDB builds on a thread of its own (56 MB of nodes) went from 11,000
// page faults to none, and a first pixel from 0.28 to 0.18 s. The heap's first 2 MiB already has
// small pages (glibc wrote the arena's header there), and a huge page cannot fault in beside
// them, so those are collapsed into one: a small grid's topology fits in them, and took 500 faults
// a grid (Figure 2's three parts at 2x2: 80 -> 67 ms). Where the calling thread's blocks come
// from the main heap (below the break), nothing is done.
inline void threadHeapOnHugePages() {
    constexpr std::uintptr_t kHeap = std::uintptr_t(64) << 20;
    constexpr int kCollapse = 25;  // MADV_COLLAPSE (Linux 6.1), which Debian 12's glibc headers lack
    void* probe = std::malloc(64);
    if (!probe) return;
    const auto at = reinterpret_cast<std::uintptr_t>(probe);
    std::free(probe);
    if (at < reinterpret_cast<std::uintptr_t>(sbrk(0))) return;
    void* heap = reinterpret_cast<void*>(at & ~(kHeap - 1));
    madvise(heap, kHeap, MADV_HUGEPAGE);
    madvise(heap, std::size_t(2) << 20, kCollapse);  // advice only: an older kernel refuses it
}

}  // namespace volt
