#pragma once
// "Did you mean ...?" hints for misspelled names in scene files, .csg files and the CLI.

#include <string>
#include <vector>

namespace volt {

/// The candidate closest to `word` by edit distance, or "" when none is plausibly meant.
std::string closestName(const std::string& word, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" or "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace volt
