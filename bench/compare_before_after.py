"""The before/after table of the solver comparison (issue J) from two `stride compare` outputs
of the same suite: one through the tuned adapters, one through the plain ones.

    python3 bench/compare_before_after.py AFTER_DIR BEFORE_DIR > table.md

Prints, per solver and group of starts, how many problems were solved (converged with the
recomputed violation <= 1e-6) and how many to 1e-8 (the issue's target), the targets' check,
the near starts whose making Ipopt solve itself failed, and the tuned/held-out split (instance 0
of every model and size was where the adapters' settings were tried; instances 1-3 were not)."""
import json
import sys


def runs(out):
    with open(f"{out}/compare.json") as f:
        return json.load(f)["runs"]


def group(start):
    return "near" if start.startswith("near_") else start


def tally(rows, strict=False):
    ok = [r for r in rows if r["solved"] and (not strict or r["constraint_violation"] <= 1e-8)]
    return len(ok), len(rows)


def fraction(n, d):
    return f"{n}/{d} ({100.0 * n / d:.0f} %)" if d else "-"


def main(after_dir, before_dir):
    rows = runs(after_dir) + runs(before_dir)
    solvers = []
    for r in rows:
        if r["solver"] not in solvers:
            solvers.append(r["solver"])
    groups = ["naive", "relaxed", "near"]
    print("| solver | " + " | ".join(f"{g} solved | {g} <= 1e-8" for g in groups) + " |")
    print("|---|" + "---|---|" * len(groups))
    for s in solvers:
        cells = []
        for g in groups:
            mine = [r for r in rows if r["solver"] == s and group(r["start"]) == g]
            cells.append(fraction(*tally(mine)))
            cells.append(fraction(*tally(mine, strict=True)))
        print(f"| {s} | " + " | ".join(cells) + " |")
    print()
    print("Near starts whose making solve converged (the others start from a point that is no "
          "neighbour's optimum):")
    print()
    print("| solver | near, start converged: solved <= 1e-8 | instance 0 (tuned on) | instances 1-3 "
          "(held out) |")
    print("|---|---|---|---|")
    for s in solvers:
        mine = [r for r in rows if r["solver"] == s and group(r["start"]) == "near"
                and r["start_status"] in ("converged", "acceptable")]
        tuned = [r for r in mine if r["instance"] == 0]
        held = [r for r in mine if r["instance"] != 0]
        print(f"| {s} | {fraction(*tally(mine, True))} | {fraction(*tally(tuned, True))} | "
              f"{fraction(*tally(held, True))} |")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
