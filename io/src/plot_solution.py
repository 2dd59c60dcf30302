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

    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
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
    for a in ax[1]:
        a.set_xlabel("t (s)")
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
        ax.plot([p[0] for p in pts[:chain]], [p[1] for p in pts[:chain]], color=color, lw=width, zorder=z)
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
