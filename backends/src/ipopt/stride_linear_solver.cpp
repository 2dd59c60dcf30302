#include "stride_linear_solver.hpp"

#include <HSLLoader.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>
#include <type_traits>
#include <vector>

#include "../analysis_cache.hpp"

namespace stride::backends::ipopt_linear_solver {

struct Session::State {
  linalg::LdltOptions options;
  std::function<void(const KktMatrix&)> on_matrix;
  std::shared_ptr<AnalysisCache> cache;  // where solvers come from and go back to; may be null
  std::int64_t serial = 0;
  std::vector<std::unique_ptr<linalg::SparseLdlt>> solvers;
  std::vector<KktMatrix> patterns;  // kept only when on_matrix wants the matrices
  LinearSolverReport report;
  State* outer = nullptr;  // the session this one hides while it lives (nested solves)
};

namespace {

using Index = ipfint;

constexpr Index kMagic = 0x57D1D0;  // marks KEEP and IFACT arrays that hold our handle
constexpr int kHandleLength = 3;    // magic, session serial, slot
// MA57's INFO(1) codes Ipopt acts on.
constexpr Index kInfoOk = 0, kInfoSingular = 4, kInfoError = -1;

std::atomic<std::int64_t> g_next_serial{1};
thread_local Session::State* g_current = nullptr;

void write_handle(Index* where, Index slot) {
  where[0] = kMagic;
  where[1] = static_cast<Index>(g_current->serial);
  where[2] = slot;
}

/// The solver a KEEP or IFACT array points at, or null when it is not one of this session's.
linalg::SparseLdlt* find(const Index* where, Index length) {
  if (!g_current || length < kHandleLength || where[0] != kMagic ||
      where[1] != static_cast<Index>(g_current->serial)) {
    return nullptr;
  }
  const Index slot = where[2];
  if (slot < 0 || slot >= static_cast<Index>(g_current->solvers.size())) return nullptr;
  return g_current->solvers[slot].get();
}

/// Ipopt analyses a pattern again only from a linear solver that is starting over (its
/// restoration phase's, at every entry into restoration) and has dropped its old KEEP, so the
/// slots of that pattern are dead: without this, each entry kept one more solver and its
/// factors until the session ended (40 re-analyses of an n = 2e5 matrix: 2.9 GB). The first
/// slot of a pattern stays, because that is the one the analysis cache receives at the end; a
/// retired slot's handle is refused from then on.
void retire_reanalysed(const linalg::SparseLdlt& fresh) {
  bool first = true;
  for (auto& solver : g_current->solvers) {
    if (!solver || !solver->same_pattern_as(fresh)) continue;
    if (!first) solver.reset();
    first = false;
  }
}

extern "C" void stride_ma57id(double* cntl, Index* icntl) {
  std::fill(cntl, cntl + 5, 0.0);
  std::fill(icntl, icntl + 20, 0);
  cntl[0] = 0.01;  // MA57's default pivot tolerance; Ipopt sets its own (ma57_pivtol)
}

extern "C" void stride_ma57ad(Index* n, Index* ne, const Index* irn, const Index* jcn, Index* lkeep,
                              Index* keep, Index* /*iwork*/, Index* /*icntl*/, Index* info,
                              double* /*rinfo*/) {
  std::fill(info, info + 40, 0);
  if (!g_current || *lkeep < kHandleLength || *n < 0 || *ne < 0) {
    info[0] = kInfoError;
    return;
  }
  std::vector<int> rows(*ne), cols(*ne);
  for (Index k = 0; k < *ne; ++k) {
    rows[k] = irn[k] - 1;
    cols[k] = jcn[k] - 1;
  }
  ++g_current->report.analyses;
  std::unique_ptr<linalg::SparseLdlt> solver;
  if (g_current->cache) solver = g_current->cache->take(*n, rows, cols, g_current->options);
  if (solver) {
    ++g_current->report.analyses_reused;
  } else {
    solver = std::make_unique<linalg::SparseLdlt>(g_current->options);
  }
  if (solver->analyse(*n, rows, cols) != linalg::LdltStatus::kOk) {
    info[0] = kInfoError;
    return;
  }
  retire_reanalysed(*solver);
  const Index slot = static_cast<Index>(g_current->solvers.size());
  g_current->solvers.push_back(std::move(solver));
  if (g_current->on_matrix) {
    KktMatrix pattern;
    pattern.n = *n;
    pattern.rows = std::move(rows);
    pattern.cols = std::move(cols);
    g_current->patterns.resize(slot + 1);
    g_current->patterns[slot] = std::move(pattern);
  }
  write_handle(keep, slot);
  info[8] = 1;              // INFO(9): length of FACT; the factors live in the session
  info[9] = kHandleLength;  // INFO(10): length of IFACT, which carries the handle to MA57CD
}

extern "C" void stride_ma57bd(Index* n, Index* ne, double* a, double* /*fact*/, Index* /*lfact*/,
                              Index* ifact, Index* lifact, Index* lkeep, Index* keep,
                              Index* /*iwork*/, Index* /*icntl*/, double* cntl, Index* info,
                              double* /*rinfo*/) {
  std::fill(info, info + 40, 0);
  linalg::SparseLdlt* solver = find(keep, *lkeep);
  if (!solver || *lifact < kHandleLength) {
    info[0] = kInfoError;
    return;
  }
  solver->set_pivot_tolerance(std::clamp(cntl[0], 0.0, 0.5));
  const linalg::LdltStatus status = solver->factorize({a, static_cast<std::size_t>(*ne)});
  LinearSolverReport& r = g_current->report;
  ++r.factorizations;
  if (g_current->on_matrix) {
    KktMatrix m = g_current->patterns[keep[2]];
    m.values.assign(a, a + *ne);
    g_current->on_matrix(m);
  }
  if (status == linalg::LdltStatus::kNotFinite || status == linalg::LdltStatus::kNotAnalysed) {
    info[0] = kInfoError;
    return;
  }
  r.delayed_pivots += solver->stats().delayed_pivots;
  const linalg::Inertia& in = solver->inertia();
  info[23] = in.negative;   // INFO(24)
  info[24] = *n - in.zero;  // INFO(25): rank
  if (status == linalg::LdltStatus::kSingular) {
    ++r.singular;
    info[0] = kInfoSingular;
  } else {
    info[0] = kInfoOk;
  }
  write_handle(ifact, keep[2]);
}

extern "C" void stride_ma57cd(Index* /*job*/, Index* /*n*/, double* /*fact*/, Index* /*lfact*/,
                              Index* ifact, Index* lifact, Index* nrhs, double* rhs, Index* lrhs,
                              double* /*work*/, Index* /*lwork*/, Index* /*iwork*/,
                              Index* /*icntl*/, Index* info) {
  std::fill(info, info + 40, 0);
  const linalg::SparseLdlt* solver = find(ifact, *lifact);
  if (!solver) {
    info[0] = kInfoError;
    return;
  }
  solver->solve(rhs, *nrhs, *lrhs);
  g_current->report.solves += *nrhs;
  info[0] = kInfoOk;
}

/// MA57ED copies FACT or IFACT into longer arrays after MA57BD asked for more space. Ours never
/// asks, but the contract is kept: IC = 0 copies the reals, IC >= 1 the integers.
extern "C" void stride_ma57ed(Index* /*n*/, Index* ic, Index* /*keep*/, double* fact, Index* lfact,
                              double* newfac, Index* lnew, Index* ifact, Index* lifact,
                              Index* newifc, Index* linew, Index* info) {
  std::fill(info, info + 40, 0);
  if (*ic == 0) {
    std::copy(fact, fact + std::min(*lfact, *lnew), newfac);
  } else {
    std::copy(ifact, ifact + std::min(*lifact, *linew), newifc);
  }
}

}  // namespace

void register_with_ipopt() {
  static std::once_flag once;
  std::call_once(once, [] {
    LSL_setMA57(stride_ma57ad, stride_ma57bd, stride_ma57cd, stride_ma57ed, stride_ma57id);
  });
}

Session::Session(linalg::LdltOptions options, std::function<void(const KktMatrix&)> on_matrix,
                 std::shared_ptr<AnalysisCache> cache)
    : state_(std::make_unique<State>()) {
  state_->options = options;
  state_->on_matrix = std::move(on_matrix);
  state_->cache = std::move(cache);
  state_->serial = g_next_serial++;
  state_->report.name = "stride";
  state_->outer = g_current;
  g_current = state_.get();
}

Session::~Session() {
  // Sessions nest (a solve inside a solve's callback): the outer one serves its thread again.
  if (g_current == state_.get()) g_current = state_->outer;
  // Ipopt has let go of every handle by now (the solve is over): the solvers can serve the
  // next solve of the chain.
  if (state_->cache) {
    for (auto& solver : state_->solvers) state_->cache->put(std::move(solver));
  }
}

const LinearSolverReport& Session::report() const { return state_->report; }

bool Session::serves_this_thread() const { return g_current == state_.get(); }

std::size_t Session::live_solvers() const {
  return static_cast<std::size_t>(std::count_if(state_->solvers.begin(), state_->solvers.end(),
                                                [](const auto& s) { return s != nullptr; }));
}

int ma57_analyse_for_test(int n, std::span<const int> irn, std::span<const int> jcn,
                          std::span<int> keep) {
  static_assert(std::is_same_v<Index, int>);
  Index ne = static_cast<Index>(irn.size()), lkeep = static_cast<Index>(keep.size());
  Index info[40];
  double rinfo[20];
  stride_ma57ad(&n, &ne, irn.data(), jcn.data(), &lkeep, keep.data(), nullptr, nullptr, info,
                rinfo);
  return info[0];
}

int ma57_factorize_for_test(int n, std::span<double> a, std::span<int> keep, std::span<int> ifact) {
  Index ne = static_cast<Index>(a.size()), lfact = 1, lkeep = static_cast<Index>(keep.size());
  Index lifact = static_cast<Index>(ifact.size());
  Index info[40];
  double fact = 0, rinfo[20], cntl[5] = {1e-6, 0, 0, 0, 0};
  stride_ma57bd(&n, &ne, a.data(), &fact, &lfact, ifact.data(), &lifact, &lkeep, keep.data(),
                nullptr, nullptr, cntl, info, rinfo);
  return info[0];
}

}  // namespace stride::backends::ipopt_linear_solver
