// A sparse symmetric indefinite factorization, P A Pᵀ = L D Lᵀ, for any symmetric pattern.
//
// Two phases, as in MA57 and MUMPS:
// - analyse(pattern), completed by the first factorize(values): once per pattern. Columns with
//   a zero diagonal are paired with a neighbour, a fill-reducing ordering (SuiteSparse AMD) of
//   the graph with each couple as one node, the elimination tree, fundamental supernodes merged
//   into an assembly tree (small fronts are amalgamated: a front of a handful of columns costs
//   more in bookkeeping than in flops).
// - factorize(values): per call. A multifrontal LDLᵀ: each front is dense, its pivots are
//   1x1 or 2x2 (Bunch-Kaufman style), accepted only if they pass a threshold test against the
//   whole column (|pivot| >= u * max|column|); a column that passes no test is delayed to the
//   parent front, where it has more partners. This is MA57's way; it was chosen over static
//   pivoting (Pardiso's) because an interior-point method needs the *exact* inertia of the KKT
//   matrix, and a perturbed pivot changes it.
//
// Results: the inertia (positive, negative and zero pivots) and a singular flag; solve() with
// any number of right-hand sides. After the first factorize() of a pattern, later calls with
// no more delayed pivots than before allocate nothing.
//
// Input layout: the matrix is given as triplets (row, column) of either triangle or both,
// 0-based; an entry (i, j) and (j, i) are the same entry, and repeated entries are summed.
// Values are passed to factorize() in the order of the triplets given to analyse().
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace stride::linalg {

struct LdltOptions {
  /// Threshold u of the pivot test, in [0, 0.5]: a larger u pivots for stability, a smaller
  /// one for sparsity (fewer delays). Ipopt's MA57 default is 1e-8.
  double pivot_tolerance = 1e-8;
  /// A column whose entries are all at most this times the largest entry of its original
  /// column is a zero pivot: it is left out (the solve sets its component to zero) and the
  /// matrix is reported singular.
  double zero_pivot_tolerance = 1e-13;
  /// Merge a node of the assembly tree into its parent while both eliminate fewer than this
  /// many columns (MA57's ICNTL(12)).
  int amalgamation = 16;
  /// Order each zero-diagonal column (a KKT constraint row) next to a partner with a nonzero
  /// diagonal, in the same front, so a 2x2 pivot is always at hand. The zero diagonals are those
  /// of the first factorize(): the ordering is completed there, once per pattern.
  bool pair_zero_diagonals = true;
  /// The partner of a zero diagonal: 0, the neighbour of largest coupling; r in (0, 1], among
  /// the neighbours whose coupling is at least r times the largest, the one that adds the
  /// fewest neighbours to the couple (less fill; docs/experiments.md, the linear solver, item 8).
  double pairing_fill_ratio = 0;
  /// Also order the pairings of the rules 0 (largest coupling), 0.05, 0.1, 0.3 and 1, and
  /// keep the tree of fewest predicted flops if it predicts less than pairing_search_gain times
  /// pairing_fill_ratio's own: which rule is cheapest depends on the matrix. Costs one ordering
  /// and tree per distinct pairing, once per pattern (docs/experiments.md, the linear solver,
  /// item 10).
  bool pairing_search = true;
  /// Why a bar and not simply the cheapest tree: any other tree moves a solve's path, and where
  /// the gains were small (10-35 %) the moved paths failed more often; at 0.6 only trees that
  /// save more than 40 % are taken (docs/experiments.md, as above).
  double pairing_search_gain = 0.6;
  /// Factorize D A D with a symmetric equilibration D (Ruiz's iteration, every row's largest
  /// entry brought near 1), so the pivot and zero tests compare like with like. The inertia is
  /// that of A (a congruence keeps it); solve() undoes the scaling.
  bool equilibrate = true;
  int equilibration_sweeps = 10;
  /// Sweeps stop once every row norm of D A D is within this factor of 1.
  double equilibration_tolerance = 2;
  /// Start each factorization's sweeps from the last one's D (fewer sweeps) instead of from
  /// D = 1. Along a solve's matrices a warm D can drift to a scaling under which the 2x2 pivots
  /// fail the threshold test and the delays explode, so a warm pass delaying more than
  /// cold_restart_delays n pivots stops and is redone from D = 1 (LdltStats::cold_restarts).
  /// On, because D = 1 everywhere was no better over ensembles (docs/experiments.md, the linear
  /// solver).
  bool equilibration_warm_start = true;
  /// The warm start's guard: a pass delaying more than this fraction of n pivots (and more
  /// than 16) is redone from D = 1.
  double cold_restart_delays = 0.5;

  bool operator==(const LdltOptions&) const = default;
};

struct Inertia {
  int positive = 0;
  int negative = 0;
  int zero = 0;
};

enum class LdltStatus {
  kOk,           // factorized, nonsingular
  kSingular,     // factorized with zero pivots (inertia().zero > 0); solve() gives a solution
                 // of the consistent part
  kNotFinite,    // a value is NaN or infinite, or became so when duplicates were summed,
                 // when the matrix was equilibrated or at a pivot: no factorization to use
  kBadPattern,   // analyse(): an index out of range, or n < 0
  kNotAnalysed,  // factorize() before analyse(), or values of the wrong length
  kBadOptions,   // an LdltOptions field outside its range (ldlt_options_error says which)
};

std::string_view ldlt_status_name(LdltStatus status);

/// Empty when every field of `options` is in its range; otherwise names the first field out of
/// range, its value and what is allowed. analyse() and factorize() refuse such options
/// (kBadOptions) rather than index out of bounds (as CHOLMOD, MA57 and SSIDS check theirs).
std::string ldlt_options_error(const LdltOptions& options);

/// What the last analyse() and factorize() found; the numbers a benchmark reports.
struct LdltStats {
  int n = 0;
  std::int64_t nnz_a = 0;            // distinct entries of one triangle, diagonal included
  std::int64_t nnz_l_predicted = 0;  // entries of L below the diagonal if nothing is delayed
  double flops_predicted = 0;        // of a factorization that delays nothing
  /// The pairing rule of the tree (LdltOptions::pairing_search), and how many distinct
  /// pairings were ordered to choose it (0: no zero diagonal, nothing paired).
  double pairing_fill_ratio = 0;
  int pairing_rules_tried = 0;
  int fronts = 0;  // nodes of the assembly tree
  /// Rows of the largest front if nothing is delayed (the symbolic phase's prediction), and of
  /// the largest front the last factorize() assembled, its delayed columns included.
  int largest_front_predicted = 0;
  int largest_front = 0;
  std::int64_t nnz_l = 0;  // entries of L actually stored by the last factorize()
  int delayed_pivots = 0;  // columns passed up to a parent front, summed over fronts
  int two_by_two_pivots = 0;
  /// Pivots a root front took by Bunch-Kaufman's rule because none of its columns passed the
  /// threshold test (there is no parent to delay to): their growth is bounded by Bunch and
  /// Kaufman's constant instead of 1/u.
  int forced_pivots = 0;
  double flops = 0;  // of the last factorize()
  /// factorize() calls whose warm-started equilibration was abandoned for D = 1, since the
  /// last analyse() (LdltOptions::equilibration_warm_start).
  int cold_restarts = 0;
  /// The last analyse() kept the symbolic phase of the one before (same pattern).
  bool symbolic_reused = false;
};

class SparseLdlt {
 public:
  explicit SparseLdlt(LdltOptions options = {});
  ~SparseLdlt();
  SparseLdlt(SparseLdlt&&) noexcept;
  SparseLdlt& operator=(SparseLdlt&&) noexcept;

  /// The symbolic phase for an n x n matrix with the given triplets (0-based). Called again
  /// with the pattern it last analysed (analysed_with), it keeps that analysis (ordering, tree
  /// and workspace: LdltStats::symbolic_reused) and forgets only the factorization, so a chain
  /// of solves of one pattern pays for the symbolic phase once. The tree was chosen on the
  /// first matrix factorized after the analysis (its zero diagonals and couplings); it is valid
  /// for any values of the pattern.
  LdltStatus analyse(int n, std::span<const int> rows, std::span<const int> cols);
  /// Whether the last analyse() was of exactly this pattern (the same triplets in the same
  /// order).
  bool analysed_with(int n, std::span<const int> rows, std::span<const int> cols) const;
  /// Whether both last analysed the same pattern.
  bool same_pattern_as(const SparseLdlt& other) const;

  /// The numeric phase: values[k] belongs to triplet k of analyse().
  LdltStatus factorize(std::span<const double> values);

  /// Solves A X = B in place: B is n x nrhs, column-major with leading dimension ldb >= n.
  /// Only after a factorize() that returned kOk or kSingular.
  void solve(double* b, int nrhs, int ldb) const;

  /// Solves A x = b in place, then refines with the stored A until the relative residual
  /// ||A x - b||_inf / (||A||_inf ||x||_inf + ||b||_inf) is below tolerance or max_steps are
  /// done; returns that relative residual.
  double solve_refined(double* b, int max_steps = 3, double tolerance = 1e-14) const;

  /// y = A x with the values of the last factorize().
  void multiply(const double* x, double* y) const;

  const Inertia& inertia() const;
  const LdltStats& stats() const;
  const LdltOptions& options() const { return options_; }
  void set_pivot_tolerance(double u) { options_.pivot_tolerance = u; }

 private:
  struct Impl;
  LdltStatus factorize_pass(std::span<const double> values);
  LdltOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stride::linalg
