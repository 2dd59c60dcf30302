#include "stride/ad/sparsity.hpp"

#include <algorithm>
#include <stdexcept>

namespace stride::ad {
namespace {

bool differentiable_arg(Op op, int which) {
  if (op == Op::kSign) return false;
  if (op == Op::kIfPositive || op == Op::kIfNonNegative) return which != 0;
  return true;
}

void merge_into(std::vector<std::uint32_t>& dst, const std::vector<std::uint32_t>& src,
                std::vector<std::uint32_t>& scratch) {
  if (src.empty()) return;
  if (dst.empty()) {
    dst = src;
    return;
  }
  scratch.clear();
  std::set_union(dst.begin(), dst.end(), src.begin(), src.end(), std::back_inserter(scratch));
  dst.swap(scratch);
}

/// Forward dependency sets D(k) for the nodes flagged in `needed`, freed after their last use
/// so memory stays proportional to the live front of the tape.
std::vector<std::vector<std::uint32_t>> dependency_sets(const Tape& tape,
                                                        const std::vector<char>& needed,
                                                        const std::vector<char>& keep) {
  const auto nodes = tape.nodes();
  const std::size_t n = nodes.size();
  std::vector<std::size_t> last_use(n, 0);
  for (std::size_t k = tape.first_operation(); k < n; ++k) {
    if (!needed[k]) continue;
    const Node& nd = nodes[k];
    const int ar = arity(nd.op);
    const std::uint32_t args[3] = {nd.a, nd.b, nd.c};
    for (int i = 0; i < ar; ++i) last_use[args[i]] = k;
  }
  std::vector<std::vector<std::uint32_t>> sets(n);
  std::vector<std::uint32_t> scratch;
  for (std::size_t k = 0; k < tape.num_inputs(); ++k) sets[k] = {static_cast<std::uint32_t>(k)};
  for (std::size_t k = tape.first_operation(); k < n; ++k) {
    if (!needed[k]) continue;
    const Node& nd = nodes[k];
    const int ar = arity(nd.op);
    const std::uint32_t args[3] = {nd.a, nd.b, nd.c};
    for (int i = 0; i < ar; ++i) {
      if (differentiable_arg(nd.op, i)) merge_into(sets[k], sets[args[i]], scratch);
    }
    for (int i = 0; i < ar; ++i) {
      const std::uint32_t a = args[i];
      if (a >= tape.first_operation() && last_use[a] == k && !keep[a]) {
        std::vector<std::uint32_t>().swap(sets[a]);
      }
    }
  }
  return sets;
}

/// Marks nodes with a structurally non-zero adjoint: a differentiable path to an output.
std::vector<char> adjoint_live(const Tape& tape) {
  const auto nodes = tape.nodes();
  std::vector<char> live(nodes.size(), 0);
  for (auto o : tape.outputs()) live[o] = 1;
  for (std::size_t k = nodes.size(); k-- > tape.first_operation();) {
    if (!live[k]) continue;
    const Node& nd = nodes[k];
    const std::uint32_t args[3] = {nd.a, nd.b, nd.c};
    for (int i = 0; i < arity(nd.op); ++i) {
      if (differentiable_arg(nd.op, i)) live[args[i]] = 1;
    }
  }
  return live;
}

}  // namespace

bool SparsityPattern::contains(std::size_t i, std::size_t j) const { return find(i, j) >= 0; }

std::int64_t SparsityPattern::find(std::size_t i, std::size_t j) const {
  if (i >= rows) return -1;
  const auto b = col.begin() + row_begin[i];
  const auto e = col.begin() + row_begin[i + 1];
  const auto it = std::lower_bound(b, e, static_cast<std::uint32_t>(j));
  if (it == e || *it != j) return -1;
  return it - col.begin();
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> SparsityPattern::entries() const {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
  e.reserve(nnz());
  for (std::size_t i = 0; i < rows; ++i) {
    for (auto k = row_begin[i]; k < row_begin[i + 1]; ++k) {
      e.emplace_back(static_cast<std::uint32_t>(i), col[k]);
    }
  }
  return e;
}

SparsityPattern SparsityPattern::from_entries(
    std::size_t rows, std::size_t cols, std::vector<std::pair<std::uint32_t, std::uint32_t>> e) {
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  SparsityPattern p;
  p.rows = rows;
  p.cols = cols;
  p.row_begin.assign(rows + 1, 0);
  p.col.reserve(e.size());
  for (const auto& [i, j] : e) {
    if (i >= rows || j >= cols) throw std::out_of_range("SparsityPattern::from_entries");
    ++p.row_begin[i + 1];
    p.col.push_back(j);
  }
  for (std::size_t i = 0; i < rows; ++i) p.row_begin[i + 1] += p.row_begin[i];
  return p;
}

SparsityPattern jacobian_sparsity(const Tape& tape) {
  const auto nodes = tape.nodes();
  const std::size_t n = nodes.size();
  const auto outs = tape.outputs();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> entries;
  // Few outputs: one reverse reachability pass per output (a dense gradient row costs O(tape)
  // this way, where forward set propagation would cost O(n^2)). Many outputs: forward sets.
  if (outs.size() * n <= 50'000'000ull) {
    std::vector<std::uint32_t> mark(n, 0);
    for (std::size_t i = 0; i < outs.size(); ++i) {
      const auto stamp = static_cast<std::uint32_t>(i + 1);
      mark[outs[i]] = stamp;
      for (std::size_t k = n; k-- > 0;) {
        if (mark[k] != stamp) continue;
        const Node& nd = nodes[k];
        if (nd.op == Op::kInput) {
          entries.emplace_back(static_cast<std::uint32_t>(i), nd.a);
          continue;
        }
        const std::uint32_t args[3] = {nd.a, nd.b, nd.c};
        for (int a = 0; a < arity(nd.op); ++a) {
          if (differentiable_arg(nd.op, a)) mark[args[a]] = stamp;
        }
      }
    }
  } else {
    std::vector<char> needed = adjoint_live(tape);
    std::vector<char> keep(n, 0);
    for (auto o : outs) keep[o] = 1;
    const auto sets = dependency_sets(tape, needed, keep);
    for (std::size_t i = 0; i < outs.size(); ++i) {
      for (auto j : sets[outs[i]]) entries.emplace_back(static_cast<std::uint32_t>(i), j);
    }
  }
  return SparsityPattern::from_entries(outs.size(), tape.num_inputs(), std::move(entries));
}

SparsityPattern hessian_sparsity(const Tape& tape) {
  const auto nodes = tape.nodes();
  const std::size_t n = nodes.size();
  const std::vector<char> live = adjoint_live(tape);

  // Nodes whose dependency set is needed: arguments of live nonlinear operations, and
  // (transitively) the differentiable arguments of those.
  std::vector<char> needed(n, 0), keep(n, 0);
  for (std::size_t k = tape.first_operation(); k < n; ++k) {
    const Node& nd = nodes[k];
    if (!live[k] || is_piecewise_linear(nd.op)) continue;
    const std::uint32_t args[3] = {nd.a, nd.b, nd.c};
    for (int i = 0; i < arity(nd.op); ++i) needed[args[i]] = keep[args[i]] = 1;
  }
  for (std::size_t k = n; k-- > tape.first_operation();) {
    if (!needed[k]) continue;
    const Node& nd = nodes[k];
    const std::uint32_t args[3] = {nd.a, nd.b, nd.c};
    for (int i = 0; i < arity(nd.op); ++i) {
      if (differentiable_arg(nd.op, i)) needed[args[i]] = 1;
    }
  }
  // Keep the sets of nonlinear-op arguments until the interaction pass below reads them.
  const auto sets = dependency_sets(tape, needed, keep);

  std::vector<std::vector<std::uint32_t>> rows(tape.num_inputs());
  std::vector<std::size_t> deduped(tape.num_inputs(), 0);
  auto add_pairs = [&](const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
    for (auto i : a) {
      for (auto j : b) {
        const auto r = std::max(i, j), c = std::min(i, j);
        auto& row = rows[r];
        row.push_back(c);
        if (row.size() > 2 * deduped[r] + 64) {
          std::sort(row.begin(), row.end());
          row.erase(std::unique(row.begin(), row.end()), row.end());
          deduped[r] = row.size();
        }
      }
    }
  };
  std::vector<std::uint32_t> both, scratch;
  for (std::size_t k = tape.first_operation(); k < n; ++k) {
    const Node& nd = nodes[k];
    if (!live[k] || is_piecewise_linear(nd.op)) continue;
    switch (nd.op) {
      case Op::kMul:
      case Op::kAzMul:
        add_pairs(sets[nd.a], sets[nd.b]);
        break;
      case Op::kDiv:
        add_pairs(sets[nd.a], sets[nd.b]);
        add_pairs(sets[nd.b], sets[nd.b]);
        break;
      case Op::kPow:
      case Op::kAtan2:
        both = sets[nd.a];
        merge_into(both, sets[nd.b], scratch);
        add_pairs(both, both);
        break;
      default:  // unary nonlinear, and pow with a constant exponent
        add_pairs(sets[nd.a], sets[nd.a]);
        break;
    }
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> entries;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (auto c : rows[r]) entries.emplace_back(static_cast<std::uint32_t>(r), c);
  }
  return SparsityPattern::from_entries(tape.num_inputs(), tape.num_inputs(), std::move(entries));
}

SparsityPattern symmetric_from_lower(const SparsityPattern& lower) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
  e.reserve(2 * lower.nnz());
  for (const auto& [i, j] : lower.entries()) {
    e.emplace_back(i, j);
    e.emplace_back(j, i);
  }
  return SparsityPattern::from_entries(lower.rows, lower.cols, std::move(e));
}

}  // namespace stride::ad
