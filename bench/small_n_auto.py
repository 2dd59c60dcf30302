"""Auto against the single stage per grid size (issue K), from `stride study` outputs of
bench/grids/small_n.yaml, one per N, in DIR/N<N>/:

    python3 bench/small_n_auto.py DIR > table.md

Per N and slope: instances converged, median and worst J (over the converged instances) and
median CPU s of each; how many of auto's runs added a direct solve and how many kept it as the
answer (summary.json's final_stage); the issue's test (auto converged wherever the single stage
converged, median J at most the single stage's, worst J at most 1.05x its worst) per row."""
import json
import pathlib
import statistics
import sys


def runs(cell):
    return {r["instance"]: r for r in cell["ensemble"]["runs"]}


def direct_solves(study_dir, cell_id, instances):
    """(auto runs with a direct solve, runs whose answer it is), from each run's summary.json."""
    tried = kept = 0
    for k in instances:
        path = study_dir / "cells" / (cell_id if k == 0 else f"{cell_id}.i{k}") / "summary.json"
        if not path.exists():
            continue
        s = json.load(open(path))
        tried += any(st["label"] == "direct" for st in s.get("stages", []))
        kept += s.get("final_stage") == "direct"
    return tried, kept


def summary(rs):
    ok = [r for r in rs.values() if r["converged"]]
    js = [r["objective"] for r in ok]
    cpu = [r["cpu_s"] for r in rs.values()]
    return (len(ok), len(rs), statistics.median(js) if js else float("nan"),
            max(js) if js else float("nan"), statistics.median(cpu))


def main(root):
    dirs = sorted((p for p in pathlib.Path(root).glob("N*") if p.is_dir() and p.name[1:].isdigit()),
                  key=lambda p: int(p.name[1:]))
    print("| N | slope | single: conv, median J, worst J, median CPU s | auto: conv, median J, "
          "worst J, median CPU s | auto's direct solves (kept) | auto passes |")
    print("|---|---|---|---|---|---|")
    failed = 0
    for d in dirs:
        cells = {c["id"]: c for c in json.load(open(d / "study.json"))["cells"]}
        for table in sorted({c["table"] for c in cells.values()}):
            single, auto = runs(cells[table + "_single"]), runs(cells[table + "_auto"])
            s, a = summary(single), summary(auto)
            lost = [k for k, r in single.items() if r["converged"] and not auto[k]["converged"]]
            passes = not lost and a[2] <= s[2] * (1 + 1e-9) and a[3] <= 1.05 * s[3]
            failed += not passes
            slope = cells[table + "_single"]["slope"]
            tried, kept = direct_solves(d, table + "_auto", sorted(auto))
            print(f"| {d.name[1:]} | {slope:.5f} | {s[0]}/{s[1]}, {s[2]:.4f}, {s[3]:.4f}, {s[4]:.2f} "
                  f"| {a[0]}/{a[1]}, {a[2]:.4f}, {a[3]:.4f}, {a[4]:.2f} | {tried} ({kept}) | "
                  f"{'yes' if passes else 'no' + (' (lost instances ' + str(lost) + ')' if lost else '')} |")
    print()
    print(f"rows failing the test: {failed}")


if __name__ == "__main__":
    main(sys.argv[1])
