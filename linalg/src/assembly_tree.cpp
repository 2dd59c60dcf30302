#include "assembly_tree.hpp"

#include <amd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace stride::linalg::detail {

namespace {

/// An undirected graph without self loops in compressed columns: the neighbours of j are
/// adj[ptr[j] .. ptr[j + 1]), sorted, each once.
struct Graph {
  std::vector<int> ptr;
  std::vector<int> adj;
};

Graph symmetric_graph(int n, std::span<const int> rows, std::span<const int> cols) {
  Graph g;
  g.ptr.assign(n + 1, 0);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] == cols[k]) continue;
    ++g.ptr[rows[k] + 1];
    ++g.ptr[cols[k] + 1];
  }
  std::partial_sum(g.ptr.begin(), g.ptr.end(), g.ptr.begin());
  g.adj.resize(g.ptr[n]);
  std::vector<int> next(g.ptr.begin(), g.ptr.end() - 1);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] == cols[k]) continue;
    g.adj[next[cols[k]]++] = rows[k];
    g.adj[next[rows[k]]++] = cols[k];
  }
  // Sort and drop repeats (both triangles given, or duplicates), compacting in place.
  int out = 0;
  for (int j = 0; j < n; ++j) {
    const int b = g.ptr[j], e = g.ptr[j + 1];
    std::sort(g.adj.begin() + b, g.adj.begin() + e);
    g.ptr[j] = out;
    for (int p = b; p < e; ++p) {
      if (p > b && g.adj[p] == g.adj[p - 1]) continue;
      g.adj[out++] = g.adj[p];
    }
  }
  g.ptr[n] = out;
  g.adj.resize(out);
  return g;
}

std::vector<int> amd_ordering(int n, const Graph& g) {
  std::vector<int> p(n);
  if (g.adj.empty()) {  // no off-diagonal entries: any order is as good (AMD refuses a null Ai)
    std::iota(p.begin(), p.end(), 0);
    return p;
  }
  double control[AMD_CONTROL];
  double info[AMD_INFO];
  amd_defaults(control);
  const int status = amd_order(n, g.ptr.data(), g.adj.data(), p.data(), control, info);
  if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED) {
    throw std::runtime_error("linalg: AMD ordering failed (status " + std::to_string(status) + ")");
  }
  return p;
}

/// The neighbours of each new index k that come before it: upper[k] in compressed form.
Graph earlier_neighbours(int n, const Graph& g, const std::vector<int>& inv) {
  Graph u;
  u.ptr.assign(n + 1, 0);
  for (int j = 0; j < n; ++j) {
    for (int p = g.ptr[j]; p < g.ptr[j + 1]; ++p) {
      if (inv[g.adj[p]] < inv[j]) ++u.ptr[inv[j] + 1];
    }
  }
  std::partial_sum(u.ptr.begin(), u.ptr.end(), u.ptr.begin());
  u.adj.resize(u.ptr[n]);
  std::vector<int> next(u.ptr.begin(), u.ptr.end() - 1);
  for (int j = 0; j < n; ++j) {
    for (int p = g.ptr[j]; p < g.ptr[j + 1]; ++p) {
      if (inv[g.adj[p]] < inv[j]) u.adj[next[inv[j]]++] = inv[g.adj[p]];
    }
  }
  return u;
}

/// Liu's algorithm with path compression; parent -1 for a root.
std::vector<int> elimination_tree(int n, const Graph& upper) {
  std::vector<int> parent(n, -1), ancestor(n, -1);
  for (int k = 0; k < n; ++k) {
    for (int p = upper.ptr[k]; p < upper.ptr[k + 1]; ++p) {
      int i = upper.adj[p];
      while (i != -1 && i < k) {
        const int next = ancestor[i];
        ancestor[i] = k;
        if (next == -1) parent[i] = k;
        i = next;
      }
    }
  }
  return parent;
}

/// A postorder of a forest given by parents: children before parents, each subtree
/// contiguous, children visited in increasing order. Returns order[k] = node.
std::vector<int> postorder(const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> head(n, -1), next(n, -1);
  for (int j = n - 1; j >= 0; --j) {  // reverse, so each child list is increasing
    if (parent[j] == -1) continue;
    next[j] = head[parent[j]];
    head[parent[j]] = j;
  }
  std::vector<int> order;
  order.reserve(n);
  std::vector<int> stack;
  for (int root = 0; root < n; ++root) {
    if (parent[root] != -1) continue;
    stack.push_back(root);
    while (!stack.empty()) {
      const int top = stack.back();
      const int child = head[top];
      if (child == -1) {
        order.push_back(top);
        stack.pop_back();
      } else {
        head[top] = next[child];
        stack.push_back(child);
      }
    }
  }
  return order;
}

/// The permutation that sorts items by (major, minor), both in [0, n): two stable counting
/// sorts, minor then major, in O(items + n). A comparison sort of the triplets was a third of the
/// symbolic phase.
std::vector<int> order_by_pair(int n, const std::vector<int>& major,
                               const std::vector<int>& minor) {
  const std::size_t items = major.size();
  std::vector<int> count(static_cast<std::size_t>(n) + 1), by_minor(items), order(items);
  for (const int b : minor) ++count[b + 1];
  std::partial_sum(count.begin(), count.end(), count.begin());
  for (std::size_t k = 0; k < items; ++k) by_minor[count[minor[k]]++] = static_cast<int>(k);
  std::fill(count.begin(), count.end(), 0);
  for (const int a : major) ++count[a + 1];
  std::partial_sum(count.begin(), count.end(), count.begin());
  for (const int k : by_minor) order[count[major[k]]++] = k;
  return order;
}

std::vector<int> inverse(const std::vector<int>& p) {
  std::vector<int> inv(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) inv[p[k]] = static_cast<int>(k);
  return inv;
}

/// AMD on the graph in which each paired couple is one node; a couple comes out as its
/// nonzero-diagonal column first, then its zero-diagonal partner, which then has a pivot.
std::vector<int> paired_amd_ordering(int n, const Graph& g, std::span<const int> partner,
                                     const std::vector<char>& zero_diagonal) {
  std::vector<int> node_of(n), first_of;
  for (int j = 0; j < n; ++j) {
    if (partner[j] >= 0 && partner[j] < j) {
      node_of[j] = node_of[partner[j]];
    } else {
      node_of[j] = static_cast<int>(first_of.size());
      first_of.push_back(j);
    }
  }
  const int nodes = static_cast<int>(first_of.size());
  std::vector<int> rows, cols;
  for (int j = 0; j < n; ++j) {
    for (int p = g.ptr[j]; p < g.ptr[j + 1]; ++p) {
      if (node_of[g.adj[p]] != node_of[j]) {
        rows.push_back(node_of[g.adj[p]]);
        cols.push_back(node_of[j]);
      }
    }
  }
  const std::vector<int> node_order = amd_ordering(nodes, symmetric_graph(nodes, rows, cols));
  std::vector<int> order;
  order.reserve(n);
  for (const int node : node_order) {
    const int j = first_of[node];
    if (partner[j] < 0) {
      order.push_back(j);
    } else {
      const int zero = zero_diagonal[j] ? j : partner[j];
      order.push_back(partner[zero]);
      order.push_back(zero);
    }
  }
  return order;
}

}  // namespace

Couplings couplings(int n, std::span<const int> rows, std::span<const int> cols,
                    std::span<const double> values) {
  std::vector<double> diagonal(n, 0.0), largest(n, 0.0);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] == cols[k]) diagonal[rows[k]] += values[k];
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double a = std::fabs(values[k]);
    largest[rows[k]] = std::max(largest[rows[k]], a);
    largest[cols[k]] = std::max(largest[cols[k]], a);
  }
  Couplings c;
  c.zero_diagonal.resize(n);
  for (int j = 0; j < n; ++j) {
    c.zero_diagonal[j] =
        std::fabs(diagonal[j]) <= std::numeric_limits<double>::epsilon() * largest[j];
  }
  // Off-diagonal values by (column, row), repeats summed: the candidates of each column.
  std::vector<int> column, row;
  std::vector<double> value;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] == cols[k]) continue;
    column.insert(column.end(), {cols[k], rows[k]});
    row.insert(row.end(), {rows[k], cols[k]});
    value.insert(value.end(), {values[k], values[k]});
  }
  const std::vector<int> sorted = order_by_pair(n, column, row);
  c.first.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t q = 0; q < sorted.size();) {
    const int j = column[sorted[q]], i = row[sorted[q]];
    double v = 0;
    for (; q < sorted.size() && column[sorted[q]] == j && row[sorted[q]] == i; ++q) {
      v += value[sorted[q]];
    }
    c.neighbour.push_back(i);
    c.weight.push_back(v);
    ++c.first[static_cast<std::size_t>(j) + 1];
  }
  std::partial_sum(c.first.begin(), c.first.end(), c.first.begin());
  return c;
}

bool Couplings::any_zero_diagonal() const {
  return std::find(zero_diagonal.begin(), zero_diagonal.end(), 1) != zero_diagonal.end();
}

Pairing pair_zero_diagonals(const Couplings& couplings, double fill_ratio) {
  const int n = static_cast<int>(couplings.zero_diagonal.size());
  const std::vector<char>& zero = couplings.zero_diagonal;
  const std::vector<std::size_t>& first = couplings.first;
  const std::vector<int>& neighbour = couplings.neighbour;
  const std::vector<double>& weight = couplings.weight;
  // How many neighbours of i are not neighbours of j: what pairing i with j adds to the couple's
  // degree, and so to the fill the ordering cannot avoid.
  const auto added_degree = [&](int i, int j) {
    std::size_t a = first[i], b = first[j], added = 0;
    while (a < first[i + 1]) {
      if (b == first[j + 1] || neighbour[a] < neighbour[b]) {
        added += neighbour[a] != j;
        ++a;
      } else if (neighbour[a] > neighbour[b]) {
        ++b;
      } else {
        ++a;
        ++b;
      }
    }
    return added;
  };
  std::vector<int> partner(n, -1);
  for (int j = 0; j < n; ++j) {
    if (!zero[j] || partner[j] >= 0) continue;
    // Any free neighbour will do, even one with a zero diagonal too ([[0, b], [b, 0]] is the
    // best 2x2 pivot there is): at an NLP's first iterate many primal diagonals are zero.
    double largest_free = 0;
    for (std::size_t q = first[j]; q < first[j + 1]; ++q) {
      if (partner[neighbour[q]] < 0) largest_free = std::max(largest_free, std::fabs(weight[q]));
    }
    if (largest_free == 0) continue;
    int best = -1;
    double best_abs = 0;
    std::size_t best_added = 0;
    for (std::size_t q = first[j]; q < first[j + 1]; ++q) {
      const int i = neighbour[q];
      const double a = std::fabs(weight[q]);
      if (partner[i] >= 0) continue;
      if (fill_ratio <= 0) {
        if (a > best_abs) {  // the largest coupling, the first of equals
          best = i;
          best_abs = a;
        }
        continue;
      }
      if (a < fill_ratio * largest_free) continue;
      const std::size_t added = added_degree(i, j);
      if (best < 0 || added < best_added || (added == best_added && a > best_abs)) {
        best = i;
        best_added = added;
        best_abs = a;
      }
    }
    if (best < 0) continue;  // no neighbour passed the rule (a fill ratio above 1)
    partner[j] = best;
    partner[best] = j;
  }
  return {std::move(partner), zero};
}

namespace {

AssemblyTree tree_of_graph(int n, const Graph& g, const Pairing& pairing, int amalgamation) {
  const bool paired = !pairing.partner.empty();
  const std::vector<int>& partner = pairing.partner;

  // Elimination order: AMD, then a postorder of its elimination tree (the same fill, and
  // every supernode becomes a contiguous range of columns).
  std::vector<int> order;
  if (paired) {
    order = paired_amd_ordering(n, g, partner, pairing.zero_diagonal);
  } else {
    order = amd_ordering(n, g);
  }
  Graph upper = earlier_neighbours(n, g, inverse(order));
  {
    const std::vector<int> post = postorder(elimination_tree(n, upper));
    std::vector<int> composed(n);
    for (int k = 0; k < n; ++k) composed[k] = order[post[k]];
    order = std::move(composed);
  }
  std::vector<int> inv = inverse(order);
  upper = earlier_neighbours(n, g, inv);
  const std::vector<int> parent = elimination_tree(n, upper);

  // The structure of each column of L (rows below the diagonal), from the row subtrees: row i
  // of L holds column j exactly when j lies on a path from an earlier neighbour of i up to i.
  std::vector<int> count(n, 0), mark(n, -1);
  for (int i = 0; i < n; ++i) {
    mark[i] = i;
    for (int p = upper.ptr[i]; p < upper.ptr[i + 1]; ++p) {
      for (int j = upper.adj[p]; mark[j] != i; j = parent[j]) {
        ++count[j];
        mark[j] = i;
      }
    }
  }
  std::fill(mark.begin(), mark.end(), -1);
  std::vector<int> struct_ptr(n + 1, 0);
  std::partial_sum(count.begin(), count.end(), struct_ptr.begin() + 1);
  std::vector<int> struct_rows(struct_ptr[n]);
  {
    std::vector<int> next(struct_ptr.begin(), struct_ptr.end() - 1);
    for (int i = 0; i < n; ++i) {  // increasing i: every column's rows come out sorted
      mark[i] = i;
      for (int p = upper.ptr[i]; p < upper.ptr[i + 1]; ++p) {
        for (int j = upper.adj[p]; mark[j] != i; j = parent[j]) {
          struct_rows[next[j]++] = i;
          mark[j] = i;
        }
      }
    }
  }

  // Fundamental supernodes: j joins j - 1's when j - 1's only parent is j, j has no other
  // child, and the two columns' structures nest.
  std::vector<int> n_children(n, 0);
  for (int j = 0; j < n; ++j) {
    if (parent[j] != -1) ++n_children[parent[j]];
  }
  std::vector<int> sn_first;  // first column of each supernode
  std::vector<int> sn_of(n);
  for (int j = 0; j < n; ++j) {
    // A couple (see pair_zero_diagonals) stays together even where the structures do not nest:
    // its first column's parent is its second, so the front just holds a few explicit zeros.
    const bool couple = j > 0 && paired && partner[order[j - 1]] == order[j] && parent[j - 1] == j;
    const bool joins = couple || (j > 0 && parent[j - 1] == j && n_children[j] == 1 &&
                                  count[j - 1] == count[j] + 1);
    if (!joins) sn_first.push_back(j);
    sn_of[j] = static_cast<int>(sn_first.size()) - 1;
  }
  const int supernodes = static_cast<int>(sn_first.size());
  sn_first.push_back(n);
  std::vector<int> sn_parent(supernodes, -1);
  for (int s = 0; s < supernodes; ++s) {
    const int last = sn_first[s + 1] - 1;
    if (parent[last] != -1) sn_parent[s] = sn_of[parent[last]];
  }

  // Amalgamation (MA57's rule): a supernode joins its parent's group while both groups
  // eliminate fewer than `amalgamation` columns. Supernodes are numbered children first, so a
  // group's head (its topmost supernode) is always the one being looked at.
  std::vector<int> group_of(supernodes);
  std::iota(group_of.begin(), group_of.end(), 0);
  std::vector<int> group_cols(supernodes);
  for (int s = 0; s < supernodes; ++s) group_cols[s] = sn_first[s + 1] - sn_first[s];
  auto find = [&](int s) {
    while (group_of[s] != s) s = group_of[s] = group_of[group_of[s]];
    return s;
  };
  for (int s = 0; s < supernodes; ++s) {
    if (sn_parent[s] == -1) continue;
    const int gs = find(s), gp = find(sn_parent[s]);
    if (group_cols[gs] < amalgamation && group_cols[gp] < amalgamation) {
      group_of[gs] = gp;
      group_cols[gp] += group_cols[gs];
    }
  }
  // The group tree, on heads.
  std::vector<int> head_parent(supernodes, -2);  // -2: not a head
  for (int s = 0; s < supernodes; ++s) {
    if (find(s) != s) continue;
    head_parent[s] = sn_parent[s] == -1 ? -1 : find(sn_parent[s]);
  }
  std::vector<int> heads;
  std::vector<int> head_index(supernodes, -1);
  for (int s = 0; s < supernodes; ++s) {
    if (head_parent[s] != -2) {
      head_index[s] = static_cast<int>(heads.size());
      heads.push_back(s);
    }
  }
  const int fronts = static_cast<int>(heads.size());
  std::vector<int> front_parent_pre(fronts);
  for (int f = 0; f < fronts; ++f) {
    const int hp = head_parent[heads[f]];
    front_parent_pre[f] = hp == -1 ? -1 : head_index[hp];
  }
  const std::vector<int> front_order = postorder(front_parent_pre);
  const std::vector<int> front_rank = inverse(front_order);

  // Final numbering: fronts in postorder, each front's columns in their current order.
  std::vector<std::vector<int>> members(fronts);
  for (int j = 0; j < n; ++j) members[front_rank[head_index[find(sn_of[j])]]].push_back(j);
  AssemblyTree t;
  t.n = n;
  t.begin.assign(fronts + 1, 0);
  t.parent.assign(fronts, -1);
  t.children.assign(fronts, 0);
  std::vector<int> renumber(n);
  {
    int next = 0;
    for (int f = 0; f < fronts; ++f) {
      t.begin[f] = next;
      for (const int j : members[f]) renumber[j] = next++;
      const int pre_parent = front_parent_pre[front_order[f]];
      if (pre_parent != -1) {
        t.parent[f] = front_rank[pre_parent];
        ++t.children[t.parent[f]];
      }
    }
    t.begin[fronts] = next;
  }
  t.perm.resize(n);
  for (int j = 0; j < n; ++j) t.perm[renumber[j]] = order[j];
  t.inv_perm = inverse(t.perm);

  // Each front's rows: those of its head's last column, renumbered.
  t.rows_ptr.assign(fronts + 1, 0);
  for (int f = 0; f < fronts; ++f) {
    const int head = heads[front_order[f]];
    const int last = sn_first[head + 1] - 1;
    for (int p = struct_ptr[last]; p < struct_ptr[last + 1]; ++p) {
      t.rows.push_back(renumber[struct_rows[p]]);
    }
    t.rows_ptr[f + 1] = static_cast<int>(t.rows.size());
    std::sort(t.rows.begin() + t.rows_ptr[f], t.rows.end());
    const std::int64_t c = t.columns(f), r = t.row_count(f);
    t.nnz_l_predicted += c * (c - 1) / 2 + c * r;
    for (std::int64_t k = 0; k < c; ++k) {  // as the kernel counts a 1x1 pivot's update
      const double below = static_cast<double>(c + r - k - 1);
      t.flops_predicted += below * (below + 1) + below;
    }
  }

  return t;
}

}  // namespace

AssemblyTree build_assembly_tree(int n, std::span<const int> rows, std::span<const int> cols,
                                 std::span<const Pairing> pairings, int amalgamation,
                                 double required_gain, int* chosen) {
  const Graph g = symmetric_graph(n, rows, cols);
  if (chosen) *chosen = 0;
  if (pairings.empty()) return tree_of_graph(n, g, Pairing{}, amalgamation);
  AssemblyTree best = tree_of_graph(n, g, pairings[0], amalgamation);
  const double bar = required_gain * best.flops_predicted;  // what another tree must beat
  for (std::size_t k = 1; k < pairings.size(); ++k) {
    AssemblyTree tree = tree_of_graph(n, g, pairings[k], amalgamation);
    if (tree.flops_predicted < std::min(bar, best.flops_predicted)) {
      best = std::move(tree);
      if (chosen) *chosen = static_cast<int>(k);
    }
  }
  return best;
}

void map_entries(AssemblyTree& t, std::span<const int> rows, std::span<const int> cols) {
  const int n = t.n;
  const int fronts = t.fronts();
  // The lower triangle's distinct entries in the final numbering, by column then row.
  const std::size_t ne = rows.size();
  std::vector<int> low(ne), high(ne);  // the column and the row of the lower triangle
  for (std::size_t k = 0; k < ne; ++k) {
    const int a = t.inv_perm[rows[k]], b = t.inv_perm[cols[k]];
    low[k] = std::min(a, b);
    high[k] = std::max(a, b);
  }
  const std::vector<int> by_key = order_by_pair(n, low, high);
  t.entry_of_triplet.resize(ne);
  std::vector<int> col_front(n);
  for (int f = 0; f < fronts; ++f) {
    for (int c = t.begin[f]; c < t.begin[f + 1]; ++c) col_front[c] = f;
  }
  t.entry_ptr.assign(fronts + 1, 0);
  for (std::size_t q = 0; q < ne; ++q) {
    const int k = by_key[q];
    const int before = q == 0 ? -1 : by_key[q - 1];
    if (before < 0 || low[k] != low[before] || high[k] != high[before]) {
      const int c = low[k], r = high[k];
      const int f = col_front[c];
      t.entry_new_row.push_back(r);
      t.entry_new_col.push_back(c);
      t.entry_local_col.push_back(c - t.begin[f]);
      if (r < t.begin[f + 1]) {
        t.entry_local_row.push_back(r - t.begin[f]);
      } else {
        const auto first = t.rows.begin() + t.rows_ptr[f],
                   last = t.rows.begin() + t.rows_ptr[f + 1];
        const auto it = std::lower_bound(first, last, r);
        if (it == last || *it != r) {
          throw std::logic_error("linalg: an entry falls outside its front's structure");
        }
        t.entry_local_row.push_back(t.columns(f) + static_cast<int>(it - first));
      }
      ++t.entry_ptr[f + 1];
    }
    t.entry_of_triplet[k] = static_cast<int>(t.entry_new_row.size()) - 1;
  }
  std::partial_sum(t.entry_ptr.begin(), t.entry_ptr.end(), t.entry_ptr.begin());
  t.entry_col_ptr.assign(n + 1, 0);
  for (const int c : t.entry_new_col) ++t.entry_col_ptr[c + 1];
  std::partial_sum(t.entry_col_ptr.begin(), t.entry_col_ptr.end(), t.entry_col_ptr.begin());
}

}  // namespace stride::linalg::detail
