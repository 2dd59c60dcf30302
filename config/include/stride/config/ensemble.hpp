#pragma once
// An ensemble of instances (a study's cells, a comparison's models), a configuration's numbers
// read by key, and numbers written as text: what the study and the comparison share.

#include <optional>
#include <string>

#include "stride/config/run_config.hpp"

namespace YAML {
class Node;
}

namespace stride::config {

/// K deterministic instances of every cell: instance k (0-based) solves the cell with
/// `parameter` set to its value there times (1 + k scale). Instance 0 is the cell itself. Why:
/// a solve of this problem is one draw from a heavy tail (a slope moved by 1e-12 can take 10x
/// the iterations), so a strategy is judged over instances that are physically the same.
struct Ensemble {
  int instances = 1;
  double scale = 1e-12;
  std::string parameter = "problem.slope";
  static constexpr int kMaxInstances = 1000;
  static constexpr double kMaxScale = 0.1;  // a relative step: more is no longer "the same"
};

/// The command line's say on the ensemble; 0 or empty: the grid file's (or the default).
struct EnsembleOverride {
  int instances = 0;
  double scale = 0;
  std::string parameter{};
};

/// The ensemble a YAML node gives (`K`, or a map {instances, scale, parameter}) over `defaults`,
/// key by key; an absent node gives `defaults`. `key` names the node in messages (e.g.
/// "grid.ensemble"). The values are checked where the ensemble is used.
Ensemble read_ensemble(const YAML::Node& node, const std::string& key, Ensemble defaults = {});

/// An ensemble's ranges checked: instances in [1, kMaxInstances], scale in (0, kMaxScale];
/// ConfigError naming `instances_key` or `scale_key` otherwise.
void check_ensemble(const Ensemble& e, const std::string& instances_key,
                    const std::string& scale_key);

/// What an ensemble key of a grid or suite file allows, for their references.
std::string ensemble_allowed();

/// The single real number at dotted `key` of a configuration, if there is one.
std::optional<double> number_at(const RunConfig& config, const std::string& key);

/// `v` with up to `precision` significant digits.
std::string num(double v, int precision = 6);

}  // namespace stride::config
