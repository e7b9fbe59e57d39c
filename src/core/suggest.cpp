#include "core/suggest.h"

#include <algorithm>
#include <vector>

#include <fmt/core.h>

namespace raycast {
namespace {

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool equalIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return lower(x) == lower(y);
           });
}

}  // namespace

std::size_t editDistance(std::string_view a, std::string_view b) {
    // Three rows of the dynamic-programming table: the swap needs the row before the previous.
    std::size_t n = b.size();
    std::vector<std::size_t> before(n + 1), previous(n + 1), current(n + 1);
    for (std::size_t j = 0; j <= n; ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= n; ++j) {
            std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                current[j] = std::min(current[j], before[j - 2] + 1);
        }
        std::swap(before, previous);
        std::swap(previous, current);
    }
    return previous[n];
}

std::string nearestName(std::string_view name, std::span<const std::string_view> candidates) {
    for (std::string_view candidate : candidates)
        if (equalIgnoringCase(name, candidate)) return std::string(candidate);
    std::string_view best;
    std::size_t bestDistance = std::max<std::size_t>(2, name.size() / 3) + 1;
    for (std::string_view candidate : candidates) {
        std::size_t distance = editDistance(name, candidate);
        if (distance < bestDistance && distance < name.size() && distance < candidate.size()) {
            best = candidate;
            bestDistance = distance;
        }
    }
    return std::string(best);
}

std::string didYouMean(std::string_view name, std::span<const std::string_view> candidates) {
    std::string nearest = nearestName(name, candidates);
    return nearest.empty() ? "" : fmt::format("; did you mean '{}'?", nearest);
}

}  // namespace raycast
