// How much memory a render may use, and what the scene read so far is estimated to need. Sizes
// (objects, atoms, the image) are not capped by constants but by this bound: the memory the
// machine has available, or `--max-memory`. The estimate grows as blocks and files are read,
// and the first block or file that would take it past the bound is refused with both figures,
// before the memory is allocated (docs/limits.md, "Memory").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace raycast {

class MemoryBudget {
public:
    // `bound` in bytes; `fromOption`: the user set it (--max-memory), which the messages say.
    explicit MemoryBudget(std::uint64_t bound, bool fromOption = false) : bound_(bound), fromOption_(fromOption) {}
    static MemoryBudget ofMachine();  // the bound is availableMemory()

    std::uint64_t bound() const { return bound_; }
    std::uint64_t estimate() const { return estimate_; }
    bool          fits(std::uint64_t more) const { return more <= bound_ - estimate_; }

    // Adds `bytes` to the estimate, or returns false (adding nothing) when it would pass the bound.
    bool reserve(std::uint64_t bytes);
    void release(std::uint64_t bytes) { estimate_ -= bytes < estimate_ ? bytes : estimate_; }

    // "<what> needs about 9.2 GiB of memory, more than the 8.0 GiB available (...)": the message
    // of a refusal, with `needed` the whole estimate that did not fit (0: not known, only that
    // it is more).
    std::string refusal(std::string_view what, std::uint64_t needed) const;

private:
    std::uint64_t bound_;
    std::uint64_t estimate_ = 0;
    bool          fromOption_;
};

// The memory this process can still take without swapping: the kernel's MemAvailable, less
// where a cgroup's memory.max or an address-space rlimit is lower.
std::uint64_t availableMemory();

// "512 B", "12.0 KiB", "1.5 GiB": binary units with one decimal.
std::string formatBytes(std::uint64_t bytes);

}  // namespace raycast
