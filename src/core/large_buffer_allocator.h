// Allocator for large pixel buffers. On this kind of virtual machine the first touch of each
// 4 KiB page is slow enough that zeroing a 1920x1080 float image took longer than rendering it
// (docs/speed.md, "First touches of fresh memory"); buffers of 2 MiB and more are therefore
// aligned to 2 MiB and marked MADV_HUGEPAGE (transparent huge pages), one fault per 2 MiB.
// Smaller buffers, and systems without the hint, get ordinary memory.
//
// Elements are default-initialised (`vector(n)` leaves floats unset): the renderer's first pass
// writes every pixel anyway, from all threads at once, so the page faults happen in parallel
// instead of in a serial memset. Pass a value (`vector(n, 0.0f)`) for zeros.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>

namespace raycast {

template <class T>
struct LargeBufferAllocator {
    using value_type = T;
    static constexpr std::size_t hugePage = std::size_t{2} << 20;

    LargeBufferAllocator() = default;
    template <class U>
    constexpr LargeBufferAllocator(const LargeBufferAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
        const std::size_t bytes = n * sizeof(T);
        if (bytes < hugePage) return static_cast<T*>(::operator new(bytes));
        const std::size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage;
        void* p = std::aligned_alloc(hugePage, rounded);
        if (!p) throw std::bad_alloc();
        ::madvise(p, rounded, MADV_HUGEPAGE);  // a hint: failure only costs speed
        return static_cast<T*>(p);
    }

    void deallocate(T* p, std::size_t n) noexcept {
        if (n * sizeof(T) < hugePage)
            ::operator delete(p);
        else
            std::free(p);
    }

    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }

    template <class U>
    bool operator==(const LargeBufferAllocator<U>&) const noexcept { return true; }
};

}  // namespace raycast
