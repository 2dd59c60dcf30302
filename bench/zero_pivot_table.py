"""Ipopt's cost of a zero-pivot tolerance, from directories of solves (bench/collect_solves.sh),
one per tolerance:

    python3 bench/zero_pivot_table.py 1e-20=DIR_A 1e-13=DIR_B ...

Per tolerance and group of grids: solves converged, iterations (median, total), restoration
iterations, inertia corrections and singular factorizations (totals), median J, total CPU s."""
import json, pathlib, statistics, sys
dirs = sys.argv[1:]
def load(p):
    p = pathlib.Path(p)
    return {d.name: json.load(open(d/'summary.json')) for d in p.iterdir() if (d/'summary.json').exists()}
print("| zero pivot tolerance | grids | converged | iterations: median, total | restoration iterations: total, solves with any | inertia corrections, total | singular factorizations, total | median J | CPU s, total |")
print("|---|---|---|---|---|---|---|---|---|")
for spec in dirs:
    label, path = spec.split('=')
    runs = load(path)
    for grp, pred in (("N = 10-80", lambda n: not n.startswith("N200")), ("N = 200", lambda n: n.startswith("N200"))):
        v = [r for n, r in runs.items() if pred(n)]
        if not v: continue
        conv = sum(r['converged'] for r in v)
        its = [r['iterations'] for r in v]
        rest = [r.get('restoration_iterations', 0) for r in v]
        ic = sum(r['linear_solver'].get('inertia_corrections', 0) for r in v)
        sg = sum(r['linear_solver'].get('singular_factorizations', 0) for r in v)
        J = statistics.median(r['objective'] for r in v if r['converged'])
        cpu = sum(r['cpu_s'] for r in v)
        print(f"| {label} | {grp} | {conv}/{len(v)} | {statistics.median(its):.0f}, {sum(its)} | {sum(rest)}, {sum(1 for x in rest if x)} | {ic} | {sg} | {J:.4f} | {cpu:.0f} |")
