#pragma once
// "Did you mean ...?" for names the reader does not know: keys, shapes, interpolation names,
// object names and the segments of a track's target path.
#include <string>
#include <string_view>
#include <vector>

namespace fm {

using Names = std::vector<std::string_view>;

// Optimal string alignment distance (an adjacent swap is one edit), ignoring case.
int EditDistance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is near enough to be a plausible slip; else empty.
std::string_view Nearest(std::string_view word, const Names& candidates);

// " (did you mean 'radius'?)", or empty when nothing is near.
std::string DidYouMean(std::string_view word, const Names& candidates);

// "a, b or c".
std::string JoinNames(const Names& names);

}  // namespace fm
