"""The proof that a refactoring changed no output (issue P): capture what a `stride` binary writes
for a fixed set of commands, then compare two captures.

    python3 bench/outputs_identical.py capture BIN OUT
    python3 bench/outputs_identical.py diff BEFORE AFTER

`capture` copies BIN to a fixed path first, so that the help texts (which name the binary) are
comparable, and runs: every command's --help, config-reference, --print-config of each strategy
and each example, three refusals, one small solve per strategy (N = 20), a continuation, a
two-backend comparison at N = 10, a six-cell study at N = 10 and a short closed loop of the
ideal controller. `diff` compares every file: text byte for byte; JSON with the keys that hold
times or judge them (cpu, wall, time, _s, ms, overrun) left out; CSV with the columns that hold
times (cpu_s, wall_s, *_ms, overrun, tau: the performance profile's time ratio) left out; the
logs and Markdown tables (which print times) are not compared, their data being the CSVs and
JSONs. The race's losing entrant is stopped by timing (its iterations differ between two runs of
one binary), so solve_race's summary is compared without its entrants. Exit 1 when anything
else differs.
"""
import csv
import json
import pathlib
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
FIXED_BINARY = pathlib.Path("/tmp/stride-outputs-identical/stride")
TIME_WORDS = ("cpu", "wall", "time", "_s", "ms", "overrun")
TIME_COLUMNS = {"cpu_s", "wall_s", "tau", "overrun"}
TIME_COLUMN_ENDINGS = ("_ms",)
STRATEGIES = ("single", "two-stage", "auto", "race")


def run(out, name, args):
    """Runs the fixed binary with `args`, its output and exit code into OUT/name."""
    p = subprocess.run([str(FIXED_BINARY)] + args, capture_output=True, text=True)
    (out / name).write_text(p.stdout + p.stderr + f"exit {p.returncode}\n")


def capture(binary, out):
    out = pathlib.Path(out)
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    FIXED_BINARY.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy2(binary, FIXED_BINARY)
    run(out, "help.txt", ["--help"])
    for c in ("solve", "mpc", "study", "compare", "check-derivatives", "config-reference",
              "ad-demo"):
        run(out, f"help_{c}.txt", [c, "--help"])
    run(out, "config-reference.md", ["config-reference"])
    for s in STRATEGIES:
        run(out, f"print_{s}.yaml", ["solve", "--strategy", s, "--print-config"])
    for f in sorted(EXAMPLES.glob("*.yaml")):
        run(out, f"print_{f.name}", ["solve", str(f), "--print-config"])
    run(out, "refused_continuation.txt", ["solve", "--set", "strategy.type=continuation"])
    run(out, "refused_strategy.txt", ["solve", "--set", "strategy.type=fastest"])
    run(out, "refused_strategy_cli.txt", ["solve", "--strategy", "fastest"])
    for s in STRATEGIES:
        run(out, f"solve_{s}.log", ["solve", "--strategy", s, "--set", "problem.N=20",
                                    "--no-pictures", "--out", str(out / f"solve_{s}")])
    run(out, "solve_continuation.log",
        ["solve", str(EXAMPLES / "steep-slope-two-stage.yaml"), "--set", "problem.N=20",
         "--no-pictures", "--out", str(out / "solve_continuation")])
    run(out, "compare.log", ["compare", "--sizes", "10", "--backends", "ipopt", "slsqp",
                             "--starts", "naive", "--strategies", "single", "two-stage", "auto",
                             "--quiet", "--out", str(out / "compare")])
    run(out, "study.log", ["study", "--grid", str(ROOT / "bench/grids/small_n.yaml"), "--set",
                           "problem.N=10", "--ensemble", "1", "--jobs", "2", "--out",
                           str(out / "study")])
    # The ideal controller (no delay, no binding time limit): a closed loop that does not depend
    # on the machine's speed.
    run(out, "mpc.log", ["mpc", "--quiet", "--no-pictures", "--set", "problem.T=2", "--set",
                         "problem.distance=1", "--set", "problem.N=80", "--set", "mpc.horizon=0.5",
                         "--set", "mpc.intervals=20", "--set", "mpc.control_period=0.025",
                         "--set", "mpc.delay=none", "--set", "mpc.max_iterations=50", "--set",
                         "mpc.max_step_seconds=10", "--set", "mpc.plant.step=0.005", "--out",
                         str(out / "mpc")])
    run(out, "print_mpc.yaml", ["mpc", "--print-config"])
    for f in out.rglob("*"):
        if f.suffix in (".png", ".html"):
            f.unlink()


def without_times(o, path=""):
    if isinstance(o, dict):
        return {k: without_times(v, f"{path}/{k}") for k, v in o.items()
                if not any(w in k for w in TIME_WORDS)}
    if isinstance(o, list):
        return [without_times(v, path) for v in o]
    return o


def load_json(f):
    d = without_times(json.loads(f.read_text()))
    if "solve_race" in f.parts and isinstance(d, dict):
        d.pop("race", None)
        d.pop("entrants", None)
    return d


def load_csv(f):
    rows = list(csv.reader(f.open()))
    if not rows:
        return rows
    keep = [i for i, h in enumerate(rows[0])
            if h not in TIME_COLUMNS and not h.endswith(TIME_COLUMN_ENDINGS)]
    return [[r[i] for i in keep if i < len(r)] for r in rows]


def diff(before, after):
    before, after = pathlib.Path(before), pathlib.Path(after)
    names = {p.relative_to(before) for p in before.rglob("*") if p.is_file()}
    names |= {p.relative_to(after) for p in after.rglob("*") if p.is_file()}
    differ, compared = [], 0
    for n in sorted(names):
        a, b = before / n, after / n
        if n.suffix in (".log", ".md") and n.name != "config-reference.md":
            continue
        if not a.exists() or not b.exists():
            differ.append(f"{n}: only in {'after' if not a.exists() else 'before'}")
            continue
        compared += 1
        if n.suffix == ".json":
            same = load_json(a) == load_json(b)
        elif n.suffix == ".csv":
            same = load_csv(a) == load_csv(b)
        else:
            same = a.read_bytes() == b.read_bytes()
        if not same:
            differ.append(str(n))
    print(f"{compared} files compared, {len(differ)} differ")
    for d in differ:
        print("  " + d)
    return 1 if differ else 0


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "capture":
        capture(sys.argv[2], sys.argv[3])
        return 0
    if len(sys.argv) == 4 and sys.argv[1] == "diff":
        return diff(sys.argv[2], sys.argv[3])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
