#include "app/interrupt.h"

#include <signal.h>

namespace raycast {

std::atomic<int> interruptSignal{0};
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

namespace {

extern "C" void onInterrupt(int signal) {
    interruptSignal.store(signal);
    interrupted.store(true);
}

}  // namespace

void installInterruptHandlers() {
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

}  // namespace raycast
