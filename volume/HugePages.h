#pragma once
// An allocator for large arrays written once and then read (images, the renderer's brick copies
// of volumes). Blocks of 2 MiB or more are aligned to 2 MiB and advised to use transparent huge
// pages, so that touching them first costs a page fault per 2 MiB instead of one per 4 KiB:
// on a virtual machine, where a fault costs microseconds, that was a tenth of a 512^2 render.
// Smaller blocks come from the heap as usual.
//
//   std::vector<float, HugePageAllocator<float>> pixels(width * height * 3);

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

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
            if (void* p = std::malloc(bytes)) return static_cast<T*>(p);
            throw std::bad_alloc();
        }
        const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
        void* p = std::aligned_alloc(kHugePage, rounded);
        if (!p) throw std::bad_alloc();
        madvise(p, rounded, MADV_HUGEPAGE);  // advice only: without it the pages are merely small
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t) noexcept { std::free(p); }

    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
};

}  // namespace volt
