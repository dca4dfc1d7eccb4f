#pragma once
// Room on the stack for a batch's worth (render/Ray.h's kBatch) of rays, hits or the like, of
// which only the first n are made: the tracer sizes its arrays for the largest batch, and most
// hold 16 rays or fewer. Made as `Hit hits[kBatch]` would be, every element's initializers ran
// at every depth of every packet: 4% of a render at one sample a pixel.
//
//   BatchArray<Hit> hits(n);  // hits[0..n) as `Hit hits[kBatch]` makes them; the rest not made
//   scene.intersectPacket(rays, hits, found, n);  // used as the array

#include "render/Ray.h"

#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>

namespace volt {

template <typename T, int N = kBatch>
class BatchArray {
    // Never destroyed: the elements must need no destructor.
    static_assert(std::is_trivially_destructible_v<T>);

public:
    /// The first n elements default-initialized (n <= N), as `T array[N]` makes them.
    explicit BatchArray(int n) { std::uninitialized_default_construct_n(reinterpret_cast<T*>(bytes_), n); }
    BatchArray(const BatchArray&) = delete;
    BatchArray& operator=(const BatchArray&) = delete;

    /// The array, as `T array[N]` decays.
    operator T*() { return std::launder(reinterpret_cast<T*>(bytes_)); }
    operator const T*() const { return std::launder(reinterpret_cast<const T*>(bytes_)); }

private:
    alignas(T) std::byte bytes_[sizeof(T) * N];
};

}  // namespace volt
