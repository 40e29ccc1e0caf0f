#include "core/did_you_mean.hpp"

#include <algorithm>
#include <cctype>

namespace raystep {

namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

bool same_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](char x, char y) { return lower(x) == lower(y); });
}

bool starts_with_ignoring_case(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && same_ignoring_case(text.substr(0, prefix.size()), prefix);
}

// How far a word of this length may be from what it meant: one slip in a short word, more in
// a long one, never so many that "spot" suggests "omni".
size_t tolerance(size_t length) { return length <= 4 ? 1 : length <= 8 ? 2 : 3; }

}  // namespace

size_t edit_distance(std::string_view a, std::string_view b) {
  // d[i][j]: the distance between the first i characters of a and the first j of b; three rows
  // suffice, since a swap looks back two.
  const size_t n = b.size();
  std::vector<size_t> before(n + 1), previous(n + 1), current(n + 1);
  for (size_t j = 0; j <= n; ++j) previous[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (size_t j = 1; j <= n; ++j) {
      const size_t substitution = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + substitution});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[n];
}

std::optional<std::string> did_you_mean(std::string_view word,
                                        const std::vector<std::string>& candidates) {
  if (word.empty()) return std::nullopt;
  for (const auto& c : candidates) {
    if (c == word) return std::nullopt;
  }
  // Case alone, or the start of exactly one name ("--transp" for "--transparency").
  for (const auto& c : candidates) {
    if (same_ignoring_case(c, word)) return c;
  }
  if (word.size() >= 3) {
    const std::string* only = nullptr;
    int count = 0;
    for (const auto& c : candidates) {
      if (starts_with_ignoring_case(c, word)) {
        only = &c;
        ++count;
      }
    }
    if (count == 1) return *only;
  }
  const std::string* best = nullptr;
  size_t best_distance = tolerance(word.size()) + 1;
  for (const auto& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best = &c;
      best_distance = d;
    }
  }
  if (!best) return std::nullopt;
  return *best;
}

}  // namespace raystep
