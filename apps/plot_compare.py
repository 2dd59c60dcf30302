"""compare.png: wall time and max constraint violation against N, one line per backend, from a
stride compare run. Usage: python3 plot_compare.py OUTDIR   (reads compare.json)"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"ipopt": "tab:blue", "slsqp": "tab:orange", "ceres": "tab:green"}


def main(out):
    with open(os.path.join(out, "compare.json")) as f:
        runs = json.load(f)["runs"]
    series = []
    for r in runs:
        key = (r["backend"], r.get("start", "naive"))
        if key not in series:
            series.append(key)
    fig, (ax_t, ax_v) = plt.subplots(1, 2, figsize=(11, 4.2))
    for b, start in series:
        mine = [r for r in runs if r["backend"] == b and r.get("start", "naive") == start]
        colour = COLOURS.get(b)
        style = "-" if start == "naive" else "--"
        label = f"{b} ({start} start)"
        ax_t.plot([r["N"] for r in mine], [max(r["wall_s"], 1e-3) for r in mine], style,
                  color=colour, label=label)
        for r in mine:
            marker = "o" if r["converged"] else "x"
            ax_t.plot(r["N"], max(r["wall_s"], 1e-3), marker, color=colour, markersize=7)
            if r["constraint_violation"] is not None:
                ax_v.plot(r["N"], max(r["constraint_violation"], 1e-16), marker, color=colour,
                          markersize=7)
        pts = [(r["N"], max(r["constraint_violation"], 1e-16)) for r in mine
               if r["constraint_violation"] is not None]
        if pts:
            ax_v.plot([p[0] for p in pts], [p[1] for p in pts], style, color=colour, label=label)
    limit = runs[0]["time_limit_s"] if runs else None
    if limit:
        ax_t.axhline(limit, color="grey", linestyle=":", label=f"time limit {limit:g} s")
    sizes = sorted({r["N"] for r in runs})
    for ax in (ax_t, ax_v):
        ax.set_xscale("log")
        ax.set_xticks(sizes)
        ax.set_xticklabels([str(n) for n in sizes])
        ax.minorticks_off()
        ax.set_yscale("log")
        ax.set_xlabel("N (intervals)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    ax_t.set_ylabel("wall time (s)")
    ax_t.set_title("time to the solver's answer (o converged, x not)")
    ax_v.set_ylabel("max constraint violation")
    ax_v.set_title("constraint violation at the returned point")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "compare.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
