"""Pictures of a stride solve: trajectory.png (like the paper's Fig. 5) and frames.png (Fig. 4).

Usage: python3 plot_solution.py OUTDIR   (reads summary.json, trajectory.csv, skeleton.csv)
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402 (matplotlib's own dependency)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(v) for v in r] for r in rows[1:] if r]
    return header, data


def main(out):
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    slope = summary["parameters"]["slope"]
    header, data = read_csv(os.path.join(out, "trajectory.csv"))
    col = {name: [row[i] for row in data] for i, name in enumerate(header)}
    t = col["t"]
    n = summary["model"]["dof"]
    q_names, qd_names = header[1 : 1 + n], header[1 + n : 1 + 2 * n]
    rest = header[1 + 2 * n :]
    u_names = [c for c in rest if c.startswith("u")]
    f_names = [c for c in rest if not c.startswith("u")]

    fig = plt.figure(figsize=(11, 8.2))
    grid = fig.add_gridspec(3, 2, height_ratios=[3, 3, 1.1])
    ax = [[fig.add_subplot(grid[r, c]) for c in range(2)] for r in range(2)]
    for a in [ax[0][1], ax[1][0], ax[1][1]]:
        a.sharex(ax[0][0])
    ax = np.array(ax)
    for name in q_names:
        ax[0, 0].plot(t, col[name], label=name)
    ax[0, 0].set_title("configuration q (m, rad)")
    for name in qd_names:
        ax[0, 1].plot(t, col[name], label=name)
    ax[0, 1].set_title("velocities qd (m/s, rad/s)")
    for name in u_names:
        ax[1, 0].step(t, col[name], where="post", label=name)
    ax[1, 0].set_title("joint torques u (N m)")
    for name in f_names:
        ax[1, 1].step(t, col[name], where="post", label=name)
    ax[1, 1].set_title("contact force fC = (ft, fn) (N)")
    for a in ax.flat:
        a.grid(alpha=0.3)
        a.legend(loc="best", fontsize=8)
    # The gait: when each contact carries load (fn above 1 % of the largest normal force).
    phases = fig.add_subplot(grid[2, :], sharex=ax[0, 0])
    normal = [c for c in f_names if c.startswith("fn")]
    peak = max([max(col[c]) for c in normal] + [0.0])
    for row, name in enumerate(normal):
        loaded = [v > 0.01 * peak for v in col[name]]
        spans, start = [], None
        for k, on in enumerate(loaded + [False]):
            if on and start is None:
                start = k
            elif not on and start is not None:
                end = t[k] if k < len(t) else t[-1]
                spans.append((t[start], end - t[start]))
                start = None
        phases.broken_barh(spans, (row - 0.35, 0.7), color="tab:brown")
    phases.set_yticks(range(len(normal)))
    phases.set_yticklabels([c[2:].lstrip("_") or c for c in normal], fontsize=8)
    phases.set_ylim(-0.6, len(normal) - 0.4)
    phases.set_title("stance: fn above 1 % of its peak", fontsize=9)
    phases.set_xlabel("t (s)")
    phases.grid(alpha=0.3, axis="x")
    status = summary["status"]
    fig.suptitle(
        f"stride: {summary['problem']}  N = {summary['parameters']['N']}, "
        f"objective {summary['objective']:.5f}, {summary['iterations']} iterations ({status})"
    )
    fig.tight_layout()
    fig.savefig(os.path.join(out, "trajectory.png"), dpi=110)
    plt.close(fig)

    sk_header, sk = read_csv(os.path.join(out, "skeleton.csv"))
    chain = summary["model"]["chain_points"]
    # The pairs of points the figure joins; a summary written before trees has the polyline.
    segments = summary["model"].get("segments") or [[i, i + 1] for i in range(chain - 1)]
    c, s = math.cos(slope), math.sin(slope)

    def world(x, y):
        return x * c - y * s, x * s + y * c

    fig, ax = plt.subplots(figsize=(12, 4.5))
    every = max(1, len(sk) // 40)
    xs_all = []
    for k, row in enumerate(sk):
        pts = [world(row[1 + 2 * i], row[2 + 2 * i]) for i in range((len(row) - 1) // 2)]
        xs_all += [p[0] for p in pts]
        first, last = k == 0, k == len(sk) - 1
        if not (first or last or k % every == 0):
            continue
        color, width, z = ("tab:blue", 2.5, 3) if first else (("tab:red", 2.5, 3) if last else ("0.6", 1, 1))
        for a, b in segments:
            ax.plot([pts[a][0], pts[b][0]], [pts[a][1], pts[b][1]], color=color, lw=width, zorder=z)
        for p in pts[chain:]:
            ax.plot(p[0], p[1], "o", color=color, ms=3 if not (first or last) else 5, zorder=z)
    lo, hi = min(xs_all) - 0.3, max(xs_all) + 0.3
    gx = [lo / c - 0.5, hi / c + 0.5]
    ax.plot([world(x, 0)[0] for x in gx], [world(x, 0)[1] for x in gx], color="tab:green", lw=2)
    ax.set_aspect("equal")
    ax.set_xlim(lo, hi)
    ax.set_title("frames of the optimal motion: initial (blue), final (red)")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "frames.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1])
