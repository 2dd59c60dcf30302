#include "stride/ad/coloring.hpp"

#include <stdexcept>

namespace stride::ad {
namespace {

SparsityPattern transpose(const SparsityPattern& p) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
  e.reserve(p.nnz());
  for (const auto& [i, j] : p.entries()) e.emplace_back(j, i);
  return SparsityPattern::from_entries(p.cols, p.rows, std::move(e));
}

std::uint32_t smallest_free(const std::vector<std::uint32_t>& forbidden, std::uint32_t stamp) {
  std::uint32_t c = 0;
  while (c < forbidden.size() && forbidden[c] == stamp) ++c;
  return c;
}

/// Adjacency lists of the symmetric graph without self loops.
std::vector<std::vector<std::uint32_t>> adjacency(const SparsityPattern& lower) {
  std::vector<std::vector<std::uint32_t>> adj(lower.rows);
  for (const auto& [i, j] : lower.entries()) {
    if (i == j) continue;
    adj[i].push_back(j);
    adj[j].push_back(i);
  }
  return adj;
}

}  // namespace

Coloring color_jacobian_columns(const SparsityPattern& jac) {
  const SparsityPattern cols = transpose(jac);  // row j of `cols` = rows touched by column j
  Coloring result;
  result.color.assign(jac.cols, 0);
  std::vector<std::uint32_t> forbidden;
  std::vector<char> colored(jac.cols, 0);
  for (std::uint32_t j = 0; j < jac.cols; ++j) {
    const std::uint32_t stamp = j + 1;
    for (auto k = cols.row_begin[j]; k < cols.row_begin[j + 1]; ++k) {
      const std::uint32_t i = cols.col[k];
      for (auto q = jac.row_begin[i]; q < jac.row_begin[i + 1]; ++q) {
        const std::uint32_t other = jac.col[q];
        if (!colored[other]) continue;
        const std::uint32_t c = result.color[other];
        if (c >= forbidden.size()) forbidden.resize(c + 1, 0);
        forbidden[c] = stamp;
      }
    }
    const std::uint32_t c = smallest_free(forbidden, stamp);
    result.color[j] = c;
    colored[j] = 1;
    result.num_colors = std::max(result.num_colors, c + 1);
  }
  return result;
}

Coloring color_jacobian_rows(const SparsityPattern& jac) {
  return color_jacobian_columns(transpose(jac));
}

double column_coloring_cost(const SparsityPattern& jac) {
  double cost = 0;
  for (std::size_t i = 0; i < jac.rows; ++i) {
    const double len = jac.row_begin[i + 1] - jac.row_begin[i];
    cost += len * len;
  }
  return cost;
}

Coloring star_color(const SparsityPattern& lower) {
  const auto adj = adjacency(lower);
  const std::size_t n = lower.rows;
  Coloring result;
  result.color.assign(n, 0);
  std::vector<char> colored(n, 0);
  std::vector<std::uint32_t> forbidden;
  auto forbid = [&](std::uint32_t c, std::uint32_t stamp) {
    if (c >= forbidden.size()) forbidden.resize(c + 1, 0);
    forbidden[c] = stamp;
  };
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::uint32_t stamp = v + 1;
    for (auto w : adj[v]) {
      if (colored[w]) forbid(result.color[w], stamp);
      for (auto x : adj[w]) {
        if (x == v || !colored[x]) continue;
        if (!colored[w]) {
          forbid(result.color[x], stamp);  // v - w - x with w still open: keep v apart from x
        } else {
          // v - w - x - y two-coloured if color(y) == color(w) and v took color(x).
          for (auto y : adj[x]) {
            if (y != w && colored[y] && result.color[y] == result.color[w]) {
              forbid(result.color[x], stamp);
              break;
            }
          }
        }
      }
    }
    const std::uint32_t c = smallest_free(forbidden, stamp);
    result.color[v] = c;
    colored[v] = 1;
    result.num_colors = std::max(result.num_colors, c + 1);
  }
  return result;
}

bool is_column_orthogonal(const SparsityPattern& jac, const Coloring& c) {
  std::vector<std::uint32_t> seen(c.num_colors, 0xFFFFFFFFu);
  for (std::uint32_t i = 0; i < jac.rows; ++i) {
    for (auto k = jac.row_begin[i]; k < jac.row_begin[i + 1]; ++k) {
      const auto col = c.color[jac.col[k]];
      if (seen[col] == i) return false;
      seen[col] = i;
    }
  }
  return true;
}

bool is_star_coloring(const SparsityPattern& lower, const Coloring& c) {
  const auto adj = adjacency(lower);
  for (std::size_t v = 0; v < adj.size(); ++v) {
    for (auto w : adj[v]) {
      if (c.color[v] == c.color[w]) return false;
    }
  }
  // A bicoloured path a - b - c - d: color(a) == color(c), color(b) == color(d).
  for (std::uint32_t b = 0; b < adj.size(); ++b) {
    for (auto cc : adj[b]) {
      for (auto a : adj[b]) {
        if (a == cc || c.color[a] != c.color[cc]) continue;
        for (auto d : adj[cc]) {
          if (d != b && d != a && c.color[d] == c.color[b]) return false;
        }
      }
    }
  }
  return true;
}

HessianRecovery star_recovery(const SparsityPattern& lower, const Coloring& star) {
  const auto adj = adjacency(lower);
  HessianRecovery rec;
  rec.row.reserve(lower.nnz());
  rec.color.reserve(lower.nnz());
  auto unique_in_row = [&](std::uint32_t row, std::uint32_t col_color) {
    std::uint32_t k = 0;
    for (auto w : adj[row]) k += star.color[w] == col_color;
    return k == 1;
  };
  for (const auto& [i, j] : lower.entries()) {
    if (i == j) {
      rec.row.push_back(i);
      rec.color.push_back(star.color[i]);
    } else if (unique_in_row(i, star.color[j])) {
      rec.row.push_back(i);
      rec.color.push_back(star.color[j]);
    } else if (unique_in_row(j, star.color[i])) {
      rec.row.push_back(j);
      rec.color.push_back(star.color[i]);
    } else {
      throw std::logic_error("stride::ad::star_recovery: colouring is not a star colouring");
    }
  }
  return rec;
}

}  // namespace stride::ad
