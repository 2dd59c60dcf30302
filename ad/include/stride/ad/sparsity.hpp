#pragma once
// Sparsity patterns of a tape's derivatives, computed once from its structure, never from values.
//
// Structural rules: a node depends on an input if a chain of differentiable edges leads there
// (the condition of if_else and the argument of sign are not differentiable edges). A Hessian
// entry (i, j) is present when some operation that is nonlinear in its arguments, and whose
// adjoint is structurally non-zero, combines a dependence on x_i with one on x_j: products
// pair their two factors, unary nonlinear functions pair their argument with itself, and the
// piecewise linear operations (add, sub, neg, abs, min, max, if_else) pair nothing.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "stride/ad/tape.hpp"

namespace stride::ad {

/// Compressed sparse rows; columns sorted and unique within each row.
struct SparsityPattern {
  std::size_t rows = 0, cols = 0;
  std::vector<std::uint32_t> row_begin{0};  // rows + 1 entries
  std::vector<std::uint32_t> col;

  std::size_t nnz() const { return col.size(); }
  bool contains(std::size_t i, std::size_t j) const;
  /// Position of entry (i, j) in `col`, or -1.
  std::int64_t find(std::size_t i, std::size_t j) const;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> entries() const;
  /// Builds a pattern from (row, col) pairs in any order, duplicates allowed.
  static SparsityPattern from_entries(std::size_t rows, std::size_t cols,
                                      std::vector<std::pair<std::uint32_t, std::uint32_t>> e);
  bool operator==(const SparsityPattern&) const = default;
};

/// Pattern of dy/dx (num_outputs x num_inputs).
SparsityPattern jacobian_sparsity(const Tape& tape);

/// Lower triangle (col <= row) of the pattern of sum_i w_i d2y_i/dx2 for generic weights
/// (num_inputs x num_inputs).
SparsityPattern hessian_sparsity(const Tape& tape);

/// The symmetric closure of a lower-triangle pattern (both triangles and the diagonal).
SparsityPattern symmetric_from_lower(const SparsityPattern& lower);

}  // namespace stride::ad
