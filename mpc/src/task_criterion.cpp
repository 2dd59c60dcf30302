#include "stride/mpc/task_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "stride/problem/key_table.hpp"
#include "stride/problem/names.hpp"

namespace stride::mpc {

TaskCriterion task_criterion(const problem::ProblemConfig& task) {
  const std::size_t n = task.model.dof();
  TaskCriterion c{std::vector<double>(n, kTravelTolerance),
                  std::vector<double>(n, kTravelSpeedTolerance)};
  for (std::size_t i = 0; i < n; ++i) {
    if (task.model.joints[i].type == problem::JointType::kRevolute && i != task.travel_joint) {
      double reach = 0;
      for (std::size_t k = i; k < task.model.links.size(); ++k) reach += task.model.links[k].length;
      reach = std::max(reach, kShortestReach);
      c.q[i] = kTravelTolerance / reach;
      c.qd[i] = kTravelSpeedTolerance / reach;
    }
    if (task.q_final_tolerance) c.q[i] = std::max(c.q[i], (*task.q_final_tolerance)[i]);
    if (task.qd_final_tolerance) c.qd[i] = std::max(c.qd[i], (*task.qd_final_tolerance)[i]);
  }
  return c;
}

std::string criterion_text(const problem::ProblemConfig& task) {
  const TaskCriterion c = task_criterion(task);
  const std::size_t n = c.q.size();
  const auto width = [](double w) {
    return std::isinf(w) ? std::string("free") : "+-" + problem::number_text(w);
  };
  std::ostringstream os;
  os << "the final state within";
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = task.model.joints[i].coordinate;
    os << (i ? "; " : " ") << name << " " << width(c.q[i]) << ", " << problem::rate_name(name)
       << " " << width(c.qd[i]);
  }
  return os.str();
}

TaskOutcome judge_task(const problem::ProblemConfig& task, std::span<const double> q,
                       std::span<const double> qd) {
  const TaskCriterion c = task_criterion(task);
  const std::vector<double> qf = task.final_configuration();
  TaskOutcome out;
  out.met = true;
  for (std::size_t i = 0; i < qf.size(); ++i) {
    out.q_error.push_back(q[i] - qf[i]);
    out.qd_error.push_back(qd[i] - task.qd_final[i]);
    const std::string& name = task.model.joints[i].coordinate;
    for (const auto& [error, tolerance, label] :
         {std::tuple{out.q_error[i], c.q[i], name},
          std::tuple{out.qd_error[i], c.qd[i], problem::rate_name(name)}}) {
      const double ratio = std::fabs(error) / tolerance;
      if (!(ratio <= 1)) out.met = false;
      if (!(ratio <= out.worst_ratio)) {
        out.worst_ratio = ratio;
        out.worst = label;
      }
    }
  }
  return out;
}

}  // namespace stride::mpc
