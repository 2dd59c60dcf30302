#!/usr/bin/env python3
""""Solved" before and after stride's common first-order test, per solver, from one `stride
compare` output (compare.json of a run with the test, issue N):

- before: the rule up to issue M, the solver's own "converged" (status converged or acceptable)
  with the recomputed violation of the constraints and bounds at most 1e-6;
- after: the common test (feasible to 1e-6 and KKT to 1e-6 at the returned point, the same for
  every solver), i.e. compare.json's `solved`.

Also: rows solved before but not after (the solver's own test passed a point that is no KKT
point), and after but not before (the solver stopped on a limit at a KKT point), per group of
starts; and, with a second argument, the committed counts of an earlier run (its `solved`).
Rows whose start was already a solution are left out, as the report leaves them out.

Usage: bench/kkt_before_after.py RUN/compare.json [EARLIER/compare.json]
"""
import json
import sys


def group(start):
    return "near" if start.startswith("near_") else start


def before(r):
    return (r["status"] in ("converged", "acceptable") and r["objective"] is not None
            and max(r["constraint_violation"], r["bound_violation"]) <= 1e-6)


def main(path, earlier=None):
    with open(path) as f:
        runs = [r for r in json.load(f)["runs"] if not r.get("start_solved")]
    solvers = []
    for r in runs:
        if r["solver"] not in solvers:
            solvers.append(r["solver"])
    old = {}
    if earlier:
        with open(earlier) as f:
            for r in json.load(f)["runs"]:
                old.setdefault(r["solver"], [0, 0])
                old[r["solver"]][0] += r["solved"]
                old[r["solver"]][1] += 1
    print("| solver | solves | solved before (own test + violation <= 1e-6) | solved after "
          "(common test) | before, not after | after, not before | worst KKT residual of "
          "the before-solved |" + (" earlier run: solved |" if earlier else ""))
    print("|---|---|---|---|---|---|---|" + ("---|" if earlier else ""))
    for s in solvers:
        mine = [r for r in runs if r["solver"] == s]
        b = [r for r in mine if before(r)]
        a = [r for r in mine if r["solved"]]
        lost = [r for r in b if not r["solved"]]
        gained = [r for r in a if not before(r)]
        worst = max((r["kkt_residual"] for r in b if r["kkt_residual"] is not None), default=None)
        line = (f"| {s} | {len(mine)} | {len(b)} | {len(a)} | {len(lost)} | {len(gained)} | "
                f"{worst:.1e} |" if worst is not None else
                f"| {s} | {len(mine)} | {len(b)} | {len(a)} | {len(lost)} | {len(gained)} | - |")
        if earlier:
            o = old.get(s)
            line += f" {o[0]}/{o[1]} |" if o else " - |"
        print(line)
    print()
    print("Solved before but not after, by group of starts:\n")
    print("| solver | naive | relaxed | near |")
    print("|---|---|---|---|")
    for s in solvers:
        cells = []
        for g in ("naive", "relaxed", "near"):
            rows = [r for r in runs if r["solver"] == s and group(r["start"]) == g]
            lost = [r for r in rows if before(r) and not r["solved"]]
            cells.append(f"{len(lost)}/{len(rows)}" if rows else "-")
        print(f"| {s} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(*sys.argv[1:])
