#pragma once
// An array of plain values whose elements start indeterminate and whose memory is committed a
// small page at a time, as it is first written: an array filled as the work reaches it costs
// what has been reached. (Huge pages would commit 2 MiB for the first value written in each:
// for the renderer's records, built where rays go, that took a 16x16 image of a 512^3 level
// set from 48 to 129 MB.)
//
//   volt::LazyArray<float> copies(n);   // n floats reserved, none committed
//   copies[i] = 1.0f;                   // commits the page that holds copies[i]

#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace volt {

template <typename T>
class LazyArray {
    static_assert(std::is_trivially_default_constructible_v<T> && std::is_trivially_destructible_v<T>);

public:
    LazyArray() = default;
    explicit LazyArray(std::size_t n) : size_(n) {
        if (n == 0) return;
        void* p = ::mmap(nullptr, n * sizeof(T), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        data_ = static_cast<T*>(p);  // page-aligned: any T's alignment
    }
    LazyArray(LazyArray&& o) noexcept : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)) {}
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
