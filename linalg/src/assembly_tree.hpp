// The symbolic phase's result: an elimination order and the assembly tree of fronts over it.
// Private to linalg/.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace stride::linalg::detail {

/// Column indices below are in the elimination order ("new" numbering): new index k is the
/// original row/column perm[k]. Fronts are numbered in a postorder of the assembly tree, and
/// each front's own (fully summed) columns are the contiguous range [begin[f], begin[f + 1]).
struct AssemblyTree {
  int n = 0;
  std::vector<int> perm;      // new -> original
  std::vector<int> inv_perm;  // original -> new

  std::vector<int> begin;     // size fronts + 1
  std::vector<int> parent;    // parent front, -1 for a root
  std::vector<int> children;  // number of child fronts
  std::vector<int> rows_ptr;  // rows of front f: rows[rows_ptr[f] .. rows_ptr[f + 1]), sorted:
  std::vector<int> rows;      // the non-fully-summed rows (new numbering), all > its columns

  // The distinct entries of the lower triangle (new numbering), grouped by front: front f owns
  // entries [entry_ptr[f], entry_ptr[f + 1]), those whose column is one of its own. For each:
  // its position in the front before any delayed column is inserted (own columns first, then
  // `rows`), and the original indices, for the column norms.
  std::vector<int> entry_ptr;
  std::vector<int> entry_local_row;
  std::vector<int> entry_local_col;
  std::vector<int> entry_new_row;
  std::vector<int> entry_new_col;
  std::vector<int> entry_of_triplet;  // triplet k of the input -> its entry
  // Entries are sorted by column, then row: new column c's are [entry_col_ptr[c],
  // entry_col_ptr[c + 1]), its diagonal first when present.
  std::vector<int> entry_col_ptr;

  int fronts() const { return static_cast<int>(parent.size()); }
  int columns(int f) const { return begin[f + 1] - begin[f]; }
  int row_count(int f) const { return rows_ptr[f + 1] - rows_ptr[f]; }
  std::int64_t nnz_l_predicted = 0;
  double flops_predicted = 0;  // of a factorization that delays nothing
};

/// Which columns have a zero diagonal (at most eps times their largest entry) and every
/// column's distinct neighbours, ascending, with the summed off-diagonal values: what a pairing
/// chooses from. Computed once for several pairing rules.
struct Couplings {
  std::vector<char> zero_diagonal;
  std::vector<std::size_t> first;  // neighbours of j: [first[j], first[j + 1])
  std::vector<int> neighbour;
  std::vector<double> weight;
  bool any_zero_diagonal() const;
};
Couplings couplings(int n, std::span<const int> rows, std::span<const int> cols,
                    std::span<const double> values);

/// Each column with a zero diagonal (a KKT constraint row) paired with a neighbour that has a
/// nonzero one, largest |a_ij| first. A couple is ordered as one node and kept in one front, so
/// the 2x2 pivot a zero diagonal needs is always at hand: without it, such a column can come
/// before all its partners and be delayed, front after front.
struct Pairing {
  std::vector<int> partner;         // -1: unpaired
  std::vector<char> zero_diagonal;  // which of a couple has the zero diagonal
};
/// `fill_ratio` > 0: among the free neighbours whose coupling is at least fill_ratio times the
/// largest, the one that adds the fewest neighbours to the couple.
Pairing pair_zero_diagonals(const Couplings& couplings, double fill_ratio = 0);

/// Builds the tree for an n x n pattern given as 0-based triplets of either triangle (indices
/// already checked to lie in [0, n)), for each pairing, and keeps the first pairing's tree unless
/// another predicts fewer than `required_gain` times its flops; then the one of fewest predicted
/// flops, the first of equals (`chosen`: its index). No pairings: none, the plain ordering. Fronts
/// with fewer than `amalgamation` columns are merged into a parent with fewer than `amalgamation`
/// columns. The entry_* arrays are left to map_entries().
AssemblyTree build_assembly_tree(int n, std::span<const int> rows, std::span<const int> cols,
                                 std::span<const Pairing> pairings, int amalgamation,
                                 double required_gain = 1, int* chosen = nullptr);

/// Fills the tree's entry_* arrays for the triplets it was built from: the costly part of the
/// symbolic phase (a sort of every triplet), done only for the tree that is kept.
void map_entries(AssemblyTree& tree, std::span<const int> rows, std::span<const int> cols);

}  // namespace stride::linalg::detail
