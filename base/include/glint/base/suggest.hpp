// "Did you mean": the candidate nearest a misspelt word, for every message
// that names an unknown key, property, parameter, file or unit.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glint {

// Levenshtein distance (insertions, deletions, substitutions).
size_t edit_distance(std::string_view a, std::string_view b);

// The candidate within `max_distance` edits of `word` (the nearest; the
// first among equals), or "" when none is that near.
std::string nearest(std::string_view word, const std::vector<std::string>& candidates, size_t max_distance = 2);

// The scene files' suffix for that candidate: `; did you mean "NAME"?`, or
// "" when none is near.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace glint
