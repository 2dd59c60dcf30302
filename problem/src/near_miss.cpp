#include "stride/problem/near_miss.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace stride::problem {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // d[i][j]: edits between a's first i characters and b's first j, three rows kept.
  const std::size_t n = b.size();
  std::vector<std::size_t> before(n + 1), last(n + 1), row(n + 1);
  for (std::size_t j = 0; j <= n; ++j) last[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({last[j] + 1, row[j - 1] + 1, last[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        row[j] = std::min(row[j], before[j - 2] + 1);  // two neighbours swapped
      }
    }
    std::swap(before, last);
    std::swap(last, row);
  }
  return last[n];
}

std::string nearest_name(std::string_view given, std::span<const std::string> names) {
  const std::size_t limit = std::max<std::size_t>(1, given.size() / 3);
  std::size_t best = std::numeric_limits<std::size_t>::max();
  const std::string* found = nullptr;
  bool tied = false;
  for (const std::string& name : names) {
    const std::size_t d = edit_distance(given, name);
    if (d == 0 || d > limit) continue;
    if (d < best) {
      best = d;
      found = &name;
      tied = false;
    } else if (d == best && name != *found) {
      tied = true;
    }
  }
  return found && !tied ? *found : std::string();
}

std::string did_you_mean(std::string_view given, std::span<const std::string> names) {
  const std::string near = nearest_name(given, names);
  return near.empty() ? std::string() : " (did you mean " + near + "?)";
}

}  // namespace stride::problem
