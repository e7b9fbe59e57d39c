// An array of a packet's lanes whose elements are not initialised when it is made: each lane is
// written before it is read, and only the lanes a packet uses are. Vec3's default member
// initialisers (zeros) would otherwise clear the whole array for every packet of eight rays:
// for the eight lit points of Shader::shadePacket a `rep stos` of 1.8 KiB that took an eighth
// of that function's samples in a profile of the notes-style render (docs/speed.md).
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>

namespace raycast {

template <class T, std::size_t N>
union UninitialisedLanes {
    static_assert(std::is_trivially_destructible_v<T> && std::is_trivially_copyable_v<T>);
    UninitialisedLanes() {}  // leaves `items` unset
    // Lane i made from what make() returns, with no copy (the result initialises the lane).
    template <class Make>
    T& make(std::size_t i, Make&& make) {
        return *::new (static_cast<void*>(&items[i])) T(make());
    }
    T items[N];
};

}  // namespace raycast
