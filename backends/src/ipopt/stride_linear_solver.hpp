// stride's SparseLdlt behind Ipopt 3.11's `linear_solver = ma57`, through the linear-solver
// loader's hook (LSL_setMA57, HSLLoader.h): Ipopt calls our functions with MA57's signatures and
// believes it talks to MA57. No HSL code is involved.
//
// MA57's contract as Ipopt 3.11.9 uses it (IpMa57TSolverInterface.cpp):
// - MA57AD (analyse) gets the pattern, once: 1-based triplets of one triangle, repeats allowed.
//   Ipopt then allocates FACT and IFACT from INFO(9) and INFO(10).
// - MA57BD (factorize) gets the values and KEEP, but not the pattern; INFO(24) is the number of
//   negative eigenvalues, INFO(1) = 4 means singular (Ipopt then perturbs), CNTL(1) is the pivot
//   tolerance Ipopt raises when it wants more accuracy.
// - MA57CD (solve) gets FACT and IFACT but not KEEP.
// - There is no call that ends a factorization's life.
// So the factorization objects live in a Session owned by the Ipopt backend for the length of
// one solve; KEEP and IFACT carry a handle to them (session serial + slot), checked on every
// call. Several objects live at once (the restoration phase has its own linear solver).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>

#include "stride/backends/solver.hpp"
#include "stride/linalg/sparse_ldlt.hpp"

namespace stride::backends::ipopt_linear_solver {

/// Registers stride's functions as MA57 with Ipopt's loader; once per process, idempotent.
void register_with_ipopt();

/// While a Session exists on a thread, Ipopt's MA57 calls from that thread are served by it.
/// With a cache, each analysis first looks there for a solver of the same pattern, and the
/// session's solvers go back there when it ends.
class Session {
 public:
  Session(linalg::LdltOptions options, std::function<void(const KktMatrix&)> on_matrix,
          std::shared_ptr<AnalysisCache> cache = nullptr);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Counts so far (factorizations, solves, singular, delayed pivots); the name and Ipopt's
  /// timers are filled in by the backend.
  const LinearSolverReport& report() const;
  /// Whether Ipopt's MA57 calls from this thread reach this session now.
  bool serves_this_thread() const;
  /// Solvers that a handle can still reach (re-analysed patterns' old slots are released).
  std::size_t live_solvers() const;

  struct State;

 private:
  std::unique_ptr<State> state_;
};

/// The calls Ipopt makes, for tests (Ipopt's MA57 wrappers are not exported): MA57AD on 1-based
/// triplets with a KEEP array (length >= 3), MA57BD with it and an IFACT array (length >= 3).
/// Each returns MA57's INFO(1): 0 ok, 4 singular, -1 refused.
int ma57_analyse_for_test(int n, std::span<const int> irn, std::span<const int> jcn,
                          std::span<int> keep);
int ma57_factorize_for_test(int n, std::span<double> a, std::span<int> keep, std::span<int> ifact);

}  // namespace stride::backends::ipopt_linear_solver
