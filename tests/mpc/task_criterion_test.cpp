// The task's whole criterion: every coordinate the task fixes, within tolerances derived from
// the travelling coordinate's 2 cm and 5 cm/s, and the default final box as its share.

#include "stride/mpc/task_criterion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "stride/mpc/controller.hpp"

namespace stride::mpc {
namespace {

TEST(TaskCriterion, ThePrrsTolerancesFollowFromTheTravelsAndEachJointsReach) {
  const problem::ProblemConfig prr;
  const TaskCriterion c = task_criterion(prr);
  // q1 travels; q2 moves a 1 m chain (thigh and shank), q3 the 0.5 m shank.
  EXPECT_EQ(c.q, (std::vector<double>{0.02, 0.02, 0.04}));
  EXPECT_EQ(c.qd, (std::vector<double>{0.05, 0.05, 0.1}));
  const std::string text = criterion_text(prr);
  EXPECT_NE(text.find("q3 +-0.04"), std::string::npos) << text;
}

TEST(TaskCriterion, AFinalStateIsJudgedOnEveryCoordinateAndTheWorstIsNamed) {
  const problem::ProblemConfig prr;
  std::vector<double> q = prr.final_configuration(), qd(3, 0.0);
  TaskOutcome t = judge_task(prr, q, qd);
  EXPECT_TRUE(t.met);
  EXPECT_EQ(t.q_error, (std::vector<double>{0, 0, 0}));
  q[0] += 0.019;  // the travel inside its 2 cm
  qd[2] = -0.3;   // the knee still turning: 3x its 0.1 rad/s
  t = judge_task(prr, q, qd);
  EXPECT_FALSE(t.met);
  EXPECT_EQ(t.worst, "qd3");
  EXPECT_NEAR(t.worst_ratio, 3, 1e-12);
  EXPECT_NEAR(t.q_error[0], 0.019, 1e-12);
  // NaN is never met.
  qd[2] = std::nan("");
  EXPECT_FALSE(judge_task(prr, q, qd).met);
}

TEST(TaskCriterion, ACoordinateTheTaskLeavesFreeIsNotJudgedAndItsOwnToleranceWidens) {
  problem::ProblemConfig task;
  const double inf = problem::ProblemConfig::kInf;
  task.q_final_tolerance = std::vector<double>{0.05, inf, 0};
  const TaskCriterion c = task_criterion(task);
  EXPECT_EQ(c.q[0], 0.05);  // the task's own, larger than 2 cm
  EXPECT_TRUE(std::isinf(c.q[1]));
  EXPECT_EQ(c.q[2], 0.04);  // the criterion's, larger than the task's exact end
  std::vector<double> q = task.final_configuration(), qd(3, 0.0);
  q[1] += 1.0;  // free
  EXPECT_TRUE(judge_task(task, q, qd).met);
}

TEST(TaskCriterion, TheDefaultFinalBoxIsATenthAndAFifthOfItOnTheCoordinatesAsked) {
  const problem::ProblemConfig prr;
  MpcOptions o;
  const double inf = problem::ProblemConfig::kInf;
  o.final_coordinates = FinalCoordinates::kTravel;
  FinalBox box = final_box(prr, o);
  EXPECT_EQ(box.q, (std::vector<double>{0.002, inf, inf}));
  EXPECT_EQ(box.qd, (std::vector<double>{0.01, inf, inf}));
  o.final_coordinates = FinalCoordinates::kTask;
  box = final_box(prr, o);
  EXPECT_EQ(box.q, (std::vector<double>{0.002, 0.002, 0.004}));
  EXPECT_EQ(box.qd, (std::vector<double>{0.01, 0.01, 0.02}));
}

}  // namespace
}  // namespace stride::mpc
