// A fixed-capacity array of trivial elements in anonymous memory pages, for BVH builds that
// fill nodes from several threads through an atomic cursor and learn the final count only at
// the end. The capacity is an upper bound (one node per primitive) that is mostly never
// touched: untouched pages cost address space, not memory, and trim() returns the tail to the
// system without copying, so the build's peak memory is what it actually wrote. The builder's
// temporary primitive references live in one too, for the same huge pages.
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace raycast {

template <class T>
class PageArray {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

public:
    PageArray() = default;
    explicit PageArray(std::size_t capacity) : capacity_(capacity) {
        if (capacity == 0) return;
        void* p = mmap(nullptr, bytes(capacity), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        // Transparent huge pages: 2 MiB per page fault instead of 4 KiB, for builds of millions
        // of triangles whose time went largely to faults (docs/speed.md); a hint, whose
        // failure only costs speed.
        madvise(p, bytes(capacity), MADV_HUGEPAGE);
        data_ = static_cast<T*>(p);
    }
    PageArray(PageArray&& other) noexcept { swap(other); }
    PageArray& operator=(PageArray&& other) noexcept {
        PageArray(std::move(other)).swap(*this);
        return *this;
    }
    ~PageArray() {
        if (data_) munmap(data_, bytes(capacity_));
    }

    // Keeps the first `size` elements and unmaps the pages after them.
    void trim(std::size_t size) {
        const std::size_t keep = bytes(size), mapped = bytes(capacity_);
        if (keep < mapped) munmap(reinterpret_cast<char*>(data_) + keep, mapped - keep);
        if (size == 0) data_ = nullptr;
        capacity_ = size;
    }

    // The elements' start; null while there are none (so no empty array's [0] is ever formed).
    T* data() { return data_; }
    const T* data() const { return data_; }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    std::size_t size() const { return capacity_; }

private:
    static std::size_t bytes(std::size_t n) {
        static const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
        return (n * sizeof(T) + page - 1) / page * page;
    }
    void swap(PageArray& other) noexcept {
        std::swap(data_, other.data_);
        std::swap(capacity_, other.capacity_);
    }

    T* data_ = nullptr;
    std::size_t capacity_ = 0;
};

}  // namespace raycast
