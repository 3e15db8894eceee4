// "Did you mean ...?" for misspelt keys: the closest candidate by edit distance.
#pragma once

#include <string>
#include <vector>

namespace rotorforge::observer {

// Levenshtein distance (insertions, deletions, substitutions), case-sensitive.
int edit_distance(const std::string& a, const std::string& b);

// The candidate closest to word if it is within max(2, |word| / 3) edits, else "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace rotorforge::observer
