// How many items rank 0 grants a rank that asks (cluster/item_dealer.h): guided self-scheduling
// (Polychronopoulos and Kuck, "Guided Self-Scheduling: A Practical Scheduling Scheme for Parallel
// Supercomputers", IEEE Trans. Computers 1987), of the work left counted with what the asking
// rank still holds.
#pragma once

#include <algorithm>
#include <cstddef>

namespace raycast {

// The grant for a rank that holds `held` items (granted, not yet rendered) and asks for at least
// `wanted`, with `left` items not yet dealt, over `ranks` ranks: what brings its holding to
// 1 / (2 N) of the work left (the items not dealt and its own), at least `wanted`, at most `left`.
// The first grants are large (a rank renders for a long while before it asks again, so the few
// requests cost nothing, even when rank 0 answers late: it answers between two of its own tiles,
// and on a loaded machine between two of its time slices); the last are small, so that the
// ranks finish together. A rank asks before it runs dry (so that the answer never keeps it
// waiting); counting what it holds keeps it from piling up items that another rank, done
// earlier, then waits for at the end of a render, when they are dearer than the rest (a
// picture's tiles differ tenfold in cost).
inline std::size_t grantSize(std::size_t left, std::size_t held, int ranks, std::size_t wanted) {
    const std::size_t parts = 2 * static_cast<std::size_t>(ranks);
    const std::size_t share = (left + held + parts - 1) / parts;
    return std::min(left, std::max(share > held ? share - held : 0, wanted));
}

// Every other rank's first grant, known to all ranks without a message: the first grant of
// guided self-scheduling (rounded down) of `items`; rank r (r >= 1) holds the r-th such block
// of the list's end, and rank 0 deals the rest from the front. So every rank renders from its
// start, while MPI still starts (MPI_Init runs on a thread of its own, cluster/mpi_session.h).
inline std::size_t firstShare(std::size_t items, int ranks) { return items / (2 * static_cast<std::size_t>(ranks)); }

}  // namespace raycast
