#include "util/Suggest.h"

#include <algorithm>
#include <numeric>

namespace volt {
namespace {

// Edits from a to b: insertions, deletions, substitutions and swaps of two neighbours ("fvo" is
// one swap from "fov"), each counting one. Three rows of the table: the swap looks two back.
size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<size_t> before(b.size() + 1), last(b.size() + 1), row(b.size() + 1);
    std::iota(last.begin(), last.end(), 0);
    for (size_t i = 1; i <= a.size(); ++i) {
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            row[j] = std::min({last[j] + 1, row[j - 1] + 1, last[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                row[j] = std::min(row[j], before[j - 2] + 1);
        }
        std::swap(before, last);
        std::swap(last, row);
    }
    return last[b.size()];
}

// A name longer than this is not a misspelling of a short one: no suggestion, and no table.
constexpr size_t kLongestName = 64;

}  // namespace

std::string closestName(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    if (word.size() > kLongestName) return best;
    size_t bestDistance = std::max<size_t>(2, word.size() / 3) + 1;
    for (const std::string& c : candidates) {
        // The distance is at least the difference in length.
        if (c.size() > kLongestName || (c.size() > word.size() ? c.size() - word.size() : word.size() - c.size()) >= bestDistance)
            continue;
        const size_t d = editDistance(word, c);
        if (d < bestDistance) bestDistance = d, best = c;
    }
    return best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
    const std::string best = closestName(word, candidates);
    return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

}  // namespace volt
