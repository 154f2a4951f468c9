#pragma once
// "Did you mean ...?" for misspelt keys and names.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace jcf {

// The closest candidate by case-insensitive edit distance, if it is close enough to be a typo.
std::optional<std::string> closestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates);

std::string joinQuoted(const std::vector<std::string>& words);  // "a", "b", "c"

}  // namespace jcf
