// Which of a blob's terms count, and their supports (geometry/blob.h).
#include "geometry/blob.h"

#include <algorithm>
#include <cmath>

#include "geometry/fast_exp.h"

namespace raycast {

Blob makeBlob(std::span<const BlobTerm> terms, double threshold, bool byElement) {
    Blob blob;
    blob.threshold = threshold;
    blob.byElement = byElement;
    // The terms that count, with their supports' boxes (room for all: a molecule has millions).
    blob.terms.reserve(terms.size());
    blob.cutoff.reserve(terms.size());
    blob.support.reserve(terms.size());
    for (const BlobTerm& term : terms) {
        const double cutoff = std::log(std::fabs(term.strength) / (blobCutoff * threshold));
        if (!(cutoff > 0)) continue;  // below the cut-off everywhere
        const Vec3 half = std::sqrt(2 * cutoff) * term.sigma;  // q = cutoff on the axes
        const Vec3 s = term.sigma;
        blob.terms.push_back(term);
        blob.cutoff.push_back(cutoff);
        blob.support.push_back({term.centre - half, term.centre + half});
        blob.anyNegative |= term.strength < 0;
        blob.isotropic &= s.x == s.y && s.y == s.z;
        blob.box.grow(blob.support.back());
    }
    blob.scale = blob.box.empty() ? 1.0 : length(blob.box.extent());
    blob.kappa = blobCutoff * threshold;
    const double largestCutoff = blob.cutoff.empty() ? 0.0 : *std::max_element(blob.cutoff.begin(), blob.cutoff.end());
    blob.roundoff = 2 * fastExpError + (6 * largestCutoff + 12) * 0x1p-53;
    return blob;
}

Aabb bounds(const Blob& blob) { return blob.box; }

}  // namespace raycast
