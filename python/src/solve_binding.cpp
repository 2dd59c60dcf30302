// stride._core.solve: a configuration solved by its strategy on its backend, from the naive
// guess, a trajectory file, or an earlier result (its multipliers included), with the GIL
// released throughout. The callback is called after every iteration with the GIL taken; Ctrl-C
// stops the solver at its next iteration (interruptible.hpp), and KeyboardInterrupt is raised
// with the last iterate kept.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "arrays.hpp"
#include "bindings.hpp"
#include "interruptible.hpp"
#include "stride/io/output_dir.hpp"
#include "stride/io/solve_run.hpp"
#include "stride/io/solve_summary.hpp"
#include "stride/io/summary.hpp"
#include "stride/io/trajectory_io.hpp"
#include "stride/strategies/registry.hpp"

namespace py = pybind11;

namespace stride::python {

namespace {

using strategies::StageResult;

py::array_t<double> array(const std::vector<double>& v) { return to_array(v); }

std::vector<double> values(const py::dict& d, const char* name) {
  if (!d.contains(name) || d[name].is_none()) return {};
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d[name]);
  if (!a || a.ndim() != 1) {
    throw py::value_error(std::string("warm_start: ") + name + " is not a 1-D array of numbers");
  }
  return {a.data(), a.data() + a.size()};
}

/// The earlier result a solve starts from, as a strategy's stage: its problem (from its
/// configuration's YAML) and its point with its multipliers. Sizes are checked here, before
/// anything is copied into a solver.
StageResult warm_stage(const py::dict& warm) {
  StageResult st;
  st.label = "warm_start";
  {
    const std::string text = warm["config"].cast<std::string>();
    const std::string path = warm.contains("path") ? warm["path"].cast<std::string>() : "";
    py::gil_scoped_release nogil;
    st.config = config::parse_run_config_text(text, "warm_start (a result)", {}, path).problem;
  }
  backends::SolveResult& r = st.result;
  r.x = values(warm, "x");
  r.lambda = values(warm, "lambda");
  r.z_lower = values(warm, "z_lower");
  r.z_upper = values(warm, "z_upper");
  r.status = backends::SolveStatus::kConverged;
  const problem::Layout layout(st.config);
  const auto fits = [&](const std::vector<double>& v, std::size_t n, const char* name) {
    if (!v.empty() && v.size() != n) {
      throw py::value_error(std::string("warm_start: ") + name + " holds " +
                            std::to_string(v.size()) + " values; its problem has " +
                            std::to_string(n));
    }
  };
  fits(r.x, layout.num_variables(), "x");
  fits(r.lambda, layout.num_constraints(), "lambda");
  if (r.x.empty()) throw py::value_error("warm_start: a result without a point (x)");
  fits(r.z_lower, layout.num_variables(), "z_lower");
  fits(r.z_upper, layout.num_variables(), "z_upper");
  return st;
}

/// Whether the strategy chains listed stages (single, two-stage, continuation), so that an
/// earlier result enters it with its multipliers, as a stage hands the next.
bool listed(const std::string& strategy) {
  const auto kind = strategies::strategy_kind(strategy);
  return kind == strategies::StrategyKind::kSingle || kind == strategies::StrategyKind::kTwoStage ||
         kind == strategies::StrategyKind::kContinuation;
}

py::dict iteration_dict(const backends::IterationInfo& i) {
  py::dict d;
  d["iteration"] = i.iteration;
  d["objective"] = i.objective;
  d["primal_infeasibility"] = i.primal_infeasibility;
  d["dual_infeasibility"] = i.dual_infeasibility;
  d["mu"] = i.mu;
  d["step_primal"] = i.step_primal;
  d["step_dual"] = i.step_dual;
  d["regularization"] = i.regularization;
  d["restoration"] = i.restoration;
  return d;
}

/// What Python learns while the solve runs without the GIL: the callback's answer and any
/// exception from it, which stops the solve.
struct Progress {
  py::object callback;
  std::atomic<bool> stop{false};
  std::optional<py::error_already_set> error;

  /// `entrant`: a race's entrant (its index), or -1.
  void operator()(const backends::IterationInfo& info, int entrant = -1) {
    if (callback.is_none()) return;
    py::gil_scoped_acquire gil;
    if (error) return;
    try {
      py::dict d = iteration_dict(info);
      if (entrant >= 0) d["entrant"] = entrant;
      const py::object answer = callback(d);
      // Only False stops: None (no return) and anything else go on.
      if (answer.is(py::bool_(false))) stop = true;
    } catch (py::error_already_set& e) {
      error = std::move(e);
      stop = true;
    } catch (const std::exception& e) {
      // Nothing may reach the solver from here: it would stop one backend and not another.
      PyErr_SetString(PyExc_RuntimeError, e.what());
      error.emplace();
      stop = true;
    }
  }
};

py::dict stage_dict(const StageResult& st, problem::RecordingPool& recordings,
                    const config::RunConfig& rc, const std::string& warm_start) {
  problem::CollocationNlp& nlp = recordings.get(st.config);
  const backends::SolveResult& r = st.result;
  py::dict d;
  d["label"] = st.label;
  d["status"] = std::string(backends::status_name(r.status));
  d["converged"] = r.converged();
  d["objective"] = r.objective;
  d["iterations"] = r.iterations;
  d["constraint_violation"] = r.constraint_violation;
  d["bound_violation"] = r.bound_violation;
  d["x"] = array(r.x);
  d["lambda"] = array(r.lambda);
  d["z_lower"] = array(r.z_lower);
  d["z_upper"] = array(r.z_upper);
  d["columns"] = io::trajectory_columns(st.config.model);
  std::vector<double> table;
  std::string summary;
  {
    py::gil_scoped_release nogil;  // the KKT test evaluates the NLP
    if (r.x.size() == nlp.num_variables()) table = io::trajectory_table(nlp, r.x);
    summary = nlohmann::json(io::solve_summary(nlp, rc, st, warm_start)).dump();
  }
  const auto cols = static_cast<py::ssize_t>(io::trajectory_columns(st.config.model).size());
  py::array_t<double> t({static_cast<py::ssize_t>(table.size()) / cols, cols});
  std::copy(table.begin(), table.end(), t.mutable_data());
  d["table"] = t;
  d["summary"] = summary;
  d["stage_summary"] = nlohmann::json(io::stage_summary(st)).dump();
  return d;
}

py::dict solve(const Config& given, std::optional<py::dict> warm, std::optional<std::string> out,
               bool pictures, py::object callback) {
  const Config c = given;  // read without the GIL below, while Python may change `given`
  std::optional<StageResult> from;
  if (warm) from = warm_stage(*warm);

  Progress progress;
  progress.callback = std::move(callback);

  problem::RecordingPool recordings;
  strategies::StrategyRun run;
  std::optional<io::SolveJob> job;
  bool written = false;
  std::optional<py::error_already_set> signalled = run_interruptibly(
      [&] {
        job = out ? io::prepare_solve(c.rc, *out)
                  : io::SolveJob{c.rc, io::read_warm_start(c.rc), std::filesystem::path()};
        const config::RunConfig& rc = job->rc;
        backends::SolveOptions so = io::solve_options_of(rc, &progress.stop);
        so.on_iteration = [&progress](const backends::IterationInfo& i) { progress(i); };
        if (from && listed(rc.strategy.type)) {
          const strategies::StrategyRequest request =
              config::strategy_request(rc, so, nullptr, &recordings);
          const auto solver = backends::make_solver(rc.backend);
          run.result =
              strategies::continue_from(&*from, strategies::listed_stages(request), *solver,
                                        rc.strategy.warm_start_mode, {}, &recordings);
        } else {
          std::optional<strategies::StartPoint> start = job->warm;
          if (from) start = strategies::StartPoint{problem::Layout(from->config), from->result.x};
          strategies::StrategyCallbacks callbacks;
          // A race's entrants report through its own callbacks, from their threads.
          callbacks.race.on_iteration = [&progress](std::size_t entrant,
                                                    const backends::IterationInfo& i) {
            progress(i, static_cast<int>(entrant));
          };
          run = strategies::run_strategy(
              config::strategy_request(rc, so, start ? &*start : nullptr, &recordings), callbacks);
        }
        if (out && !io::refused(run)) {
          io::OutputDir dir(job->out);
          io::write_run(dir.file(""), rc, run, recordings, pictures);
          dir.commit();
          written = true;
        }
      },
      progress.stop);
  if (signalled) progress.error = std::move(signalled);
  const config::RunConfig& rc = job->rc;
  const strategies::StrategyResult& sr = run.result;
  py::dict d;
  d["answer"] = stage_dict(sr.answer(), recordings, rc, rc.warm_start);
  py::list stages;
  for (const StageResult& st : sr.stages) {
    stages.append(
        py::module_::import("json").attr("loads")(nlohmann::json(io::stage_summary(st)).dump()));
  }
  d["stages"] = stages;
  d["strategy"] = rc.strategy.type;
  d["backend"] = rc.backend;
  d["converged"] = sr.converged();
  d["iterations"] = sr.iterations();
  d["wall_s"] = run.wall_s();
  d["cpu_s"] = run.cpu_s();
  d["answer_note"] = sr.answer_note;
  d["config"] = config::to_yaml(rc);
  d["path"] = c.path;
  d["out"] = written ? py::object(py::str(job->out.string())) : py::object(py::none());
  if (progress.error) {
    d["error"] = progress.error->value();
  } else {
    d["error"] = py::none();
  }
  return d;
}

}  // namespace

void bind_solve(py::module_& m) {
  m.def("_solve", &solve, py::arg("config"), py::arg("warm") = py::none(),
        py::arg("out") = py::none(), py::arg("pictures") = true, py::arg("callback") = py::none(),
        "The raw solve behind stride.solve: a dict of plain data (stride.solve makes it a "
        "Result).");
}

}  // namespace stride::python
