#include "render/progress.h"

#include <fmt/core.h>

namespace raycast {

Progress::Progress(std::uint64_t total, bool enabled, std::FILE* out)
    : total_(total), out_(out), start_(std::chrono::steady_clock::now()) {
    if (enabled && total > 0) thread_ = std::thread([this] { run(); });
}

Progress::~Progress() {
    if (!thread_.joinable()) return;
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
    if (drawn_) {
        draw(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
        std::fputc('\n', out_);
        std::fflush(out_);
    }
}

void Progress::run() {
    std::unique_lock lock(mutex_);
    // Nothing for the first second; then redraw ten times a second.
    if (wake_.wait_for(lock, std::chrono::seconds(1), [this] { return stop_; })) return;
    while (!stop_) {
        draw(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
        wake_.wait_for(lock, std::chrono::milliseconds(100), [this] { return stop_; });
    }
}

void Progress::draw(double elapsed) {
    constexpr int barWidth = 40;
    const std::uint64_t done = std::min(done_.load(std::memory_order_relaxed), total_);
    const double fraction = static_cast<double>(done) / static_cast<double>(total_);
    const int filled = static_cast<int>(fraction * barWidth);
    std::string bar(static_cast<std::size_t>(filled), '=');
    if (filled < barWidth) bar += '>';
    bar.resize(barWidth, ' ');
    const std::string eta = fraction > 0 ? fmt::format("{:.1f}s", elapsed * (1 - fraction) / fraction) : "?";
    fmt::print(out_, "\r[{}] {:3.0f}%  {:.1f}s elapsed, ETA {}   ", bar, 100 * fraction, elapsed, eta);
    std::fflush(out_);
    drawn_ = true;
}

}  // namespace raycast
