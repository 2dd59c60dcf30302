#!/usr/bin/env python3
"""The strategies x backends matrix from `stride compare` runs whose entrants are named
<backend> (the single solve) and <backend>-<strategy> (bench/suites/strategies.yaml,
paper_strategies.yaml, strategies_heldout.yaml).

For each backend and strategy, over the naive problems of each run: solved (stride's common
test), median CPU s of the solved, median J of the solved, and J against Ipopt's: the least J any
Ipopt entrant reached on the same problem (within 10 %: J <= 1.1 x that), in any of the runs
given (a problem is the model, N, instance and parameter value, so a run without Ipopt entrants,
strategies_slsqp.yaml, is judged against another run's Ipopt). A problem counts once per entrant. Then each backend's best strategy (most solved, then lower median CPU) against the
issue's targets.

Usage: bench/strategy_matrix.py LABEL=DIR/compare.json [LABEL=DIR/compare.json ...]
"""
import json
import statistics
import sys

STRATEGIES = ["single", "two-stage", "continuation", "auto", "race"]
BACKENDS = ["ipopt", "ceres", "slsqp"]


def split(name):
    for b in BACKENDS:
        if name == b:
            return b, "single"
        if name.startswith(b + "-") and name[len(b) + 1:] in STRATEGIES:
            return b, name[len(b) + 1:]
    return None, None


def problem(r):
    return (r["model"], r["N"], r["instance"], r["parameter_value"])


def counted(r):
    return r["start"] == "naive" and not r.get("start_solved") and split(r["solver"])[0]


def cells(runs):
    """(backend, strategy) -> {problem: row}."""
    table = {}
    for r in filter(counted, runs):
        table.setdefault(split(r["solver"]), {})[problem(r)] = r
    return table


def least_ipopt_j(all_runs):
    """The least J any Ipopt entrant of any run reached on each problem."""
    best = {}
    for rows in all_runs:
        for r in filter(counted, rows):
            if split(r["solver"])[0] == "ipopt" and r["solved"]:
                p = problem(r)
                best[p] = min(best.get(p, float("inf")), r["objective"])
    return best


def median(v):
    return statistics.median(v) if v else float("nan")


def summary(rows, ipopt_best):
    solved = [r for r in rows.values() if r["solved"]]
    near = [r for r in solved if problem(r) in ipopt_best
            and r["objective"] <= 1.1 * ipopt_best[problem(r)]]
    return {
        "total": len(rows), "solved": len(solved), "within": len(near),
        "cpu": median([r["cpu_s"] for r in solved]),
        "worst_cpu": max([r["cpu_s"] for r in solved], default=float("nan")),
        "J": median([r["objective"] for r in solved]),
        "time_limit": sum(1 for r in rows.values() if r["status"] == "time_limit"),
    }


def fmt(x, digits=3):
    return "-" if x != x else f"{x:.{digits}g}"


def percent(part, whole):
    return f"{part / whole:.0%}" if whole else "-"


def main(args):
    runs = []
    for a in args:
        label, path = a.split("=", 1)
        with open(path) as f:
            runs.append((label, json.load(f)["runs"]))
    ipopt_best = least_ipopt_j([rows for _, rows in runs])
    for label, rows in runs:
        table = cells(rows)
        print(f"### {label}\n")
        print("| backend | strategy | solved | median CPU s (worst) | median J | J within 10 % of "
              "Ipopt's best | hit the time limit |")
        print("|---|---|---|---|---|---|---|")
        best = {}
        for b in BACKENDS:
            for s in STRATEGIES:
                if (b, s) not in table:
                    continue
                m = summary(table[(b, s)], ipopt_best)
                print(f"| {b} | {s} | {m['solved']}/{m['total']} | {fmt(m['cpu'])} "
                      f"({fmt(m['worst_cpu'])}) | {fmt(m['J'], 4)} | {m['within']}/{m['solved']} "
                      f"| {m['time_limit']} |")
                key = (m["solved"], -m["cpu"] if m["cpu"] == m["cpu"] else float("-inf"))
                if b not in best or key > best[b][0]:
                    best[b] = (key, s, m)
        print()
        print("Each backend's best strategy (most solved, then the lower median CPU):\n")
        for b, (_, s, m) in best.items():
            print(f"- {b}: {s}, solved {m['solved']}/{m['total']} ({percent(m['solved'], m['total'])}),"
                  f" J within 10 % of Ipopt's best on {m['within']}/{m['solved']} "
                  f"({percent(m['within'], m['solved'])})")
        print()


if __name__ == "__main__":
    main(sys.argv[1:])
