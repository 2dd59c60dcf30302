#pragma once
// Graph colourings that compress sparse derivatives into a few dense directions.
//
// - Columns of a Jacobian: structurally orthogonal groups (no two columns of a group share a
//   row), so each compressed column B = J S holds every entry of its group directly.
// - Rows of a Jacobian: the same for rows, for reverse-mode compression B = S^T J.
// - A symmetric Hessian: a star colouring (a proper colouring in which every path on four
//   vertices uses at least three colours), which allows direct recovery of every entry from
//   B = H S (Gebremedhin, Manne, Pothen, SIAM Review 47(4), 2005, section 4).
// All greedy, in natural vertex order, so the result is deterministic.

#include <cstdint>
#include <vector>

#include "stride/ad/sparsity.hpp"

namespace stride::ad {

struct Coloring {
  std::vector<std::uint32_t> color;  // colour of each vertex, 0-based
  std::uint32_t num_colors = 0;
};

Coloring color_jacobian_columns(const SparsityPattern& jac);
Coloring color_jacobian_rows(const SparsityPattern& jac);
/// `lower` is the lower triangle of a symmetric pattern.
Coloring star_color(const SparsityPattern& lower);

/// True if no two columns of one colour share a row.
bool is_column_orthogonal(const SparsityPattern& jac, const Coloring& c);
/// True if the colouring is proper and no path on four vertices is two-coloured.
bool is_star_coloring(const SparsityPattern& lower, const Coloring& c);

/// Where each entry of a lower-triangle Hessian pattern is read in B = H S, S the colour seed:
/// entry e is B(row[e], color[e]).
struct HessianRecovery {
  std::vector<std::uint32_t> row, color;
};
HessianRecovery star_recovery(const SparsityPattern& lower, const Coloring& star);

/// Rough cost of colouring the columns (sum of squared row lengths): used to pick a mode.
double column_coloring_cost(const SparsityPattern& jac);

}  // namespace stride::ad
