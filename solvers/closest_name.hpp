// "Did you mean": the candidate closest to a mistyped name. Shared by the scene reader (core/
// scene) and the Trilinos parameter checks (solvers/trilinos), hence here at the bottom of the
// dependency order, next to param_tree.hpp.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace fipsph {

// Levenshtein distance of two short words.
inline std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + cost});
      diag = up;
    }
  }
  return row[b.size()];
}

// The candidate within a small edit distance (a third of the word, at least 2), else one that
// starts with the word ("wendland" for "wendland_c2"), else "". Case is compared as written.
inline std::string closestName(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t dist = editDistance(word, c);
    if (dist < bestDistance) {
      bestDistance = dist;
      best = c;
    }
  }
  if (best.empty() && word.size() >= 3)
    for (const auto& c : candidates)
      if (c.compare(0, word.size(), word) == 0) return c;
  return best;
}

}  // namespace fipsph
