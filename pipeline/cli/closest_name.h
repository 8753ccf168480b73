// "Did you mean ...?" for a mistyped name: the known name nearest to what
// was typed, by edit distance, when it is near enough to be a typo.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ppipe::cli {

// Insertions, deletions, substitutions and swaps of two neighbours, one
// each (so "stauts" is 1 from "status").
std::size_t edit_distance(const std::string& a, const std::string& b);

// The name of `known` nearest to `given`, if it is at most a third of
// `given`'s length away (at least 1, at most 3 edits): close enough that a
// typo is the likely story, not a different word.
std::optional<std::string> closest_name(const std::string& given,
                                        const std::vector<std::string>& known);

}  // namespace ppipe::cli
