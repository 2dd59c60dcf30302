"""`stride mpc` over scenario tables, and their tables (issue O).

Three tables of disturbances on the PRR at pi/30:
  tuned        issue M's table, which the controller's constants were chosen on: five scenarios,
               8 instances that differ by 1e-12 in the slope (the noise seed k + 1).
  development  the disturbances issue O tried off that table (masses x0.8 and x1.3, friction
               x0.7, stiffness x0.5, slopes +0.04 and -0.02, pushes of -15 N s at 3.5 s and 25 N s
               at 2 s, noise x2): levers may be judged on it.
  walker       examples/heel-toe-walker.yaml (its own mpc section) as the tuned table's nominal
               scenario: 8 instances that differ by 1e-12 in the slope.
  heldout      other kinds, never used to choose anything: lighter and heavier masses, friction
               both ways, stiffness both ways, the friction's smoothing, slopes both ways, pushes
               of other sizes, times, directions and links, noise x1.5, a combination.
An instance k = 0..3 of the development and held-out tables scales the disturbance's size by
1 + 0.05 (k - 1.5), the model's slope by 1 + 1e-3 k, and seeds the noise with k + 1: instances
that differ by far more than 1e-12.

    python3 bench/mpc_tables.py run BIN OUT TABLE [--load] [-- --set key=value ...]
    python3 bench/mpc_tables.py table OUT TABLE

`run` keeps a finished run (its summary.json); one run at a time; `--load` keeps the other core
busy with a spinning process for the whole table (the load experiment). A run is judged by the
task's whole criterion (summary.json closed_loop.met: every coordinate the task fixes, with
stated tolerances); `travel` counts the travelling coordinate alone, the criterion before O.
"""
import json
import math
import pathlib
import statistics
import subprocess
import sys

SLOPE = math.pi / 30

# name: (instances, list of (key, nominal, value)); a push is ("push", time, link, ix, iy).
TABLES = {
    "tuned": (8, {
        "nominal": [],
        "mass+20%": [("mpc.plant.mass_scale", 1, 1.2)],
        "slope+0.02": [("mpc.plant.slope_offset", 0, 0.02)],
        "push15Ns": [("push", 2, 0, 15, 0)],
        "noise": [("mpc.noise.q", 0, 0.001), ("mpc.noise.qd", 0, 0.01)],
    }),
    "development": (4, {
        "mass x0.8": [("mpc.plant.mass_scale", 1, 0.8)],
        "mass x1.3": [("mpc.plant.mass_scale", 1, 1.3)],
        "friction x0.7": [("mpc.plant.mu_scale", 1, 0.7)],
        "stiffness x0.5": [("mpc.plant.kappa_scale", 1, 0.5)],
        "slope +0.04": [("mpc.plant.slope_offset", 0, 0.04)],
        "slope -0.02": [("mpc.plant.slope_offset", 0, -0.02)],
        "push -15Ns at 3.5s": [("push", 3.5, 0, -15, 0)],
        "push 25Ns at 2s": [("push", 2, 0, 25, 0)],
        "noise x2": [("mpc.noise.q", 0, 0.002), ("mpc.noise.qd", 0, 0.02)],
    }),
    "walker": (8, {
        "walker nominal": [],
    }),
    "heldout": (4, {
        "mass x0.9": [("mpc.plant.mass_scale", 1, 0.9)],
        "mass x1.15": [("mpc.plant.mass_scale", 1, 1.15)],
        "friction x0.8": [("mpc.plant.mu_scale", 1, 0.8)],
        "friction x1.3": [("mpc.plant.mu_scale", 1, 1.3)],
        "stiffness x0.3": [("mpc.plant.kappa_scale", 1, 0.3)],
        "stiffness x2": [("mpc.plant.kappa_scale", 1, 2)],
        "smoothing x2": [("mpc.plant.vhat_scale", 1, 2)],
        "slope +0.03": [("mpc.plant.slope_offset", 0, 0.03)],
        "slope -0.04": [("mpc.plant.slope_offset", 0, -0.04)],
        "push 20Ns at 4.5s": [("push", 4.5, 0, 20, 0)],
        "push -10Ns at 1.5s": [("push", 1.5, 0, -10, 0)],
        "shank push 4Ns at 3s": [("push", 3, 2, 4, 0)],
        "noise x1.5": [("mpc.noise.q", 0, 0.0015), ("mpc.noise.qd", 0, 0.015)],
        "mass x1.1, slope +0.01, noise": [("mpc.plant.mass_scale", 1, 1.1),
                                          ("mpc.plant.slope_offset", 0, 0.01),
                                          ("mpc.noise.q", 0, 0.001), ("mpc.noise.qd", 0, 0.01)],
    }),
}


CONFIGS = {"walker": str(pathlib.Path(__file__).resolve().parent.parent /
                         "examples" / "heel-toe-walker.yaml")}


def instance_args(table, disturbances, k):
    """The --set arguments of instance k."""
    if table in ("tuned", "walker"):
        scale, slope = 1.0, SLOPE * (1 + k * 1e-12)
    else:
        scale, slope = 1 + 0.05 * (k - 1.5), SLOPE * (1 + 1e-3 * k)
    args = ["--set", f"problem.slope={slope!r}", "--set", f"mpc.seed={k + 1}"]
    pushes = []
    for d in disturbances:
        if d[0] == "push":
            _, time, link, ix, iy = d
            pushes.append(f"{{time: {time}, link: {link}, impulse: [{ix * scale!r}, {iy * scale!r}]}}")
        else:
            key, nominal, value = d
            args += ["--set", f"{key}={nominal + (value - nominal) * scale!r}"]
    if pushes:
        args += ["--set", "mpc.pushes=[" + ", ".join(pushes) + "]"]
    return args


def slug(name):
    return "".join(c if c.isalnum() or c in "+-." else "_" for c in name)


def run(binary, out, table, load, extra):
    instances, scenarios = TABLES[table]
    root = pathlib.Path(out) / table
    root.mkdir(parents=True, exist_ok=True)
    spinner = subprocess.Popen([sys.executable, "-c", "while True: pass"]) if load else None
    try:
        for name, disturbances in scenarios.items():
            for k in range(instances):
                d = root / slug(name) / f"k{k}"
                if (d / "summary.json").exists():
                    continue
                config = [CONFIGS[table]] if table in CONFIGS else []
                cmd = [binary, "mpc", "--quiet", "--no-pictures"] + config + \
                    instance_args(table, disturbances, k) + extra + ["--out", str(d)]
                log = root / f"{slug(name)}.k{k}.log"
                with open(log, "w") as f:
                    rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT)
                if rc not in (0, 1):
                    print(f"{table} {name} k{k}: exit {rc} (see {log})")
    finally:
        if spinner:
            spinner.kill()


def median(v):
    return statistics.median(v) if v else float("nan")


def table_md(out, table):
    instances, scenarios = TABLES[table]
    root = pathlib.Path(out) / table
    print("| scenario | runs | MPC: task met | MPC: travel met | MPC: worst coordinate (x its tolerance), "
          "median | open loop, controller's grid: met | open loop, problem.N: met | step ms: median "
          "| step ms: p99, median / worst | overruns per run, median |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    total = [0, 0, 0, 0]
    for name in scenarios:
        runs = [json.load(open(p)) for p in sorted((root / slug(name)).glob("k*/summary.json"))]
        if not runs:
            continue
        ran = [r for r in runs if r["closed_loop"].get("ran", True)]
        c = [r["closed_loop"] for r in ran]
        s = [r["steps"] for r in ran]
        met = sum(x["met"] for x in c)
        travel = sum(x.get("travel_met", x["met"]) for x in c)
        fair = sum(r.get("open_loop", {}).get("met", False) for r in runs)
        coarse = sum(r.get("open_loop_task_grid", {}).get("met", False) for r in runs)
        total = [total[0] + len(runs), total[1] + met, total[2] + travel, total[3] + fair]
        worst = [x.get("worst_ratio", float("nan")) for x in c]
        names = [x.get("worst", "") for x in c]
        common = max(set(names), key=names.count) if names else ""
        print(f"| {name} | {len(runs)} | {met}/{len(runs)} | {travel}/{len(runs)} | "
              f"{common} {median(worst):.2f} | {fair}/{len(runs)} | {coarse}/{len(runs)} | "
              f"{median([x['wall_ms']['median'] for x in s]):.2f} | "
              f"{median([x['wall_ms']['p99'] for x in s]):.2f} / "
              f"{max((x['wall_ms']['p99'] for x in s), default=float('nan')):.2f} | "
              f"{median([x['overruns'] for x in s]):.0f} |")
    if total[0]:
        print(f"\n{table}: task met {total[1]}/{total[0]} ({100 * total[1] / total[0]:.0f} %), "
              f"travel met {total[2]}/{total[0]}, the fair open loop {total[3]}/{total[0]}.")


def main():
    if len(sys.argv) < 4 or sys.argv[1] not in ("run", "table"):
        sys.exit(__doc__)
    if sys.argv[1] == "table":
        table_md(sys.argv[2], sys.argv[3])
        return
    args = sys.argv[2:]
    extra = args[args.index("--") + 1:] if "--" in args else []
    args = args[:args.index("--")] if "--" in args else args
    load = "--load" in args
    args = [a for a in args if a != "--load"]
    binary, out, table = args
    if table not in TABLES:
        sys.exit(f"unknown table {table}: one of {', '.join(TABLES)}")
    run(binary, out, table, load, extra)
    table_md(out, table)


if __name__ == "__main__":
    main()
