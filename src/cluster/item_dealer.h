// Work dealt dynamically over the ranks of an MPI job: rank 0 hands out items (a picture's tiles,
// an animation's frames) to the ranks that ask, renders items itself meanwhile, and takes in
// every result. A grant is a share of the items left (large at first, small at the end), and a
// rank asks again before it runs dry, so a slow rank or a slow item never holds the others up.
#pragma once

#include <atomic>
#include <cstddef>
#include <span>
#include <vector>

namespace raycast {

class MpiSession;

class DealtWork {
public:
    virtual ~DealtWork() = default;
    // Renders `item`, appending its result to `result`. Any rank, any of its threads.
    virtual void produce(int item, std::vector<std::byte>& result) const = 0;
    // Takes an item's result on rank 0. Distinct items may be consumed at once.
    virtual void consume(int item, std::span<const std::byte> result) = 0;
};

// How long an item takes, which decides where a rank looks at its messages.
enum class ItemGrain {
    // About a millisecond (a tile): the thread that calls MPI renders items too and looks at the
    // messages between two of them, so that no thread wakes only to look.
    Fine,
    // Far longer (a frame, itself rendered by all the rank's threads): the thread that calls MPI
    // only deals, sleeping between its looks, while another thread renders.
    Coarse,
};

// Every rank of the session calls it, with the same `items`. `slots` threads of this
// rank produce items at once. Returns once every item is consumed, or, when `cancel` turned
// true, once every rank has stopped (the items then missing are the caller's to report).
// Throws the first error of produce or consume, after every rank has stopped, and Error when
// items are missing without a cancel (a rank stopped before rendering its share).
void dealItems(const MpiSession& session, std::span<const int> items, int slots, ItemGrain grain, DealtWork& work,
               const std::atomic<bool>* cancel);

}  // namespace raycast
