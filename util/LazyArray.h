#pragma once
// An array of plain values whose elements start indeterminate and whose memory is committed as
// it is first written: an array filled as the work reaches it costs what has been reached.
// Written anywhere (LazyFill::Anywhere), it is committed a small page at a time: huge pages
// would commit 2 MiB for the first value written in each (indexed by brick, the renderer's
// slots took a 16x16 image of a 512^3 level set from 48 to 129 MB when rays wrote them). Written
// from the front, in order (LazyFill::FromFront: a counter hands out the elements), each 2 MiB
// is filled before the next, and the array is advised onto huge pages: on a virtual machine,
// where a fault costs microseconds, a fault per 4 KiB cost more than filling them. Written over
// most of its extent in no order (LazyFill::Widely: the slots of every brick of a region that
// holds leaves, numbered before any ray), it is advised onto huge pages too: at 2048^3 a level
// set's slots took 8,000 faults on small pages and 14 MB more on huge ones.
//
//   volt::LazyArray<float> copies(n, volt::LazyFill::FromFront);   // n floats reserved, none committed
//   copies[i] = 1.0f;                   // commits the page that holds copies[i]

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <utility>

namespace volt {

enum class LazyFill { Anywhere, FromFront, Widely };

template <typename T>
class LazyArray {
    static_assert(std::is_trivially_default_constructible_v<T> && std::is_trivially_destructible_v<T>);

public:
    LazyArray() = default;
    explicit LazyArray(std::size_t n, LazyFill fill = LazyFill::Anywhere) : size_(n) {
        if (n == 0) return;
        constexpr std::size_t kHuge = std::size_t(2) << 20;
        const std::size_t bytes = n * sizeof(T),
                          extra = fill != LazyFill::Anywhere && bytes >= kHuge ? kHuge : 0;
        void* p = ::mmap(nullptr, bytes + extra, PROT_READ | PROT_WRITE,
                         MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        auto* at = static_cast<char*>(p);  // page-aligned: any T's alignment
        if (extra) {  // on a 2 MiB boundary, so that every whole 2 MiB of it can be one huge page
            const std::size_t head = (kHuge - reinterpret_cast<std::uintptr_t>(at) % kHuge) % kHuge;
            if (head) ::munmap(at, head);
            const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)),
                              kept = (bytes + page - 1) / page * page;
            ::munmap(at + head + kept, extra - head);  // head < extra: the tail is never empty
            at += head;
            ::madvise(at, bytes, MADV_HUGEPAGE);  // advice only: without it the pages are merely small
        } else if (fill == LazyFill::Anywhere) {
            ::madvise(at, bytes, MADV_NOHUGEPAGE);  // small pages even where the kernel's default is huge
        }
        data_ = reinterpret_cast<T*>(at);
    }
    LazyArray(LazyArray&& o) noexcept
        : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
    LazyArray& operator=(LazyArray&& o) noexcept {
        std::swap(data_, o.data_), std::swap(size_, o.size_);
        return *this;
    }
    ~LazyArray() {
        if (data_) ::munmap(data_, size_ * sizeof(T));
    }

    T& operator[](std::size_t i) const { return data_[i]; }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }

private:
    T* data_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace volt
