"""study.png: total CPU time per cell of a stride study (a heat map per kappa' for the paper's grid,
time and objective against the slope for a grid with auto cells, bars otherwise). With ensembles,
the spread: every instance of a slope sweep as a point around the median line, and below the other
layouts a box per cell over its instances (failed instances as red crosses).
Usage: python3 plot_study.py OUTDIR   (reads study.json)"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def instances(c):
    """(cpu_s, objective, converged) of every instance of a cell with a result."""
    runs = c.get("ensemble", {}).get("runs", [])
    return [(r["cpu_s"], r.get("objective"), r["converged"]) for r in runs
            if isinstance(r.get("cpu_s"), (int, float))]


def is_race(c):
    return c.get("strategy") == "race"


def cell_colour(c):
    if is_race(c):
        return "tab:purple"
    return "tab:green" if c.get("automatic") else "tab:blue" if c["two_stage"] else "tab:gray"


def spread_boxes(ax, cells):
    """A box per cell over its instances' CPU times; failed instances as red crosses."""
    ids = [i for i, c in cells.items() if instances(c)]
    data = [[t for t, _, _ in instances(cells[i])] for i in ids]
    box = ax.boxplot(data, positions=range(len(ids)), widths=0.6, patch_artist=True,
                     showfliers=False, whis=(0, 100))
    for patch, i in zip(box["boxes"], ids):
        patch.set_facecolor(cell_colour(cells[i]))
        patch.set_alpha(0.5)
    for x, i in enumerate(ids):
        pts = instances(cells[i])
        ax.scatter([x] * len(pts), [t for t, _, _ in pts], s=8, zorder=3,
                   c=["k" if ok else "tab:red" for _, _, ok in pts],
                   marker=".")
        failed = [t for t, _, ok in pts if not ok]
        if failed:
            ax.scatter([x] * len(failed), failed, marker="x", color="tab:red", zorder=4)
    ax.set_yscale("log")
    ax.set_xticks(range(len(ids)), ids, rotation=60, ha="right", fontsize=7)
    ax.set_ylabel("total CPU s (log)")
    n = max(len(d) for d in data) if data else 0
    ax.set_title(f"spread over {n} instances per cell: box quartiles, whiskers min-max\n"
                 "gray single stage, blue two-stage, green auto, purple race (CPU of both "
                 "threads); red x: not converged",
                 fontsize=9)
    ax.grid(alpha=0.3, axis="y")


def main(out):
    with open(os.path.join(out, "study.json")) as f:
        study = json.load(f)
    # A backend axis: a picture per backend, its cells named as a study of it alone names them;
    # study.png is the first backend's.
    backends = []
    for c in study["cells"]:
        if c.get("backend", "") not in backends:
            backends.append(c.get("backend", ""))
    for k, backend in enumerate(backends):
        prefix = f"{backend}-" if backend else ""
        cells = {}
        for c in study["cells"]:
            if c.get("backend", "") == backend:
                c = dict(c, id=c["id"][len(prefix):] if c["id"].startswith(prefix) else c["id"])
                cells[c["id"]] = c
        names = ["study.png"] if k == 0 else []
        if len(backends) > 1 or backend:
            names.append(f"study_{backend}.png")
        plot(out, cells, names, f" [{backend}]" if backend else "")


def plot(out, cells, names, tag):
    paper = any(c["table"] in ("T2", "T3", "T4") for c in cells.values())
    ensemble = any(instances(c) for c in cells.values())
    sweep = not paper and any(c.get("automatic") for c in cells.values())
    box_axis = None
    if ensemble and not sweep:
        # The layout below on the top row, the spread of every cell on the bottom one.
        width = 13 if paper else max(9, 0.6 * len(cells))
        fig = plt.figure(figsize=(width, 8.6))
        grid = fig.add_gridspec(2, 3 if paper else 1)
        box_axis = fig.add_subplot(grid[1, :])
        spread_boxes(box_axis, cells)
    if paper:
        if box_axis is not None:
            axes = [fig.add_subplot(grid[0, k]) for k in range(3)]
        else:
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
                     (f" (single-stage reference: {ref:.1f} s)" if ref else "") +
                     ("; heat maps: instance 0 of each ensemble" if ensemble else ""))
    elif sweep:
        # A sweep over slopes: time and objective against the slope, one line per strategy (the
        # median over each ensemble, with every instance as a point).
        fig, (ax_t, ax_j) = plt.subplots(1, 2, figsize=(12, 4.2))
        kinds = [("single stage", lambda c: not c["two_stage"] and not c.get("automatic"), "tab:gray", "o"),
                 ("auto", lambda c: c.get("automatic") and not is_race(c), "tab:green", "s"),
                 ("race (CPU, both threads)", is_race, "tab:purple", "D"),
                 ("two-stage", lambda c: c["two_stage"], "tab:blue", "^")]
        for label, pick, colour, marker in kinds:
            if ensemble:
                mine = [c for c in cells.values() if pick(c) and instances(c)]
                for ok in (True, False):
                    xs = [c["slope"] for c in mine for _, _, o in instances(c) if o == ok]
                    ts = [t for c in mine for t, _, o in instances(c) if o == ok]
                    js = [j for c in mine for _, j, o in instances(c) if o == ok]
                    style = dict(s=10, alpha=0.45, color=colour) if ok else dict(
                        s=30, marker="x", color="tab:red")
                    ax_t.scatter(xs, ts, **style)
                    ax_j.scatter(xs, js, **style)
                pts = sorted((c["slope"], c["ensemble"]["cpu_s"]["median"],
                              c["ensemble"]["objective"]["median"]) for c in mine)
                label += " (median)"
            else:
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
        ax_t.set_title("time per solve" + (" (every instance)" if ensemble else " (converged)"))
        ax_j.set_xlabel("slope (rad)")
        ax_j.set_ylabel("objective J" + (" (log)" if ensemble else ""))
        if ensemble:
            ax_j.set_yscale("log")  # a failed instance's J can be 100x a converged one's
        ax_j.set_title("objective reached")
        for ax in (ax_t, ax_j):
            ax.grid(alpha=0.3)
            ax.legend()
        fig.suptitle("stride study: strategies across slopes" +
                     (" (points: every instance; red x: not converged)" if ensemble else ""))
    else:
        if box_axis is not None:
            ax = fig.add_subplot(grid[0, 0])
        else:
            fig, ax = plt.subplots(figsize=(max(6, 0.6 * len(cells)), 4))
        ids = list(cells)
        vals = [cells[i].get("cpu_s", 0) for i in ids]
        ax.bar(range(len(ids)), vals, color=[cell_colour(cells[i]) for i in ids])
        ax.set_xticks(range(len(ids)), ids, rotation=60, ha="right", fontsize=8)
        ax.set_ylabel("total CPU s")
        ax.set_title("stride study: CPU time per cell (gray: single stage, blue: two-stage, green: auto)")
    fig.text(0.995, 0.005, tag.strip(), ha="right", va="bottom", fontsize=9)
    fig.tight_layout()
    for name in names:
        fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1])
