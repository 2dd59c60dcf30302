#pragma once
// trajectory.csv: one row per node, `t`, the coordinates, their rates, the controls and the
// contact forces (those of interval k on row k, repeated on the last row). For the PRR the header
// is exactly t,q1,q2,q3,qd1,qd2,qd3,u2,u3,ft,fn. The same format is read back as a warm start,
// on its own grid (strategies move it onto each stage's), from stride or from any tool that
// writes CSV: CRLF line ends (RFC 4180, Python's csv module) and a UTF-8 byte order mark are
// accepted.

#include <array>
#include <istream>
#include <string>
#include <vector>

#include "stride/problem/collocation_nlp.hpp"
#include "stride/strategies/continuation.hpp"

namespace stride::io {

std::vector<std::string> trajectory_columns(const problem::PlanarChain& model);
/// trajectory.csv's rows in memory, row-major: one row of trajectory_columns() per node.
/// std::invalid_argument when x does not fit the NLP.
std::vector<double> trajectory_table(const problem::CollocationNlp& nlp, std::span<const double> x);
void write_trajectory(const std::string& path, const problem::CollocationNlp& nlp,
                      std::span<const double> x);

/// Rows a warm start may have: a grid no solve here could hold is refused before it is read.
inline constexpr std::size_t kMaxTrajectoryRows = 1'000'001;

/// Reads a trajectory.csv of `model` (any number of rows >= 3, each its node) into a starting
/// point on its own grid. Throws problem::ConfigError (key "warm_start") naming the file, the
/// line and what is wrong; a header that differs is shown by its first differing column, with
/// invisible characters escaped. The t column must be the grid points of a uniform grid from
/// 0 (the rows are placed by index), and with horizon > 0 end at it (the problem's T).
strategies::StartPoint read_trajectory(const std::string& path, const problem::PlanarChain& model,
                                       double horizon = 0);
/// The same from a stream; `name` stands for it in messages.
strategies::StartPoint parse_trajectory(std::istream& in, const std::string& name,
                                        const problem::PlanarChain& model, double horizon = 0);

/// How a model is drawn: skeleton.csv's points are the link origins, then the tips of the
/// links the figure draws to their length (a chain's last link; a tree's every link of some
/// length), then the contact points; `body_points` counts all but the contacts. `segments`
/// join pairs of them (a chain: the polyline through its origins to the last tip).
struct StickFigure {
  std::size_t body_points = 0;
  std::vector<std::array<std::size_t, 2>> segments;
};
StickFigure stick_figure(const problem::PlanarChain& chain);

/// skeleton.csv: world points of the stick figure per node (stick_figure), for the pictures.
void write_skeleton(const std::string& path, const problem::CollocationNlp& nlp,
                    std::span<const double> x);
/// A self-contained HTML page animating the skeleton.
void write_animation(const std::string& path, const problem::CollocationNlp& nlp,
                     std::span<const double> x);
/// The same for any sequence of configurations `poses`, `dt` seconds apart, on a ground of
/// `slope` (e.g. a plant's executed motion); `title` heads the page ("optimal gait").
void write_animation(const std::string& path, const problem::PlanarChain& chain, double slope,
                     double dt, const std::vector<std::vector<double>>& poses,
                     const std::string& title);

}  // namespace stride::io
