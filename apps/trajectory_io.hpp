#pragma once
// trajectory.csv: one row per node, `t`, the coordinates, their rates, the controls and the
// contact forces (those of interval k on row k, repeated on the last row). For the PRR the header
// is exactly t,q1,q2,q3,qd1,qd2,qd3,u2,u3,ft,fn. The same format is read back as a warm start,
// on any grid (it is interpolated onto the problem's).

#include <string>
#include <vector>

#include "stride/problem/collocation_nlp.hpp"

namespace stride::apps {

std::vector<std::string> trajectory_columns(const problem::CollocationNlp& nlp);
void write_trajectory(const std::string& path, const problem::CollocationNlp& nlp,
                      std::span<const double> x);
/// Reads a trajectory.csv written for the same model and returns the decision vector on `nlp`'s
/// grid. Throws problem::ConfigError (key "warm_start") naming the file, line and problem.
std::vector<double> read_trajectory(const std::string& path, const problem::CollocationNlp& nlp);

/// skeleton.csv: world points of the stick figure per node (link origins, the last link's tip,
/// the contact points), for the pictures.
void write_skeleton(const std::string& path, const problem::CollocationNlp& nlp,
                    std::span<const double> x);
/// A self-contained HTML page animating the skeleton.
void write_animation(const std::string& path, const problem::CollocationNlp& nlp,
                     std::span<const double> x);

}  // namespace stride::apps
