// The sleeps of a thread that waits for MPI messages. Blocking MPI calls would spin a core (Open
// MPI polls its shared-memory queues), which the render threads need; a sleep between looks gives
// it back. The sleeps double while nothing comes, from 100 us to 2 ms: each wake-up costs CPU time
// the render threads lose, and what a rank waits for is either covered by the items it holds in
// advance or at the end of a render, where a millisecond does not count.
#pragma once

#include <algorithm>
#include <chrono>
#include <thread>

namespace raycast {

class IdlePause {
public:
    void reset() { pause_ = shortest; }  // after a look that found something
    void sleep() {
        pause_ = std::min(2 * pause_, longest);
        std::this_thread::sleep_for(pause_);
    }

private:
    static constexpr std::chrono::microseconds shortest{50}, longest{2000};
    std::chrono::microseconds pause_ = shortest;
};

}  // namespace raycast
