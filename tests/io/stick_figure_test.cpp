// How a model is drawn (io::stick_figure): a chain keeps its polyline, a tree joins each link to
// its parent, a floating base's massless slides are points, and a link of no length (an MJCF
// foot) is drawn to its contacts; the skeleton's points are where the figure says.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "stride/config/mjcf.hpp"
#include "stride/config/run_config.hpp"
#include "stride/io/trajectory_io.hpp"
#include "stride/problem/collocation_nlp.hpp"
#include "temp_dir.hpp"

namespace stride::io {
namespace {

using Segments = std::vector<std::array<std::size_t, 2>>;

std::vector<std::vector<double>> read_rows(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::size_t begin = 0;
    for (;;) {
      const std::size_t comma = line.find(',', begin);
      row.push_back(std::stod(line.substr(begin, comma - begin)));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
    rows.push_back(row);
  }
  return rows;
}

TEST(StickFigure, AChainIsThePolylineThroughItsOriginsToTheLastTip) {
  const StickFigure f = stick_figure(problem::prr_chain());
  EXPECT_EQ(f.body_points, 4u);
  EXPECT_EQ(f.segments, (Segments{{0, 1}, {1, 2}, {2, 3}}));
}

TEST(StickFigure, ATreeJoinsEachLinkToItsParentAndDrawsEveryLinkToItsLength) {
  const config::RunConfig rc = config::load_run_config(
      std::string(STRIDE_SOURCE_DIR) + "/examples/five-link-biped.yaml", {"problem.N=4"});
  const problem::PlanarChain& biped = rc.problem.model;
  const StickFigure f = stick_figure(biped);
  // 7 origins (slide_x, slide_y, torso, femur_a, tibia_a, femur_b, tibia_b), then the tips of
  // the 5 links of some length; the slides are massless points, joined to nothing.
  EXPECT_EQ(f.body_points, 12u);
  EXPECT_EQ(f.segments, (Segments{{2, 3},
                                  {3, 4},
                                  {2, 5},
                                  {5, 6},  // parent to child
                                  {2, 7},
                                  {3, 8},
                                  {4, 9},
                                  {5, 10},
                                  {6, 11}}));  // to the tips

  // The points written are those positions: each femur's tip is its tibia's origin (the knee's
  // offset is the femur's length) and each tibia's tip is its foot.
  const testing::TempDir dir("stick_figure_biped");
  problem::CollocationNlp nlp(rc.problem);
  write_skeleton((dir / "skeleton.csv").string(), nlp, nlp.initial_point());
  const auto rows = read_rows(dir / "skeleton.csv");
  ASSERT_EQ(rows.size(), 5u);
  const std::size_t contacts_at = f.body_points;
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 1 + 2 * (f.body_points + 2));
    const auto point = [&](std::size_t p) { return std::array{row[1 + 2 * p], row[2 + 2 * p]}; };
    for (const auto& [femur_tip, tibia] : {std::array<std::size_t, 2>{8, 4}, {10, 6}}) {
      EXPECT_NEAR(point(femur_tip)[0], point(tibia)[0], 1e-9);
      EXPECT_NEAR(point(femur_tip)[1], point(tibia)[1], 1e-9);
    }
    for (const auto& [tibia_tip, foot] :
         {std::array<std::size_t, 2>{9, contacts_at}, {11, contacts_at + 1}}) {
      EXPECT_NEAR(point(tibia_tip)[0], point(foot)[0], 1e-9);
      EXPECT_NEAR(point(tibia_tip)[1], point(foot)[1], 1e-9);
    }
    // The torso's tip is 0.625 m from the hip.
    EXPECT_NEAR(std::hypot(point(7)[0] - point(2)[0], point(7)[1] - point(2)[1]), 0.625, 1e-9);
  }
}

TEST(StickFigure, AnMjcfFootOfNoLengthIsDrawnToItsContacts) {
  const config::MjcfModel m =
      config::read_mjcf(std::string(STRIDE_SOURCE_DIR) + "/examples/hopper.xml");
  const StickFigure f = stick_figure(m.chain);
  // rootx, rootz (massless slides), torso, thigh, leg, foot: no link has a length.
  ASSERT_EQ(m.chain.dof(), 6u);
  EXPECT_EQ(f.body_points, 6u);
  EXPECT_EQ(f.segments, (Segments{{2, 3}, {3, 4}, {4, 5}, {5, 6}, {5, 7}}));
}

}  // namespace
}  // namespace stride::io
