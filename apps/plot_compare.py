"""The pictures of a stride compare run, from its compare.json and profile.csv:
  profile.png      Dolan-More performance profiles (CPU time), one panel per group of starts;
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


def colours(solvers):
    others = iter(OTHER_COLOURS * 4)
    return {s: KNOWN_COLOURS.get(s) or next(others) for s in solvers}
GROUP_TITLES = {"all": "every start", "near": "near starts (a neighbour's optimum)",
                "relaxed": "relaxed start (kappa/8, x only)", "naive": "the naive guess"}


def read_profiles(out):
    profiles = {}
    with open(os.path.join(out, "profile.csv")) as f:
        for row in csv.DictReader(f):
            series = profiles.setdefault(row["group"], {}).setdefault(row["solver"], [])
            series.append((float(row["tau"]), float(row["fraction"])))
    return profiles


def plot_profiles(out, solvers, profiles):
    groups = list(profiles)
    cols = 2 if len(groups) == 4 else len(groups)
    rows = (len(groups) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.9 * rows), squeeze=False)
    colour = colours(solvers)
    flat = [ax for row in axes for ax in row]
    for ax in flat[len(groups):]:
        ax.axis("off")
    for ax, group in zip(flat, groups):
        tau_max = 2.0
        for s in solvers:
            for tau, _ in profiles[group].get(s, []):
                tau_max = max(tau_max, tau)
        tau_max *= 1.5
        for s in solvers:
            pts = profiles[group].get(s, [])
            if not pts:
                continue
            taus = [p[0] for p in pts] + [tau_max]
            fracs = [p[1] for p in pts] + [pts[-1][1]]
            ax.step(taus, fracs, where="post", color=colour[s], label=s, linewidth=1.8)
        ax.set_xscale("log", base=2)
        ax.set_xlim(1, tau_max)
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlabel("tau: within this factor of the fastest")
        ax.set_title(GROUP_TITLES.get(group, group), fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    for row in axes:
        row[0].set_ylabel("share of problems solved")
    flat[len(groups) - 1].legend(fontsize=8, loc="lower right")
    fig.suptitle("Performance profiles (Dolan-More), CPU time", fontsize=11)
    fig.tight_layout()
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
    fig, axes = plt.subplots(1, len(solvers), figsize=(0.55 * len(columns) * len(solvers) + 2,
                                                       0.45 * len(starts) + 2.2),
                             squeeze=False, sharey=True)
    for ax, s in zip(axes[0], solvers):
        grid = []
        for st in starts:
            row = []
            for model, n in columns:
                mine = [r for r in runs if r["solver"] == s and r["start"] == st
                        and r["model"] == model and r["N"] == n]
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
    fig.suptitle("Convergence map: share of instances solved", fontsize=11)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "convergence.png"), dpi=110)
    plt.close(fig)


def main(out):
    with open(os.path.join(out, "compare.json")) as f:
        data = json.load(f)
    solvers = [s["name"] for s in data["solvers"]]
    plot_profiles(out, solvers, read_profiles(out))
    plot_convergence(out, data)


if __name__ == "__main__":
    main(sys.argv[1])
