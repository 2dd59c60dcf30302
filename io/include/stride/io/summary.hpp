#pragma once
// summary.json as types: what one solve writes (SolveSummary) and what a strategy of several
// solves writes at its top (StrategySummary), each with one to_json/from_json pair. Writers fill
// the types; readers (the study, a user's script in C++) read them back. from_json is lenient: a
// key a summary of an earlier stride lacks keeps its default, so old outputs stay readable; a
// summary without a status is not one (nlohmann::json::exception).

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace stride::io {

/// The common first-order test's figures at a point it evaluated.
struct KktDetail {
  std::optional<double> stationarity, complementarity, residual, violation;  // none: not finite
  double tolerance = 0;
  std::string most_violated;
};

/// The common first-order test at the returned point (backends::kkt_check). Without `detail`:
/// the point did not fit the NLP (nothing evaluated). (KktDetail stands outside: an optional of
/// a nested struct with default member initializers is not default-constructible for Clang
/// inside the enclosing class.)
struct KktSummary {
  bool evaluated = false, passed = false;
  std::optional<KktDetail> detail;
};

/// Calls of one evaluation and their wall time.
struct EvalCount {
  double wall_s = 0;
  std::int64_t calls = 0;
};

/// The linear solver's account (backends::LinearSolverReport); -1: not counted by that solver.
struct LinearSolverSummary {
  std::string name;
  double factorization_wall_s = 0, backsolve_wall_s = 0;
  std::int64_t factorizations = 0, solves = 0, singular_factorizations = 0, delayed_pivots = 0,
               analyses = 0, analyses_reused = 0;
  int inertia_corrections = 0;
};

/// One solve's summary.json.
struct SolveSummary {
  std::string stride_version, problem, status;
  bool converged = false, interrupted = false;
  std::string solver_message, backend;
  int iterations = 0, outer_iterations = 0, restoration_iterations = 0;
  double objective = 0, constraint_violation = 0, bound_violation = 0;
  KktSummary kkt;
  /// The solve's wall and CPU time; setting up its NLP; total_cpu_s = cpu_s + setup_cpu_s.
  double wall_s = 0, cpu_s = 0, setup_s = 0, setup_cpu_s = 0, total_cpu_s = 0;
  double eval_wall_s = 0, solver_wall_s = 0;
  struct Eval {
    EvalCount f, grad_f, g, jac_g, hess;
  } eval;
  std::optional<LinearSolverSummary> linear_solver;
  int failed_evaluations = 0;
  std::string last_failure;
  std::size_t n_variables = 0, n_constraints = 0, jac_nnz = 0, hess_nnz = 0;
  /// Every problem key (nested by its dots), the effective q_final and the step h.
  nlohmann::json parameters = nlohmann::json::object();
  struct Solver {
    std::string backend;
    nlohmann::json options = nlohmann::json::object();  // the backend's options, by name
    std::string option_file;
  } solver;
  std::string warm_start;
  struct Model {
    /// chain_points: the skeleton's points before the contacts (io::StickFigure::body_points);
    /// segments: the pairs of skeleton points the figure joins (absent: written before trees,
    /// the polyline through the chain_points).
    std::size_t dof = 0, actuated = 0, contacts = 0, chain_points = 0;
    std::optional<std::vector<std::array<std::size_t, 2>>> segments = {};
  } model;
  std::vector<std::string> outputs;
  /// The pictures not drawn and why (absent: all drawn).
  std::optional<std::vector<std::string>> skipped_pictures;
  std::optional<std::string> skipped_reason;

  /// What the solve cost in all: the solve and the building of its NLP. Summaries written
  /// before set-up was counted hold only the solve's.
  double total_wall_s() const { return wall_s + setup_s; }
};

/// A strategy's stage, as its top summary lists it.
struct StageSummary {
  std::string label;
  int N = 0;
  double kappa = 0, vhat = 0, slope = 0;
  std::string status;
  int iterations = 0, restoration_iterations = 0;
  std::int64_t factorizations = 0;
  double objective = 0, wall_s = 0, cpu_s = 0, setup_s = 0, setup_cpu_s = 0;
  bool predicted = false;
  std::string dir;
};

/// A race's account: who won, and what each entrant did.
struct RaceSummary {
  struct Entrant {
    std::string name;
    bool converged = false;
    std::string status;
    bool stopped_by_race = false;
    std::size_t solves = 0;
    int iterations = 0;
    double work = 0, objective = 0, wall_s = 0, cpu_s = 0;
  };
  std::string winner;
  double wall_s = 0, cpu_s = 0;
  bool concurrent = true;
  std::string work_model;
  std::vector<Entrant> entrants;
};

/// The top summary.json of a strategy of several solves.
struct StrategySummary {
  std::string stride_version, strategy, warm_start_mode;
  bool converged = false, stopped_early = false;
  std::string status;
  double objective = 0, constraint_violation = 0;
  double total_wall_s = 0, total_cpu_s = 0;
  int total_iterations = 0;
  std::optional<RaceSummary> race;
  std::vector<StageSummary> stages;
  std::optional<KktSummary> kkt;  // the answer's
  std::string final_stage;
  std::optional<std::string> answer_note;
};

void to_json(nlohmann::json& j, const KktSummary& s);
void from_json(const nlohmann::json& j, KktSummary& s);
void to_json(nlohmann::json& j, const SolveSummary& s);
void from_json(const nlohmann::json& j, SolveSummary& s);
void to_json(nlohmann::json& j, const StageSummary& s);
void from_json(const nlohmann::json& j, StageSummary& s);
void to_json(nlohmann::json& j, const RaceSummary& s);
void from_json(const nlohmann::json& j, RaceSummary& s);
void to_json(nlohmann::json& j, const StrategySummary& s);
void from_json(const nlohmann::json& j, StrategySummary& s);

/// `summary` as summary.json is written: two-space indents, a final newline.
void write_summary_file(const std::filesystem::path& path, const nlohmann::json& summary);

}  // namespace stride::io
