"""mpc.png of a `stride mpc` output directory: the travelling coordinate and the joints,
planned (offline optimum) against executed (closed loop) and replayed open loop, the controls,
and the distribution of the steps' compute time against the control period."""
import csv
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = pathlib.Path(sys.argv[1])
summary = json.load(open(out / "summary.json"))


def number(text):
    try:
        return float(text)
    except ValueError:
        return text  # a status word


def table(name):
    path = out / name
    if not path.exists():
        return None
    rows = list(csv.DictReader(open(path)))
    return {k: [number(r[k]) for r in rows] for k in rows[0]} if rows else None


plan, closed, open_loop = table("plan.csv"), table("closed_loop.csv"), table("open_loop.csv")
open_coarse = table("open_loop_task_grid.csv")
steps = table("steps.csv")
columns = summary["columns"]
travel = columns["travel"]
joints = [c for c in columns["positions"] if c != travel]
controls = columns["controls"]

fig, axes = plt.subplots(2, 2, figsize=(12, 8))
for ax, names, title in ((axes[0][0], [travel], f"travel ({travel})"),
                         (axes[0][1], joints, "joint positions")):
    for c in names:
        if plan:
            ax.plot(plan["t"], plan[c], "k--", lw=1, label=f"{c} planned")
        if closed:
            ax.plot(closed["t"], closed[c], lw=1.5, label=f"{c} MPC")
        if open_loop:
            ax.plot(open_loop["t"], open_loop[c], ":", lw=1, label=f"{c} open loop")
        if open_coarse:
            n = summary["open_loop_task_grid"]["plan_N"]
            ax.plot(open_coarse["t"], open_coarse[c], ":", lw=0.8, alpha=0.6,
                    label=f"{c} open loop, N = {n}")
    ax.set_title(title)
    ax.set_xlabel("t (s)")
    ax.legend(fontsize=7)
ax = axes[1][0]
for c in controls:
    if closed:
        ax.step(closed["t"], closed[c], where="post", lw=1, label=f"{c} MPC")
    if plan:
        ax.step(plan["t"], plan[c], "--", where="post", lw=0.8, label=f"{c} planned")
ax.set_title("controls")
ax.set_xlabel("t (s)")
ax.legend(fontsize=7)
ax = axes[1][1]
period_ms = 1e3 * summary["mpc"]["control_period"]
if steps:
    ax.hist(steps["wall_ms"], bins=40)
    ax.axvline(period_ms, color="r", lw=1, label=f"control period {period_ms:g} ms")
    st = summary["steps"]["wall_ms"]
    ax.set_title(f"step time: median {st['median']:.1f} ms, p99 {st['p99']:.1f}, max {st['max']:.1f}")
    ax.legend(fontsize=7)
ax.set_xlabel("wall ms per step")
loop = summary["closed_loop"]
if not loop["ran"]:
    verdict = f"no closed loop ({loop['reason']})"
elif loop["interrupted"]:
    verdict = f"closed loop interrupted at t = {loop['time_reached']:.2f} s"
else:
    verdict = f"closed loop {'met' if loop['met'] else 'did not meet'} the task"
if "open_loop" in summary:
    verdict += f"; open loop {'met' if summary['open_loop']['met'] else 'did not'}"
fig.suptitle(f"stride mpc: {verdict}")
fig.tight_layout()
fig.savefig(out / "mpc.png", dpi=110)
