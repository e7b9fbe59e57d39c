// A terminal progress bar with ETA for long renders. It stays silent for the first second, so
// quick renders print nothing, and it is drawn by its own thread polling an atomic counter:
// the render loop only increments the counter.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <thread>

namespace raycast {

class Progress {
public:
    // `enabled` false makes every call a no-op (not a terminal, --quiet, or a library caller).
    Progress(std::uint64_t total, bool enabled, std::FILE* out = stderr);
    ~Progress();  // finishes the line if anything was drawn
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void advance(std::uint64_t n) { done_.fetch_add(n, std::memory_order_relaxed); }

private:
    void run();
    void draw(double elapsed);

    std::uint64_t total_;
    std::FILE* out_;
    std::atomic<std::uint64_t> done_{0};
    std::chrono::steady_clock::time_point start_;
    bool drawn_ = false;
    bool stop_ = false;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::thread thread_;
};

}  // namespace raycast
