// SPDX-License-Identifier: MIT
// An allocator for buffers that SIMD kernels store into whole cache lines at a time: 64-byte aligned storage.
#pragma once

#include <cstddef>
#include <new>

namespace lumigraph {

inline constexpr std::size_t cache_line_bytes = 64;

template <class T> struct CacheAlignedAllocator {
    using value_type = T;
    CacheAlignedAllocator() = default;
    template <class U> CacheAlignedAllocator(const CacheAlignedAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(cache_line_bytes)));
    }
    void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t(cache_line_bytes)); }
    template <class U> bool operator==(const CacheAlignedAllocator<U>&) const noexcept { return true; }
};

} // namespace lumigraph
