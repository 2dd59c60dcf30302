"""The gaits of Q's examples over instances: each example solved from the naive guess by
`--strategy auto` on four slopes, with iterations, CPU and J as medians and worst cases, and
the gait read off each trajectory (a foot is a link carrying contacts; it bears load on a node
when its largest normal force is above 1 % of the run's peak; a flight is a node where no foot
does; the feet alternate when each foot is off the ground on some node and on it on another).

Usage: python3 bench/gaits.py [--stride build/apps/stride] [--out out/gaits] [--jobs 1]
                             [--slopes 0 0.01 -0.01 0.02]
Writes OUT/gaits.md (the table) and OUT/gaits.json (every run); the first instance of each
example is solved with its pictures (frames.png, trajectory.png with the stance strip,
animation.html), the others without.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import re
import statistics
import subprocess
import sys

EXAMPLES = ["hopper", "walker2d", "five-link-biped"]
# The instances the examples were written against (rad, uphill positive), each far from the
# others (not a 1e-12 ensemble); HELD_OUT were never tried while writing them.
SLOPES = [0.0, 0.01, -0.01, 0.02]
HELD_OUT = [0.005, -0.02, 0.03, 0.015]
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def solve(stride, example, slope, out, pictures):
    cmd = [stride, "solve", os.path.join(ROOT, "examples", example + ".yaml"), "--strategy",
           "auto", "--quiet", "--set", f"problem.slope={slope}", "--out", out]
    if not pictures:
        cmd.append("--no-pictures")
    done = subprocess.run(cmd, capture_output=True, text=True)
    return done.returncode, done.stderr[-2000:]


def feet(out):
    """Contact columns grouped by the link that carries them, from the run's config.yaml."""
    with open(os.path.join(out, "config.yaml")) as f:
        text = f.read()
    links = {}
    for name, link in re.findall(r"- \{name: ([^,]+), link: (\d+)", text):
        links.setdefault(int(link), []).append(name)
    return list(links.values())


def gait(out):
    with open(os.path.join(out, "trajectory.csv")) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(v) for v in r] for r in rows[1:-1]]  # intervals 0..N-1
    col = {name: i for i, name in enumerate(header)}
    groups = feet(out)
    names = [[("fn_" + c) if ("fn_" + c) in col else "fn" for c in g] for g in groups]
    peak = max(r[col[n]] for r in data for g in names for n in g)
    loaded = [[max(r[col[n]] for n in g) > 0.01 * peak for r in data] for g in names]
    flight = sum(1 for k in range(len(data)) if not any(foot[k] for foot in loaded))
    alternate = all(any(foot) and not all(foot) for foot in loaded) and len(loaded) > 1
    strip = ["".join("#" if on else "." for on in foot) for foot in loaded]
    return {"flight_nodes": flight, "feet_alternate": alternate, "stance": strip}


def run_one(args, example, i, slope):
    out = os.path.join(args.out, example, f"slope{i}")
    code, err = solve(args.stride, example, slope, out, pictures=(i == 0))
    row = {"example": example, "slope": slope, "exit": code, "dir": out}
    if code != 0 or not os.path.exists(os.path.join(out, "summary.json")):
        row["error"] = err
        return row
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    row.update(converged=s["converged"], status=s["status"], iterations=s["total_iterations"],
               cpu_s=s["total_cpu_s"], objective=s["objective"])
    row.update(gait(out))
    return row


def spread(values):
    return statistics.median(values), max(values)


def table(rows, instances):
    lines = ["| example | converged | iterations median / worst | CPU s median / worst | "
             "J median / worst | flight nodes (each instance) | feet alternate |",
             "|---|---|---|---|---|---|---|"]
    for example in EXAMPLES:
        rs = [r for r in rows if r["example"] == example and "iterations" in r]
        if not rs:
            lines.append(f"| {example} | 0 / {instances} | | | | | |")
            continue
        conv = sum(r["converged"] for r in rs)
        it, cpu, j = (spread([r[k] for r in rs]) for k in ("iterations", "cpu_s", "objective"))
        lines.append(
            f"| {example} | {conv} / {instances} | {it[0]:.0f} / {it[1]} | "
            f"{cpu[0]:.1f} / {cpu[1]:.1f} | {j[0]:.3f} / {j[1]:.3f} | "
            f"{', '.join(str(r['flight_nodes']) for r in rs)} | "
            f"{sum(r['feet_alternate'] for r in rs)} / {len(rs)} |")
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--stride", default=os.path.join(ROOT, "build", "apps", "stride"))
    p.add_argument("--out", default="out/gaits")
    p.add_argument("--jobs", type=int, default=1,
                   help="solves at a time (1: the CPU times are the point)")
    p.add_argument("--slopes", type=float, nargs="+", default=SLOPES,
                   help=f"the instances (default {SLOPES}; the held-out set: {HELD_OUT})")
    args = p.parse_args()
    slopes = args.slopes
    if os.path.exists(args.out) and os.listdir(args.out):
        sys.exit(f"gaits.py: {args.out} is not empty; give a new --out")
    os.makedirs(args.out, exist_ok=True)
    jobs = [(e, i, s) for e in EXAMPLES for i, s in enumerate(slopes)]
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        rows = list(pool.map(lambda j: run_one(args, *j), jobs))
    with open(os.path.join(args.out, "gaits.json"), "w") as f:
        json.dump(rows, f, indent=1)
    text = (f"slopes {slopes} rad, N = 40, `--strategy auto` from the naive guess\n\n" +
            table(rows, len(slopes)) + "\n")
    with open(os.path.join(args.out, "gaits.md"), "w") as f:
        f.write(text)
    print(text)
    for r in rows:
        print(r["example"], r["slope"], r.get("status", r.get("error", "")), *r.get("stance", []))


if __name__ == "__main__":
    main()
