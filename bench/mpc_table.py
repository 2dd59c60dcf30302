"""The scenario table of bench/mpc_scenarios.sh: per scenario, the closed loop and the open-loop
replay over the instances (task met, median and worst |position error| and speed at T), and the
closed loop's step times (median of the runs' medians, worst p99 and max), overruns and real-time
factor.

    python3 bench/mpc_table.py OUT"""
import json, pathlib, statistics, sys

root = pathlib.Path(sys.argv[1])
print("| scenario | runs | MPC: task met | MPC: position error, median / worst (m) | MPC: speed at T, median / worst (m/s) | open loop: task met | open loop: position error, median / worst (m) | step ms: median | step ms: p99, median / worst | max | overruns per run, median | real-time factor, median |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for name in ("nominal", "mass+20%", "slope+0.02", "push15Ns", "noise"):
    runs = [json.load(open(p)) for p in sorted((root / name).glob("k*/summary.json"))]
    if not runs:
        continue
    c = [r["closed_loop"] for r in runs]
    o = [r["open_loop"] for r in runs]
    s = [r["steps"] for r in runs]
    ce = [abs(x["position_error"]) for x in c]
    cv = [x["speed"] for x in c]
    oe = [abs(x["position_error"]) for x in o]
    print(f"| {name} | {len(runs)} | {sum(x['met'] for x in c)}/{len(runs)} | "
          f"{statistics.median(ce):.4f} / {max(ce):.4f} | {statistics.median(cv):.4f} / {max(cv):.4f} | "
          f"{sum(x['met'] for x in o)}/{len(runs)} | {statistics.median(oe):.3f} / {max(oe):.3f} | "
          f"{statistics.median(x['wall_ms']['median'] for x in s):.2f} | "
          f"{statistics.median(x['wall_ms']['p99'] for x in s):.2f} / {max(x['wall_ms']['p99'] for x in s):.2f} | "
          f"{max(x['wall_ms']['max'] for x in s):.2f} | {statistics.median(x['overruns'] for x in s):.0f} | "
          f"{statistics.median(x['real_time_factor'] for x in s):.2f} |")
