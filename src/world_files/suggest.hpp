#pragma once
// "Did you mean …?" for misspelt keys and choices.
#include <string>
#include <vector>

namespace swarmbox {

/// The candidate nearest to `word` by edit distance, or "" when none is plausibly meant.
std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates);

/// "a, b, c"
std::string join(const std::vector<std::string>& words, const char* separator = ", ");

}  // namespace swarmbox
