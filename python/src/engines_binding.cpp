// stride.study, stride.compare and stride.mpc from Python: the engines the commands run, their
// rows as JSON text (the Python half makes them dicts), the GIL released and Ctrl-C answered
// (interruptible.hpp) between solves, or between a controller's steps.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "arrays.hpp"
#include "bindings.hpp"
#include "interruptible.hpp"
#include "stride/compare/report.hpp"
#include "stride/compare/run.hpp"
#include "stride/compare/suite.hpp"
#include "stride/io/mpc_run.hpp"
#include "stride/io/output_dir.hpp"
#include "stride/io/solve_run.hpp"
#include "stride/mpc/controller.hpp"
#include "stride/mpc/plant.hpp"
#include "stride/study/report.hpp"
#include "stride/study/runner.hpp"

namespace py = pybind11;

namespace stride::python {

namespace {

py::array_t<double> array(std::span<const double> v) { return to_array(v); }

std::span<const double> checked(const Array& a, std::size_t n, const char* what) {
  return python::checked(a, n, what, "the model");
}

/// The study's cells as JSON rows; the report, with the solves' directories, in `out`.
/// `grid`: a grid file's path, or (`text`) its YAML.
py::tuple study(const std::string& grid, bool text, const std::string& out, int jobs,
                const std::vector<std::string>& sets, int repeat) {
  if (jobs < 1) throw problem::ConfigError("jobs", std::to_string(jobs), "1 or more");
  if (repeat < 1) throw problem::ConfigError("repeat", std::to_string(repeat), "1 or more");
  std::atomic<bool> stop{false};
  std::vector<study::CellResult> results;
  bool interrupted = false;
  auto signalled = run_interruptibly(
      [&] {
        const study::Grid g =
            text ? study::parse_grid(grid, "grid (a dict)", sets) : study::make_grid(grid, sets);
        (void)config::load_run_config("", g.base_sets);  // a bad base before any solve
        io::OutputDir::check(out);
        io::OutputDir output(out);
        std::filesystem::create_directories(output.root() / "cells");
        study::RunnerOptions runner;
        runner.jobs = jobs;
        runner.stop = &stop;
        const study::StudyRun run =
            study::run_study(g, g.cells, repeat, output.root() / "cells", runner);
        if (stop || run.pool.outcome != study::PoolResult::kDone) {
          interrupted = true;  // nothing committed: no study that could pass for a whole one
          return;
        }
        study::write_report(output.root(), run.results, g.paper);
        output.commit();
        results = run.results;
      },
      stop);
  if (signalled) throw std::move(*signalled);
  py::list rows;
  for (const auto& r : results) rows.append(nlohmann::json(r).dump());
  return py::make_tuple(rows, interrupted);
}

/// The suite's rows as JSON (compare.json's); its report in `out` when given. `suite`: a suite
/// file's path, or (`text`) its YAML, whose model files are found from the current directory.
py::list compare(const std::string& suite_file, bool text, std::optional<std::string> out,
                 const std::vector<std::string>& sets) {
  std::atomic<bool> stop{false};
  std::vector<compare::CompareRow> rows;
  double time_limit = 0;
  std::optional<std::string> invalid;
  auto signalled = run_interruptibly(
      [&] {
        const compare::Suite suite =
            text ? compare::parse_suite(suite_file, "suite (a dict)",
                                        std::filesystem::current_path().string(), sets)
                 : compare::load_suite(suite_file, sets);
        const std::vector<compare::Instance> instances = compare::suite_instances(suite);
        time_limit = suite.time_limit;
        if (out) io::OutputDir::check(*out);
        compare::SuiteObserver observer;
        observer.stop = &stop;
        compare::SuiteRun run = compare::run_suite(suite, instances, observer);
        invalid = run.invalid_option;
        if (invalid || stop) return;
        rows = std::move(run.rows);
        compare::set_objective_ratios(rows);
        if (out) {
          io::OutputDir dir(*out);
          compare::write_compare_report(dir.root(), suite, rows);
          dir.commit();
        }
      },
      stop);
  if (signalled) throw std::move(*signalled);
  if (invalid) throw problem::ConfigError("solvers", *invalid, "options the backend takes");
  py::list list;
  for (const auto& r : rows) list.append(compare::row_json(r, time_limit).dump());
  return list;
}

/// stride mpc's experiment (the offline plan, the closed loop on the plant, the open-loop
/// baselines), its files written into `out` as `stride mpc --out` writes them; summary.json's
/// text, and whether a stop ended it before its files were written.
py::tuple mpc_run(const Config& given, const std::string& out, bool pictures) {
  const Config c = given;  // read without the GIL below, while Python may change `given`
  std::atomic<bool> stop{false};
  std::string summary;
  auto signalled = run_interruptibly(
      [&] {
        config::check_mpc(c.rc);  // the section's defaults against the problem
        io::OutputDir::check(out);
        const io::MpcRun run = io::run_mpc_experiment(c.rc, {&stop, {}});
        if (run.plan.status == backends::SolveStatus::kInvalidOption) {
          throw problem::ConfigError("solver", run.plan.message, "options the backend takes");
        }
        if (stop) return;
        io::OutputDir dir(out);
        summary = io::write_mpc_run(dir.root(), run, pictures).summary.dump();
        dir.commit();
      },
      stop);
  if (signalled) throw std::move(*signalled);
  return py::make_tuple(summary, summary.empty());
}

/// Runs `work` with the GIL released and `m` held, taken in that order, so that no thread waits
/// for the lock while it holds the GIL (the holder would then wait for the GIL to return).
template <class Work>
auto unlocked(std::mutex& m, Work&& work) {
  py::gil_scoped_release nogil;
  const std::lock_guard<std::mutex> hold(m);
  return work();
}

constexpr const char* kUnprepared =
    "the controller is not prepared: call prepare() first (a plan that did not converge leaves "
    "it unprepared)";

/// A controller for a robot's loop (mpc/controller.hpp), its solver owned beside it.
struct Controller {
  Config config;
  std::unique_ptr<backends::Solver> solver;
  std::unique_ptr<mpc::Controller> controller;
  std::mutex lock;  // one call at a time: a step runs without the GIL
};

std::unique_ptr<Controller> make_controller(const Config& c) {
  config::check_mpc(c.rc);
  auto k = std::make_unique<Controller>();
  k->config = c;
  k->solver = backends::make_solver(c.rc.backend);
  k->controller = std::make_unique<mpc::Controller>(c.rc.problem, c.rc.mpc, *k->solver,
                                                    io::solve_options_of(c.rc));
  return k;
}

py::dict step_dict(const mpc::StepLog& s) {
  py::dict d;
  d["time"] = s.time;
  d["horizon"] = s.horizon;
  d["intervals"] = s.intervals;
  d["iterations"] = s.iterations;
  d["status"] = std::string(backends::status_name(s.status));
  d["used"] = s.used;
  d["wall_s"] = s.wall_s;
  d["solve_s"] = s.solve_s;
  d["applied_at"] = s.applied_at;
  d["overrun"] = s.overrun;
  d["objective"] = s.objective;
  d["violation"] = s.violation;
  d["disturbance"] = s.disturbance;
  return d;
}

py::tuple command_tuple(const mpc::Command& c) { return py::make_tuple(array(c.u), c.until); }

/// A simulated robot (mpc/plant.hpp) with its state inside.
struct Plant {
  std::unique_ptr<mpc::Plant> plant;
  mpc::PlantState state;
  std::mutex lock;  // one call at a time: advance runs without the GIL
};

}  // namespace

void bind_engines(py::module_& m) {
  m.def("_study", &study, py::arg("grid"), py::arg("text"), py::arg("out"), py::arg("jobs") = 1,
        py::arg("sets") = std::vector<std::string>{}, py::arg("repeat") = 1);
  m.def("_compare", &compare, py::arg("suite"), py::arg("text"), py::arg("out") = py::none(),
        py::arg("sets") = std::vector<std::string>{});

  m.def("_mpc_run", &mpc_run, py::arg("config"), py::arg("out"), py::arg("pictures") = true);

  py::class_<Controller>(m, "Controller", R"doc(
MPC of a configuration's task (its problem and mpc section), for a loop of your own: prepare()
solves the offline plan and records every horizon; then, at each measurement, step(t, q, qd)
re-plans and command(t[, q, qd]) says what to apply (its feedback included, given the state).
One call at a time per controller (a lock inside); two controllers run in parallel.)doc")
      .def(py::init(&make_controller), py::arg("config"))
      .def(
          "prepare",
          [](Controller& k) {
            const backends::SolveResult plan =
                unlocked(k.lock, [&] { return k.controller->prepare(); });
            py::dict d;
            d["status"] = std::string(backends::status_name(plan.status));
            d["converged"] = plan.converged();
            d["iterations"] = plan.iterations;
            d["objective"] = plan.objective;
            return d;
          },
          "Solves the offline plan (the reference) and records every horizon's grid; a plan "
          "that did not converge leaves the controller unprepared.")
      .def_property_readonly(
          "prepared",
          [](Controller& k) { return unlocked(k.lock, [&] { return k.controller->prepared(); }); })
      .def("replans_at",
           [](Controller& k, double t) {
             return unlocked(k.lock, [&] { return k.controller->replans_at(t); });
           })
      .def(
          "step",
          [](Controller& k, double t, const Array& q, const Array& qd) {
            const std::size_t n = k.config.rc.problem.model.dof();
            const auto qs = checked(q, n, "q");
            const auto qds = checked(qd, n, "qd");
            std::optional<mpc::StepLog> log =
                unlocked(k.lock, [&]() -> std::optional<mpc::StepLog> {
                  if (!k.controller->prepared()) return std::nullopt;
                  return k.controller->step(t, qs, qds);
                });
            if (!log) throw py::value_error(kUnprepared);
            return step_dict(*log);
          },
          py::arg("t"), py::arg("q"), py::arg("qd"),
          "Re-plans from the state measured at t; the new plan takes over at the log's "
          "applied_at when the log says used.")
      .def(
          "command",
          [](Controller& k, double t, std::optional<Array> q, std::optional<Array> qd) {
            if (q.has_value() != qd.has_value()) {
              throw py::value_error("command: q and qd together, or neither");
            }
            const std::size_t n = k.config.rc.problem.model.dof();
            std::span<const double> qs, qds;
            if (q) {
              qs = checked(*q, n, "q");
              qds = checked(*qd, n, "qd");
            }
            const std::optional<mpc::Command> c =
                unlocked(k.lock, [&]() -> std::optional<mpc::Command> {
                  if (!k.controller->prepared()) return std::nullopt;
                  return q ? k.controller->command(t, qs, qds) : k.controller->command(t);
                });
            if (!c) throw py::value_error(kUnprepared);
            return command_tuple(*c);
          },
          py::arg("t"), py::arg("q") = py::none(), py::arg("qd") = py::none(),
          "(u, until): the control to hold until `until` (with q and qd: the feedback around "
          "the plan included, to hold until the next state).");

  py::class_<Plant>(m, "Plant", R"doc(
The simulated robot stride mpc drives: the configuration's model with the mpc section's
mismatch (mpc.plant.*), integrated by the implicit midpoint rule at mpc.plant.step. One call at
a time per plant (a lock inside).)doc")
      .def(py::init([](const Config& c) {
             const config::RunConfig rc = c.rc;
             auto p = std::make_unique<Plant>();
             p->plant = std::make_unique<mpc::Plant>(mpc::plant_config(rc.problem, rc.mpc.mismatch),
                                                     rc.mpc.plant_step);
             p->state = p->plant->at_rest(rc.problem.q_initial);
             return p;
           }),
           py::arg("config"), "At rest at the problem's q_initial.")
      .def_property_readonly(
          "q", [](Plant& p) { return array(unlocked(p.lock, [&] { return p.state.q; })); })
      .def_property_readonly(
          "qd", [](Plant& p) { return array(unlocked(p.lock, [&] { return p.state.qd; })); })
      .def_property_readonly(
          "forces",
          [](Plant& p) { return array(unlocked(p.lock, [&] { return p.state.forces; })); })
      .def(
          "reset",
          [](Plant& p, const Array& q) {
            const auto qs = checked(q, p.plant->config().model.dof(), "q");
            unlocked(p.lock, [&] {
              p.state = p.plant->at_rest(qs);
              return 0;
            });
          },
          py::arg("q"), "At rest at q.")
      .def(
          "advance",
          [](Plant& p, const Array& u, double duration) {
            const auto us = checked(u, p.plant->config().model.num_actuated(), "u");
            const mpc::AdvanceReport r =
                unlocked(p.lock, [&] { return p.plant->advance(p.state, us, duration); });
            if (!r.ok) throw std::runtime_error("stride.mpc.Plant: " + r.failure);
            return r.steps;
          },
          py::arg("u"), py::arg("duration"),
          "Integrates `duration` seconds with the controls held; raises RuntimeError where the "
          "integration failed (the state left at its last good step). Ctrl-C waits for it.");
}

}  // namespace stride::python
