#include "stride/linalg/sparse_ldlt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "assembly_tree.hpp"
#include "front_factor.hpp"

namespace stride::linalg {

namespace {
// LdltOptions::pairing_search's rules: the largest coupling and four fill ratios, each a
// different trade between the coupling of a 2x2 pivot and the fill of its couple.
constexpr double kPairingSearchRatios[] = {0.0, 0.05, 0.1, 0.3, 1.0};
}  // namespace

std::string_view ldlt_status_name(LdltStatus status) {
  switch (status) {
    case LdltStatus::kOk:
      return "ok";
    case LdltStatus::kSingular:
      return "singular";
    case LdltStatus::kNotFinite:
      return "not finite";
    case LdltStatus::kBadPattern:
      return "bad pattern";
    case LdltStatus::kNotAnalysed:
      return "not analysed";
    case LdltStatus::kBadOptions:
      return "bad options";
  }
  return "unknown";
}

namespace {

/// "name = value: allowed <what>", or empty when `ok`.
std::string range_error(bool ok, const char* name, double value, const char* allowed) {
  if (ok) return {};
  std::ostringstream os;
  os << "LdltOptions::" << name << " = " << value << ": allowed " << allowed;
  return os.str();
}

}  // namespace

std::string ldlt_options_error(const LdltOptions& o) {
  // NaN fails every comparison below, so it is refused too.
  for (std::string message : {
           range_error(o.pivot_tolerance >= 0 && o.pivot_tolerance <= 0.5, "pivot_tolerance",
                       o.pivot_tolerance, "[0, 0.5]"),
           range_error(o.zero_pivot_tolerance >= 0 && o.zero_pivot_tolerance < 1,
                       "zero_pivot_tolerance", o.zero_pivot_tolerance, "[0, 1)"),
           range_error(o.amalgamation >= 1, "amalgamation", o.amalgamation, "an integer >= 1"),
           range_error(o.pairing_fill_ratio >= 0 && o.pairing_fill_ratio <= 1, "pairing_fill_ratio",
                       o.pairing_fill_ratio, "[0, 1]"),
           range_error(o.pairing_search_gain >= 0 && o.pairing_search_gain <= 1,
                       "pairing_search_gain", o.pairing_search_gain, "[0, 1]"),
           range_error(o.equilibration_sweeps >= 0, "equilibration_sweeps", o.equilibration_sweeps,
                       "an integer >= 0"),
           range_error(o.equilibration_tolerance >= 1 && std::isfinite(o.equilibration_tolerance),
                       "equilibration_tolerance", o.equilibration_tolerance,
                       "a finite number >= 1"),
           range_error(o.cold_restart_delays >= 0 && std::isfinite(o.cold_restart_delays),
                       "cold_restart_delays", o.cold_restart_delays, "a finite number >= 0"),
       }) {
    if (!message.empty()) return message;
  }
  return {};
}

/// The multifrontal numeric phase. Fronts are visited in the tree's postorder, so the
/// contribution blocks of a front's children are the top entries of a stack when it is
/// assembled. Everything here is sized on the first factorize() and reused after.
struct SparseLdlt::Impl {
  // The pattern as analyse() got it: the tree is built from it at the first factorize(), and a
  // later analyse() of the same pattern keeps the tree (SparseLdlt::analysed_with).
  std::vector<int> pattern_rows, pattern_cols;
  detail::AssemblyTree tree;
  std::size_t triplets = 0;
  bool analysed = false;
  bool tree_built = false;
  bool factorized = false;

  // The assembled lower triangle (tree.entry_* order) and each new column's largest entry.
  std::vector<double> values;
  std::vector<double> column_norm;
  // Symmetric equilibration D (by new index): the fronts hold D A D, whose rows all have an
  // infinity norm near 1. Empty when LdltOptions::equilibrate is off.
  std::vector<double> scale;
  std::vector<double> scaled_values;
  std::vector<double> row_norm, sweep_factor;  // equilibrate()'s work

  void equilibrate(int max_sweeps, double tolerance, bool warm_start);

  // Factors, front by front: the front's indices in pivot order (eliminated first), the L panel
  // (all m rows of each eliminated column), and one Pivot per eliminated column. Each front is
  // assembled and factorized in place at the panel's end, so its L columns need no copy; the
  // panel only grows (its size is a capacity: panel_ptr marks what is in use), because growing
  // a vector value-initializes, and zeroing memory that is overwritten at once cost ~5 %.
  std::vector<int> factor_index_ptr, factor_index;
  std::vector<std::size_t> panel_ptr;
  std::vector<double> panel;
  std::vector<int> eliminated;  // per front
  std::vector<detail::Pivot> pivots;

  // Contribution blocks waiting for their parent: values (dense m x m) and indices; the first
  // `delayed` indices are columns that must still be eliminated.
  struct Block {
    std::size_t value_offset;
    std::size_t index_offset;
    int m;
    int delayed;
  };
  std::vector<Block> stack;
  std::vector<double> stack_values;
  std::vector<int> stack_indices;

  std::vector<int> front_index;
  std::vector<double> front_threshold;
  std::vector<int> local;  // global -> position in the current front, -1 elsewhere
  std::vector<double> work;
  mutable std::vector<double> solve_work;  // solve() is const but not reentrant

  Inertia inertia;
  LdltStats stats;
  int delay_limit = 0;  // of this pass (factorize())
  bool delay_limit_hit = false;

  void build_tree(const LdltOptions& options, std::span<const double> values);
  void reserve_for_tree();
  void forget_factorization();
};

/// Back to the state of a fresh analysis of the same pattern, the tree and the workspace kept:
/// the next factorize() starts its equilibration from D = 1, as the first one does.
void SparseLdlt::Impl::forget_factorization() {
  factorized = false;
  scale.clear();
  inertia = {};
  stats.nnz_l = 0;
  stats.delayed_pivots = 0;
  stats.two_by_two_pivots = 0;
  stats.forced_pivots = 0;
  stats.flops = 0;
  stats.cold_restarts = 0;
}

/// Sizes the panel, the stack and the index and pivot lists for a factorization that delays
/// nothing, a quarter more for delays: grown front by front instead, the first factorization
/// reallocated and copied them ~25 times and took page faults on each new block, which made
/// the symbolic phase of a small matrix cost as much as 40 factorizations (N = 50 PRR).
void SparseLdlt::Impl::reserve_for_tree() {
  const detail::AssemblyTree& t = tree;
  std::size_t panel_size = 0, panel_peak = 0, stack_size = 0, stack_peak = 0, indices = 0;
  std::vector<std::size_t> block;  // the stack's contribution block sizes
  for (int f = 0; f < t.fronts(); ++f) {
    const std::size_t c = t.columns(f), m = c + t.row_count(f);
    for (int k = 0; k < t.children[f]; ++k) {
      stack_size -= block.back();
      block.pop_back();
    }
    panel_peak = std::max(panel_peak, panel_size + m * m);
    panel_size += m * c;
    indices += m;
    if (t.parent[f] != -1) {
      block.push_back((m - c) * (m - c));
      stack_size += block.back();
      stack_peak = std::max(stack_peak, stack_size);
    }
  }
  panel.resize(panel_peak + panel_peak / 4);
  stack_values.resize(stack_peak + stack_peak / 4);
  factor_index.reserve(indices + indices / 4);
  pivots.reserve(static_cast<std::size_t>(t.n));
}

SparseLdlt::SparseLdlt(LdltOptions options) : options_(options), impl_(std::make_unique<Impl>()) {}
SparseLdlt::~SparseLdlt() = default;
SparseLdlt::SparseLdlt(SparseLdlt&&) noexcept = default;
SparseLdlt& SparseLdlt::operator=(SparseLdlt&&) noexcept = default;

bool SparseLdlt::analysed_with(int n, std::span<const int> rows, std::span<const int> cols) const {
  const Impl& s = *impl_;
  return s.analysed && s.tree.n == n && std::ranges::equal(rows, s.pattern_rows) &&
         std::ranges::equal(cols, s.pattern_cols);
}

bool SparseLdlt::same_pattern_as(const SparseLdlt& other) const {
  const Impl& o = *other.impl_;
  return o.analysed && analysed_with(o.tree.n, o.pattern_rows, o.pattern_cols);
}

LdltStatus SparseLdlt::analyse(int n, std::span<const int> rows, std::span<const int> cols) {
  Impl& s = *impl_;
  if (analysed_with(n, rows, cols)) {
    if (!ldlt_options_error(options_).empty()) return LdltStatus::kBadOptions;
    s.forget_factorization();
    s.stats.symbolic_reused = true;
    return LdltStatus::kOk;
  }
  s = Impl{};
  if (!ldlt_options_error(options_).empty()) return LdltStatus::kBadOptions;
  if (n < 0 || rows.size() != cols.size()) return LdltStatus::kBadPattern;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] < 0 || rows[k] >= n || cols[k] < 0 || cols[k] >= n) return LdltStatus::kBadPattern;
  }
  s.pattern_rows.assign(rows.begin(), rows.end());
  s.pattern_cols.assign(cols.begin(), cols.end());
  s.tree.n = n;
  s.triplets = rows.size();
  s.analysed = true;
  s.stats.n = n;
  return LdltStatus::kOk;
}

/// The rest of the symbolic phase, at the first factorize(): the values tell which diagonals
/// are zero.
void SparseLdlt::Impl::build_tree(const LdltOptions& options, std::span<const double> values) {
  Impl& s = *this;
  const int n = s.tree.n;
  // Pairing rules to try (LdltOptions::pairing_search): pairing_fill_ratio's tree, unless
  // another predicts less than pairing_search_gain times its flops. Without zero diagonals there
  // is nothing to pair.
  std::vector<double> rules;
  detail::Couplings couplings;
  if (options.pair_zero_diagonals) {
    couplings = detail::couplings(n, s.pattern_rows, s.pattern_cols, values);
    if (couplings.any_zero_diagonal()) {
      rules.push_back(options.pairing_fill_ratio);
      if (options.pairing_search) {
        for (const double r : kPairingSearchRatios) {
          if (r != options.pairing_fill_ratio) rules.push_back(r);
        }
      }
    }
  }
  std::vector<detail::Pairing> pairings;
  std::vector<double> pairing_rule;
  for (const double rule : rules) {
    detail::Pairing pairing = detail::pair_zero_diagonals(couplings, rule);
    const bool repeated = std::any_of(pairings.begin(), pairings.end(),
                                      [&](const auto& p) { return p.partner == pairing.partner; });
    if (repeated) continue;
    pairings.push_back(std::move(pairing));
    pairing_rule.push_back(rule);
  }
  int chosen = 0;
  s.tree = detail::build_assembly_tree(n, s.pattern_rows, s.pattern_cols, pairings,
                                       std::max(1, options.amalgamation),
                                       options.pairing_search_gain, &chosen);
  s.stats.pairing_rules_tried = static_cast<int>(pairings.size());
  s.stats.pairing_fill_ratio = pairings.empty() ? 0 : pairing_rule[chosen];
  detail::map_entries(s.tree, s.pattern_rows, s.pattern_cols);
  s.tree_built = true;
  s.values.assign(s.tree.entry_new_row.size(), 0.0);
  s.reserve_for_tree();
  s.column_norm.assign(n, 0.0);
  s.local.assign(n, -1);
  s.stats.nnz_a = static_cast<std::int64_t>(s.values.size());
  s.stats.nnz_l_predicted = s.tree.nnz_l_predicted;
  s.stats.flops_predicted = s.tree.flops_predicted;
  s.stats.fronts = s.tree.fronts();
  for (int f = 0; f < s.tree.fronts(); ++f) {
    s.stats.largest_front_predicted =
        std::max(s.stats.largest_front_predicted, s.tree.columns(f) + s.tree.row_count(f));
  }
}

namespace {

bool all_finite(std::span<const double> v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

/// to[e] = from[e] * factor[row] * factor[col] (no factor: a copy; no `to`: nothing stored),
/// and each row's largest |to| in row_norm. Column by column, with the column's own maximum in
/// a register: updating it in memory entry after entry is a chain of store-to-load latencies,
/// which made this pass cost as much as a tenth of a factorization.
void scale_and_measure(const detail::AssemblyTree& t, const double* factor, const double* from,
                       double* to, std::vector<double>& row_norm) {
  std::fill(row_norm.begin(), row_norm.end(), 0.0);
  for (int c = 0; c < t.n; ++c) {
    const double fc = factor ? factor[c] : 1.0;
    double column_max = row_norm[c];
    for (int e = t.entry_col_ptr[c]; e < t.entry_col_ptr[c + 1]; ++e) {
      const int r = t.entry_new_row[e];
      const double v = factor ? from[e] * factor[r] * fc : from[e];
      if (to) to[e] = v;
      const double a = std::fabs(v);
      column_max = std::max(column_max, a);
      if (r != c) row_norm[r] = std::max(row_norm[r], a);
    }
    row_norm[c] = column_max;
  }
}

/// Makes v at least `size` long; it never shrinks, so after the first factorizations this does
/// nothing.
void grow(std::vector<double>& v, std::size_t size) {
  if (v.size() < size) v.resize(size + size / 4);
}

}  // namespace

/// Ruiz's iteration: D <- D / sqrt(row norms of D A D), until every row norm is within a factor
/// 2 of 1 or max_sweeps are done, from D = 1 (or, `warm_start`, from the previous
/// factorization's D: fewer sweeps, on by default, guarded as LdltOptions::
/// equilibration_warm_start says). Rows that are entirely zero keep their factor.
void SparseLdlt::Impl::equilibrate(int max_sweeps, double tolerance, bool warm_start) {
  const detail::AssemblyTree& t = tree;
  const int n = t.n;
  if (static_cast<int>(scale.size()) != n || !warm_start) scale.assign(n, 1.0);
  scaled_values.resize(values.size());
  row_norm.resize(n);  // scale_and_measure() zeroes it
  // The current D A D and its row norms, in one pass; then each sweep rescales in one pass.
  auto rescale = [&](const double* factor, const double* from) {
    scale_and_measure(t, factor, from, scaled_values.data(), row_norm);
  };
  rescale(scale.data(), values.data());
  sweep_factor.resize(n);
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    bool balanced = true;
    for (int i = 0; i < n; ++i) {
      const double norm = row_norm[i];
      if (norm == 0) {
        sweep_factor[i] = 1;
        continue;
      }
      if (norm * tolerance < 1 || norm > tolerance) balanced = false;
      sweep_factor[i] = 1 / std::sqrt(norm);
      scale[i] *= sweep_factor[i];
    }
    if (balanced) {
      // This sweep's factors were not applied to scaled_values: take them back out of D.
      for (int i = 0; i < n; ++i) scale[i] /= sweep_factor[i];
      break;
    }
    rescale(sweep_factor.data(), scaled_values.data());
  }
}

LdltStatus SparseLdlt::factorize(std::span<const double> values) {
  Impl& s = *impl_;
  // A warm-started D that lets the delays run past n/2 has drifted (see
  // LdltOptions::equilibration_warm_start): the pass stops there and is redone from D = 1.
  const bool guarded = options_.equilibrate && options_.equilibration_warm_start;
  s.delay_limit = guarded ? std::max(16, static_cast<int>(options_.cold_restart_delays * s.stats.n))
                          : std::numeric_limits<int>::max();
  s.delay_limit_hit = false;
  LdltStatus status = factorize_pass(values);
  if (s.delay_limit_hit) {
    s.scale.assign(s.tree.n, 1.0);
    s.delay_limit = std::numeric_limits<int>::max();
    s.delay_limit_hit = false;
    ++s.stats.cold_restarts;
    status = factorize_pass(values);
  }
  return status;
}

LdltStatus SparseLdlt::factorize_pass(std::span<const double> values) {
  Impl& s = *impl_;
  s.factorized = false;
  if (!s.analysed || values.size() != s.triplets) return LdltStatus::kNotAnalysed;
  if (!ldlt_options_error(options_).empty()) return LdltStatus::kBadOptions;
  if (!all_finite(values)) return LdltStatus::kNotFinite;
  if (!s.tree_built) s.build_tree(options_, values);
  const detail::AssemblyTree& t = s.tree;

  std::fill(s.values.begin(), s.values.end(), 0.0);
  for (std::size_t k = 0; k < values.size(); ++k) s.values[t.entry_of_triplet[k]] += values[k];
  // Finite duplicates can sum to infinity.
  if (!all_finite(s.values)) return LdltStatus::kNotFinite;
  const std::vector<double>* assembled = &s.values;
  if (options_.equilibrate) {
    // equilibrate() leaves the row norms of the matrix it scaled in row_norm: those are the
    // column norms the zero-pivot test needs.
    s.equilibrate(options_.equilibration_sweeps, options_.equilibration_tolerance,
                  options_.equilibration_warm_start);
    // A warm-started D fitted to a matrix of very different magnitude can overflow D A D:
    // start again from D = 1; a matrix whose cold scaling overflows too is refused.
    if (!all_finite(s.scaled_values) || !all_finite(s.scale)) {
      s.equilibrate(options_.equilibration_sweeps, options_.equilibration_tolerance, false);
      if (!all_finite(s.scaled_values) || !all_finite(s.scale)) return LdltStatus::kNotFinite;
    }
    assembled = &s.scaled_values;
    s.column_norm.swap(s.row_norm);
  } else {
    scale_and_measure(t, nullptr, s.values.data(), nullptr, s.column_norm);
  }

  const int fronts = t.fronts();
  s.factor_index_ptr.assign(fronts + 1, 0);
  s.factor_index.clear();
  s.panel_ptr.assign(fronts + 1, 0);
  s.eliminated.assign(fronts, 0);
  s.pivots.clear();
  s.stack.clear();
  std::size_t stack_top = 0;  // stack_values in use; like the panel, its size is a capacity
  s.stack_indices.clear();
  s.inertia = {};
  s.stats.nnz_l = 0;
  s.stats.largest_front = 0;
  s.stats.delayed_pivots = 0;
  s.stats.two_by_two_pivots = 0;
  s.stats.forced_pivots = 0;
  s.stats.flops = 0;

  for (int f = 0; f < fronts; ++f) {
    const int own = t.columns(f), nrows = t.row_count(f);
    const int n_children = t.children[f];
    const std::size_t first_child = s.stack.size() - n_children;
    int delayed_in = 0;
    for (std::size_t c = first_child; c < s.stack.size(); ++c) delayed_in += s.stack[c].delayed;
    const int fully_summed = own + delayed_in;
    const int m = fully_summed + nrows;

    // Indices: own columns, then the children's delayed columns, then the rows.
    s.front_index.resize(m);
    for (int i = 0; i < own; ++i) s.front_index[i] = t.begin[f] + i;
    {
      int at = own;
      for (std::size_t c = first_child; c < s.stack.size(); ++c) {
        const Impl::Block& b = s.stack[c];
        for (int i = 0; i < b.delayed; ++i)
          s.front_index[at++] = s.stack_indices[b.index_offset + i];
      }
    }
    for (int i = 0; i < nrows; ++i) s.front_index[fully_summed + i] = t.rows[t.rows_ptr[f] + i];
    for (int i = 0; i < m; ++i) s.local[s.front_index[i]] = i;

    // Assemble: the original entries, then each child's contribution block (extend-add).
    const std::size_t ld = static_cast<std::size_t>(m);
    const std::size_t panel_at = s.panel_ptr[f];
    grow(s.panel, panel_at + ld * ld);
    double* a = s.panel.data() + panel_at;
    for (int j = 0; j < m; ++j) std::fill(a + j * ld + j, a + (j + 1) * ld, 0.0);
    for (int e = t.entry_ptr[f]; e < t.entry_ptr[f + 1]; ++e) {
      int r = t.entry_local_row[e];
      if (r >= own) r += delayed_in;
      a[r + t.entry_local_col[e] * ld] += (*assembled)[e];
    }
    for (std::size_t c = first_child; c < s.stack.size(); ++c) {
      const Impl::Block& b = s.stack[c];
      const double* cb = s.stack_values.data() + b.value_offset;
      const int* ci = s.stack_indices.data() + b.index_offset;
      for (int jj = 0; jj < b.m; ++jj) {
        const int lj = s.local[ci[jj]];
        for (int ii = jj; ii < b.m; ++ii) {
          const int li = s.local[ci[ii]];
          const double v = cb[ii + static_cast<std::size_t>(jj) * b.m];
          if (li >= lj) {
            a[li + lj * ld] += v;
          } else {
            a[lj + li * ld] += v;
          }
        }
      }
    }
    for (int i = 0; i < m; ++i) s.local[s.front_index[i]] = -1;
    if (n_children > 0) {
      stack_top = s.stack[first_child].value_offset;
      s.stack_indices.resize(s.stack[first_child].index_offset);
      s.stack.resize(first_child);
    }

    s.front_threshold.resize(fully_summed);
    for (int i = 0; i < fully_summed; ++i) {
      s.front_threshold[i] = options_.zero_pivot_tolerance * s.column_norm[s.front_index[i]];
    }
    const std::size_t work_size =
        2 * ld + static_cast<std::size_t>(fully_summed) * (m - fully_summed);
    if (s.work.size() < work_size) s.work.resize(work_size);
    const bool root = t.parent[f] == -1;
    const detail::FrontCounts counts = detail::factor_front(
        {a, m, m, fully_summed, s.front_index.data(), s.front_threshold.data()},
        options_.pivot_tolerance, root, s.pivots, s.work.data());
    const int np = counts.eliminated;
    s.inertia.positive += counts.positive;
    s.inertia.negative += counts.negative;
    s.inertia.zero += counts.zero;
    s.stats.two_by_two_pivots += counts.two_by_two;
    s.stats.forced_pivots += counts.forced;
    s.stats.flops += counts.flops;
    s.stats.delayed_pivots += fully_summed - np;
    s.stats.largest_front = std::max(s.stats.largest_front, m);
    if (counts.not_finite) return LdltStatus::kNotFinite;  // s.factorized stays false
    if (s.stats.delayed_pivots > s.delay_limit) {
      s.delay_limit_hit = true;
      return LdltStatus::kOk;  // factorize() starts again from D = 1
    }

    // Keep the factors: indices in pivot order and the L panel.
    s.eliminated[f] = np;
    s.factor_index.insert(s.factor_index.end(), s.front_index.begin(), s.front_index.end());
    s.factor_index_ptr[f + 1] = static_cast<int>(s.factor_index.size());
    s.panel_ptr[f + 1] = panel_at + static_cast<std::size_t>(m) * np;
    for (int j = 0; j < np; ++j) s.stats.nnz_l += m - j - 1;

    // Pass the rest up: the contribution block and the delayed columns.
    if (!root) {
      const int mc = m - np;
      Impl::Block b{stack_top, s.stack_indices.size(), mc, fully_summed - np};
      stack_top += static_cast<std::size_t>(mc) * mc;
      grow(s.stack_values, stack_top);
      double* cb = s.stack_values.data() + b.value_offset;
      for (int j = 0; j < mc; ++j) {
        std::copy(a + (np + j) + (np + j) * ld, a + (np + j + 1) * ld,
                  cb + j + static_cast<std::size_t>(j) * mc);
      }
      s.stack_indices.insert(s.stack_indices.end(), s.front_index.begin() + np,
                             s.front_index.end());
      s.stack.push_back(b);
    }
  }
  s.factorized = true;
  return s.inertia.zero > 0 ? LdltStatus::kSingular : LdltStatus::kOk;
}

void SparseLdlt::solve(double* b, int nrhs, int ldb) const {
  const Impl& s = *impl_;
  if (!s.factorized) return;
  const detail::AssemblyTree& t = s.tree;
  const int n = t.n;
  std::vector<double>& w = s.solve_work;
  w.resize(n);
  for (int r = 0; r < nrhs; ++r) {
    double* x = b + static_cast<std::size_t>(r) * ldb;
    if (s.scale.empty()) {
      for (int k = 0; k < n; ++k) w[k] = x[t.perm[k]];
    } else {
      for (int k = 0; k < n; ++k) w[k] = x[t.perm[k]] * s.scale[k];
    }
    // L y = b
    for (int f = 0; f < t.fronts(); ++f) {
      const int* idx = s.factor_index.data() + s.factor_index_ptr[f];
      const int m = s.factor_index_ptr[f + 1] - s.factor_index_ptr[f];
      const double* l = s.panel.data() + s.panel_ptr[f];
      for (int j = 0; j < s.eliminated[f]; ++j) {
        const double yj = w[idx[j]];
        if (yj == 0) continue;
        const double* lj = l + static_cast<std::size_t>(j) * m;
        for (int i = j + 1; i < m; ++i) w[idx[i]] -= lj[i] * yj;
      }
    }
    // D z = y, pivot by pivot in elimination order.
    {
      std::size_t q = 0;
      for (int f = 0; f < t.fronts(); ++f) {
        const int* idx = s.factor_index.data() + s.factor_index_ptr[f];
        for (int j = 0; j < s.eliminated[f]; ++j, ++q) {
          const detail::Pivot& p = s.pivots[q];
          switch (p.kind) {
            case detail::Pivot::kOne:
              w[idx[j]] *= p.inv11;
              break;
            case detail::Pivot::kZero:
              w[idx[j]] = 0;
              break;
            case detail::Pivot::kFirstOfTwo: {
              const double y0 = w[idx[j]], y1 = w[idx[j + 1]];
              w[idx[j]] = p.inv11 * y0 + p.inv21 * y1;
              w[idx[j + 1]] = p.inv21 * y0 + p.inv22 * y1;
              break;
            }
            case detail::Pivot::kSecondOfTwo:
              break;
          }
        }
      }
    }
    // Lᵀ x = z
    for (int f = t.fronts() - 1; f >= 0; --f) {
      const int* idx = s.factor_index.data() + s.factor_index_ptr[f];
      const int m = s.factor_index_ptr[f + 1] - s.factor_index_ptr[f];
      const double* l = s.panel.data() + s.panel_ptr[f];
      for (int j = s.eliminated[f] - 1; j >= 0; --j) {
        const double* lj = l + static_cast<std::size_t>(j) * m;
        double sum = w[idx[j]];
        for (int i = j + 1; i < m; ++i) sum -= lj[i] * w[idx[i]];
        w[idx[j]] = sum;
      }
    }
    if (s.scale.empty()) {
      for (int k = 0; k < n; ++k) x[t.perm[k]] = w[k];
    } else {
      for (int k = 0; k < n; ++k) x[t.perm[k]] = w[k] * s.scale[k];
    }
  }
}

void SparseLdlt::multiply(const double* x, double* y) const {
  const Impl& s = *impl_;
  const detail::AssemblyTree& t = s.tree;
  std::fill(y, y + t.n, 0.0);
  for (std::size_t e = 0; e < s.values.size(); ++e) {
    const int r = t.perm[t.entry_new_row[e]], c = t.perm[t.entry_new_col[e]];
    y[r] += s.values[e] * x[c];
    if (r != c) y[c] += s.values[e] * x[r];
  }
}

double SparseLdlt::solve_refined(double* b, int max_steps, double tolerance) const {
  const Impl& s = *impl_;
  const int n = s.tree.n;
  if (!s.factorized || n == 0) return 0;
  double a_norm = 0;
  {
    std::vector<double> row_sum(n, 0.0);
    for (std::size_t e = 0; e < s.values.size(); ++e) {
      const int r = s.tree.entry_new_row[e], c = s.tree.entry_new_col[e];
      row_sum[r] += std::fabs(s.values[e]);
      if (r != c) row_sum[c] += std::fabs(s.values[e]);
    }
    for (const double v : row_sum) a_norm = std::max(a_norm, v);
  }
  const std::vector<double> rhs(b, b + n);
  std::vector<double> ax(n), r(n);
  solve(b, 1, n);
  auto inf_norm = [](const std::vector<double>& v) {
    double m = 0;
    for (const double x : v) m = std::max(m, std::fabs(x));
    return m;
  };
  const double b_norm = inf_norm(rhs);
  double residual = 0;
  for (int step = 0;; ++step) {
    multiply(b, ax.data());
    for (int i = 0; i < n; ++i) r[i] = rhs[i] - ax[i];
    double x_norm = 0;
    for (int i = 0; i < n; ++i) x_norm = std::max(x_norm, std::fabs(b[i]));
    const double denominator = a_norm * x_norm + b_norm;
    residual = denominator > 0 ? inf_norm(r) / denominator : 0;
    if (residual <= tolerance || step >= max_steps) break;
    solve(r.data(), 1, n);
    for (int i = 0; i < n; ++i) b[i] += r[i];
  }
  return residual;
}

const Inertia& SparseLdlt::inertia() const { return impl_->inertia; }
const LdltStats& SparseLdlt::stats() const { return impl_->stats; }

}  // namespace stride::linalg
