#pragma once
// The comparison's engine: every instance of a suite, from each of its starts, through every
// entrant, each point judged by the common first-order test on the instance's own NLP
// (backends/kkt_check.hpp); no printing, no files. `stride compare` runs it with an observer
// that prints and writes each run's trajectory.

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stride/backends/solver.hpp"
#include "stride/compare/report.hpp"
#include "stride/compare/suite.hpp"
#include "stride/problem/collocation_nlp.hpp"

namespace stride::compare {

/// Where a suite's run is when a row is added.
struct SuiteProgress {
  std::size_t done = 0, total = 0;  // rows so far (this one included), of all
  const Entrant& entrant;
};

struct SuiteObserver {
  /// Becomes true: the run ends after the solve under way (its row is not added).
  const std::atomic<bool>* stop = nullptr;
  /// Each row as it is added, with its instance, the NLP that judged it and the entrant's result.
  std::function<void(const SuiteProgress&, const CompareRow&, const Instance&,
                     problem::CollocationNlp& judge, const backends::SolveResult&)>
      on_row;
};

struct SuiteRun {
  std::vector<CompareRow> rows;
  std::size_t total = 0;  // the rows a whole run has
  bool interrupted = false;
  /// An entrant's options its backend refused, said as the message to print; no more solves.
  std::optional<std::string> invalid_option;
};

/// The suite's runs over `instances` (suite_instances(suite)), in order: instances, starts,
/// entrants; a strategy entrant from the naive guess only.
SuiteRun run_suite(const Suite& suite, const std::vector<Instance>& instances,
                   const SuiteObserver& observer = {});

}  // namespace stride::compare
