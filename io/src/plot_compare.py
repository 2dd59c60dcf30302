"""The pictures of a stride compare run, from its compare.json and profile.csv:
  profile.png      Dolan-More performance profiles (CPU time), one panel per group of starts,
                   a row for the solved and a row for the solved at the best J;
  convergence.png  the convergence map: the share of instances each solver solved, per model
                   and N (columns) and start (rows of each panel).
Usage: python3 plot_compare.py OUTDIR"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KNOWN_COLOURS = {"ipopt": "tab:blue", "ipopt-mumps": "tab:cyan", "ipopt-lbfgs": "tab:purple",
                 "slsqp": "tab:orange", "ceres": "tab:green", "slsqp-plain": "tab:brown",
                 "ceres-plain": "tab:olive"}
OTHER_COLOURS = ["tab:red", "tab:pink", "tab:gray", "black", "gold"]


STRATEGY_LINES = {"two-stage": (0, (5, 2)), "continuation": (0, (1, 1.5)), "auto": (0, (6, 2, 1, 2)),
                  "race": (0, (3, 1, 1, 1, 1, 1))}


def styles(solvers):
    """Each entrant's (colour, line style): a strategy entrant takes its backend's colour and a
    dashed line of its strategy's kind; another entrant a colour of its own."""
    others = iter(OTHER_COLOURS * 4)
    out = {}
    for s in solvers:
        name, strategy = s["name"], s.get("strategy")
        if strategy:
            kind = strategy.strip("{}").split(",")[0].replace("type:", "").strip()
            base = KNOWN_COLOURS.get(s["backend"]) or next(others)
            out[name] = (base, STRATEGY_LINES.get(kind, (0, (2, 2))))
        else:
            out[name] = (KNOWN_COLOURS.get(name) or next(others), "-")
    return out


GROUP_TITLES = {"all": "every start", "near": "near starts (a neighbour's optimum)",
                "relaxed": "relaxed start (kappa/8, x only)", "naive": "the naive guess"}


MEASURE_TITLES = {"solved": "solved", "best_objective": "solved at the best J (within 1 %)"}


def read_profiles(out):
    """profiles[measure][group][solver] = [(tau, fraction), ...]"""
    profiles = {}
    with open(os.path.join(out, "profile.csv")) as f:
        for row in csv.DictReader(f):
            series = (profiles.setdefault(row["measure"], {}).setdefault(row["group"], {})
                      .setdefault(row["solver"], []))
            series.append((float(row["tau"]), float(row["fraction"])))
    return profiles


def plot_profiles(out, entrants, profiles):
    solvers = [e["name"] for e in entrants]
    measures = [m for m in MEASURE_TITLES if m in profiles]
    groups = list(profiles[measures[0]]) if measures else []
    if not groups:
        return
    fig, axes = plt.subplots(len(measures), len(groups),
                             figsize=(max(6.0, 4.6 * len(groups)), 3.7 * len(measures) + 0.6),
                             squeeze=False)
    style = styles(entrants)
    for row, measure in zip(axes, measures):
        for ax, group in zip(row, groups):
            series = profiles[measure].get(group, {})
            tau_max = 2.0
            for pts in series.values():
                for tau, _ in pts:
                    tau_max = max(tau_max, tau)
            tau_max *= 1.5
            for s in solvers:
                pts = series.get(s, [])
                if not pts:
                    continue
                taus = [p[0] for p in pts] + [tau_max]
                fracs = [p[1] for p in pts] + [pts[-1][1]]
                ax.step(taus, fracs, where="post", color=style[s][0], linestyle=style[s][1],
                        label=s, linewidth=1.8)
            ax.set_xscale("log", base=2)
            ax.set_xlim(1, tau_max)
            ax.set_ylim(-0.02, 1.02)
            ax.set_xlabel("tau: within this factor of the fastest")
            ax.set_title(f"{GROUP_TITLES.get(group, group)}\n{MEASURE_TITLES[measure]}",
                         fontsize=9)
            ax.grid(True, which="both", alpha=0.3)
        row[0].set_ylabel("share of problems")
    handles, labels = [], []
    for ax in axes.flat:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=min(len(labels), 6),
               frameon=False)
    fig.suptitle("Performance profiles (Dolan-More), CPU time", fontsize=11)
    legend_rows = (len(labels) + 5) // 6
    fig.tight_layout(rect=(0, 0.04 + 0.035 * legend_rows, 1, 0.95))
    fig.savefig(os.path.join(out, "profile.png"), dpi=110)
    plt.close(fig)


def plot_convergence(out, data):
    runs = data["runs"]
    solvers = [s["name"] for s in data["solvers"]]
    starts = data["starts"]
    columns = []
    for m in data["models"]:
        for n in data["sizes"]:
            columns.append((m["name"], n))
    # Panels in rows of at most four, each wide enough for its columns and its title.
    ncols = min(4, len(solvers))
    nrows = (len(solvers) + ncols - 1) // ncols
    panel_w = max(2.8, 0.6 * len(columns) + 1.4)
    panel_h = max(1.6, 0.42 * len(starts) + 1.3)
    # At least as wide as the title.
    fig, axes = plt.subplots(nrows, ncols,
                             figsize=(max(6.4, panel_w * ncols + 0.6), panel_h * nrows + 0.8),
                             squeeze=False)
    for ax in axes.flat[len(solvers):]:
        ax.axis("off")
    for ax, s in zip(axes.flat, solvers):
        grid = []
        for st in starts:
            row = []
            for model, n in columns:
                mine = [r for r in runs if r["solver"] == s and r["start"] == st
                        and r["model"] == model and r["N"] == n and not r["start_solved"]]
                row.append(sum(r["solved"] for r in mine) / len(mine) if mine else math.nan)
            grid.append(row)
        ax.imshow(grid, vmin=0, vmax=1, cmap="RdYlGn", aspect="auto")
        for i, row in enumerate(grid):
            for j, v in enumerate(row):
                if not math.isnan(v):
                    ax.text(j, i, f"{v:.0%}" if v not in (0, 1) else ("all" if v else "0"),
                            ha="center", va="center", fontsize=7)
        ax.set_xticks(range(len(columns)))
        ax.set_xticklabels([f"{m}\nN {n}" for m, n in columns], fontsize=7)
        ax.set_yticks(range(len(starts)))
        ax.set_yticklabels(starts, fontsize=8)
        ax.set_title(s, fontsize=10)
    fig.suptitle("Convergence map: share of instances solved (stride's common test)", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    fig.savefig(os.path.join(out, "convergence.png"), dpi=110)
    plt.close(fig)


def main(out):
    with open(os.path.join(out, "compare.json")) as f:
        data = json.load(f)
    plot_profiles(out, data["solvers"], read_profiles(out))
    plot_convergence(out, data)


if __name__ == "__main__":
    main(sys.argv[1])
