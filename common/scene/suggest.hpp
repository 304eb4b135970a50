// Helpers for scene messages: "did you mean 'spacing'?" and "a, b, c" lists.
#pragma once

#include <string>
#include <vector>

namespace mpsfsi {

// Levenshtein edit distance between a and b (insertions, deletions, substitutions).
int edit_distance(const std::string& a, const std::string& b);

// The name of `names` closest to `word` if its edit distance is <= max_distance
// (ties: the first), else "".
std::string closest_name(const std::string& word, const std::vector<std::string>& names,
                         int max_distance = 2);

// " (did you mean 'x'?)" when a close name exists, else "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& names);

// "a, b, c" (or "(none)" when empty).
std::string join_names(const std::vector<std::string>& names);

}  // namespace mpsfsi
