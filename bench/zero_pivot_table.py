"""Ipopt's cost of a zero-pivot tolerance, from the `stride study` runs of bench/zero_pivot.sh,
one directory per tolerance:

    python3 bench/zero_pivot_table.py 1e-20=OUT/1e-20 1e-13=OUT/1e-13 ...

Per tolerance and group of grids (the single stage): solves converged, iterations (median,
total), restoration iterations, inertia corrections and singular factorizations (totals), median
J, total CPU s; then a line per tolerance for auto at N = 200 (converged, total iterations,
median J overall and by slope, worst J)."""
import json, pathlib, statistics, sys


def cells(run_dir):
    """Every cell's summary.json of one study run, by cell name (slope1_single.i2, ...)."""
    root = pathlib.Path(run_dir) / 'cells'
    return {d.name: json.load(open(d / 'summary.json'))
            for d in sorted(root.iterdir()) if d.is_dir() and (d / 'summary.json').exists()}


def single_rows(label, tol_dir):
    groups = (("N = 10-80", [f"N{n}" for n in (10, 15, 20, 25, 30, 40, 60, 80)]), ("N = 200", ["N200"]))
    for grp, runs in groups:
        v = [s for r in runs if (pathlib.Path(tol_dir) / r).exists() for s in cells(pathlib.Path(tol_dir) / r).values()]
        if not v:
            continue
        conv = sum(r['converged'] for r in v)
        its = [r['iterations'] for r in v]
        rest = [r.get('restoration_iterations', 0) for r in v]
        ic = sum(r['linear_solver'].get('inertia_corrections', 0) for r in v)
        sg = sum(r['linear_solver'].get('singular_factorizations', 0) for r in v)
        J = statistics.median(r['objective'] for r in v if r['converged'])
        cpu = sum(r['cpu_s'] for r in v)
        print(f"| {label} | {grp} | {conv}/{len(v)} | {statistics.median(its):.0f}, {sum(its)} | "
              f"{sum(rest)}, {sum(1 for x in rest if x)} | {ic} | {sg} | {J:.4f} | {cpu:.0f} |")


def auto_line(label, tol_dir):
    d = pathlib.Path(tol_dir) / 'auto200'
    if not d.exists():
        return None
    runs = cells(d)
    conv = sum(r['converged'] for r in runs.values())
    its = sum(r['total_iterations'] for r in runs.values())
    by_slope = {}
    for name, r in runs.items():
        if r['converged']:
            by_slope.setdefault(name.split('_')[0], []).append(r['objective'])
    Js = [j for v in by_slope.values() for j in v]
    slopes = ", ".join(f"{statistics.median(by_slope[k]):.4f}" for k in sorted(by_slope))
    return (f"{label} {conv}/{len(runs)}, total iterations {its}, median J {statistics.median(Js):.4f} "
            f"(by slope {slopes}), worst {max(Js):.4f}")


print("| zero pivot tolerance | grids | converged | iterations: median, total | restoration "
      "iterations: total, solves with any | inertia corrections, total | singular factorizations, "
      "total | median J | CPU s, total |")
print("|---|---|---|---|---|---|---|---|---|")
autos = []
for spec in sys.argv[1:]:
    label, path = spec.split('=')
    single_rows(label, path)
    if (line := auto_line(label, path)):
        autos.append(line)
if autos:
    print("\nAuto at N = 200 (48 solves each): " + "; ".join(autos) + ".")
