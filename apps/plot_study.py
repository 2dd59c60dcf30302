"""study.png: total CPU time per cell of a stride study (a heat map per kappa' for the paper's grid,
time and objective against the slope for a grid with auto cells, bars otherwise). Usage: python3 plot_study.py OUTDIR   (reads study.json)"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    with open(os.path.join(out, "study.json")) as f:
        study = json.load(f)
    cells = {c["id"]: c for c in study["cells"]}
    paper = any(c["table"] in ("T2", "T3", "T4") for c in cells.values())
    if paper:
        fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
        ref = cells.get("reference", {}).get("cpu_s")
        # One colour scale for the three tables, so that colours compare across them.
        times = [c["cpu_s"] for c in cells.values()
                 if c["table"] in ("T2", "T3", "T4") and "cpu_s" in c and not c.get("stage1_failed")]
        vmin, vmax = (min(times), max(times)) if times else (0, 1)
        for ax, (table, kf, title) in zip(axes, [("T2", "1", "kappa' = kappa"),
                                                  ("T3", "0.5", "kappa' = kappa/2"),
                                                  ("T4", "0.25", "kappa' = kappa/4")]):
            grid, text = [], []
            for n1 in (75, 100, 125):
                row, trow = [], []
                for vf in ("1", "2", "4"):
                    c = cells.get(f"{table}_N{n1}_k{kf}_v{vf}")
                    if c is None or c.get("stage1_failed") or "cpu_s" not in c:
                        row.append(float("nan"))
                        trow.append("FAILED" if c is not None else "-")
                    else:
                        row.append(c["cpu_s"])
                        trow.append(f"{c['cpu_s']:.1f} s")
                grid.append(row)
                text.append(trow)
            im = ax.imshow(grid, cmap="viridis_r", vmin=vmin, vmax=vmax)
            for i in range(3):
                for j in range(3):
                    v = grid[i][j]
                    light = v == v and (v - vmin) < 0.5 * (vmax - vmin)  # yellow end of viridis_r
                    ax.text(j, i, text[i][j], ha="center", va="center",
                            color="k" if light else "w", fontsize=9)
            ax.set_xticks(range(3), ["vhat", "2 vhat", "4 vhat"])
            ax.set_yticks(range(3), ["N' = 75", "N' = 100", "N' = 125"])
            ax.set_title(title)
            fig.colorbar(im, ax=ax, shrink=0.8, label="total CPU s")
        fig.suptitle("stride study: two-stage CPU time per cell" +
                     (f" (single-stage reference: {ref:.1f} s)" if ref else ""))
    elif any(c.get("automatic") for c in cells.values()):
        # A sweep over slopes: time and objective against the slope, one line per strategy.
        fig, (ax_t, ax_j) = plt.subplots(1, 2, figsize=(12, 4.2))
        kinds = [("single stage", lambda c: not c["two_stage"] and not c.get("automatic"), "tab:gray", "o"),
                 ("auto", lambda c: c.get("automatic"), "tab:green", "s"),
                 ("two-stage", lambda c: c["two_stage"], "tab:blue", "^")]
        for label, pick, colour, marker in kinds:
            pts = sorted((c["slope"], c["cpu_s"], c["objective"]) for c in cells.values()
                         if pick(c) and c.get("converged") and "cpu_s" in c)
            if not pts:
                continue
            xs = [p[0] for p in pts]
            ax_t.plot(xs, [p[1] for p in pts], marker=marker, ls="-" if label != "two-stage" else "",
                      color=colour, label=label)
            ax_j.plot(xs, [p[2] for p in pts], marker=marker, ls="-" if label != "two-stage" else "",
                      color=colour, label=label)
        # The spec's three slopes, where the issue sets the auto targets.
        lo = min(c["slope"] for c in cells.values())
        hi = max(c["slope"] for c in cells.values())
        for name, slope in (("pi/60", math.pi / 60), ("pi/30", math.pi / 30), ("pi/15", math.pi / 15)):
            if lo - 1e-9 <= slope <= hi + 1e-9:
                for ax in (ax_t, ax_j):
                    ax.axvline(slope, color="k", ls=":", lw=0.8, alpha=0.5)
                ax_j.annotate(name, (slope, 1), xycoords=("data", "axes fraction"),
                              xytext=(2, -12), textcoords="offset points", fontsize=8)
        ax_t.set_yscale("log")
        ax_t.set_xlabel("slope (rad)")
        ax_t.set_ylabel("total CPU s (log)")
        ax_t.set_title("time per solve (converged)")
        ax_j.set_xlabel("slope (rad)")
        ax_j.set_ylabel("objective J")
        ax_j.set_title("objective reached")
        for ax in (ax_t, ax_j):
            ax.grid(alpha=0.3)
            ax.legend()
        fig.suptitle("stride study: strategies across slopes")
    else:
        fig, ax = plt.subplots(figsize=(max(6, 0.6 * len(cells)), 4))
        ids = list(cells)
        vals = [cells[i].get("cpu_s", 0) for i in ids]
        ax.bar(range(len(ids)), vals, color=["tab:gray" if not cells[i]["two_stage"] else "tab:blue" for i in ids])
        ax.set_xticks(range(len(ids)), ids, rotation=60, ha="right", fontsize=8)
        ax.set_ylabel("total CPU s")
        ax.set_title("stride study: CPU time per cell (gray: single stage)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "study.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
