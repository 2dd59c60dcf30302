#!/usr/bin/env python3
"""R's figures: what `import stride` costs over C++, and what two threads buy.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--out FILE] [--instances 4]

1. A solve's overhead: the wall time of stride.solve() around the C++ run's own wall time
   (set-up and solve, Result.wall_s), and against `stride solve --no-pictures` as a process,
   on the paper's problem at N = 200, over instances (the slope moved by k 1e-12).
2. Two threads: two solves on two threads against one after the other (wall): one instance
   twice (equal work), and two instances 1e-12 apart (whose work can differ severalfold).
3. A process pool: 16 problems by multiprocessing.Pool(2) against serially: the same results.
4. One evaluation from Python against the C++ call (stride_bench_problem's BM_PrrHessian and
   friends at N = 200): the Hessian of the Lagrangian, the Jacobian, the constraints.

Medians and worst cases over the runs; run it on a quiet machine, one job at a time.
"""

import argparse
import json
import multiprocessing
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

import stride

ROOT = pathlib.Path(__file__).resolve().parents[1]


def instance(k, N=200):
    return stride.Config().set("problem.N", N).set("problem.slope", 0.1 + k * 1e-12)


def spread(values):
    return {"median": statistics.median(values), "worst": max(values), "best": min(values),
            "runs": len(values)}


def solve_overhead(instances, stride_exe):
    python_wall, cxx_wall, ratio, cli_wall = [], [], [], []
    for k in range(instances):
        config = instance(k)
        start = time.perf_counter()
        r = stride.solve(config)
        wall = time.perf_counter() - start
        python_wall.append(wall)
        cxx_wall.append(r.wall_s)
        ratio.append(wall / r.wall_s)
        if stride_exe:
            with tempfile.TemporaryDirectory() as d:
                start = time.perf_counter()
                subprocess.run([stride_exe, "solve", "--quiet", "--no-pictures", "--set",
                                "problem.N=200", "--set", "problem.slope=%r" % (0.1 + k * 1e-12),
                                "--out", os.path.join(d, "run")], check=True,
                               stdout=subprocess.DEVNULL)
                cli_wall.append(time.perf_counter() - start)
    out = {"python_call_wall_s": spread(python_wall), "cxx_run_wall_s": spread(cxx_wall),
           "python_over_cxx": spread(ratio)}
    if cli_wall:
        out["stride_solve_process_wall_s"] = spread(cli_wall)
        out["python_over_process"] = spread([p / c for p, c in zip(python_wall, cli_wall)])
    return out


def two_threads(instances, same):
    """Two solves on two threads against one after the other. `same`: each pair is one
    instance twice (equal work: what the threads buy); otherwise two instances 1e-12 apart,
    whose solves can differ severalfold (the ideal ratio is then the longer over the sum)."""
    ratios, serial_walls, thread_walls, ideal = [], [], [], []
    for k in range(0, 2 * instances, 2):
        configs = [instance(k), instance(k if same else k + 1)]
        start = time.perf_counter()
        serial = [stride.solve(c) for c in configs]
        serial_wall = time.perf_counter() - start
        results = [None, None]

        def run(i):
            results[i] = stride.solve(configs[i])

        threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
        start = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        thread_wall = time.perf_counter() - start
        for a, b in zip(serial, results):
            assert (a.iterations, a.objective) == (b.iterations, b.objective), "threads differ"
        serial_walls.append(serial_wall)
        thread_walls.append(thread_wall)
        ratios.append(thread_wall / serial_wall)
        walls = [r.wall_s for r in serial]
        ideal.append(max(walls) / sum(walls))
    return {"serial_wall_s": spread(serial_walls), "two_threads_wall_s": spread(thread_walls),
            "threads_over_serial": spread(ratios), "ideal_ratio": spread(ideal)}


def pool_solve(k):
    r = stride.solve(instance(k, N=40))
    return r.status, r.iterations, r.objective, r.trajectory.table.tobytes()


def process_pool():
    ks = list(range(16))
    start = time.perf_counter()
    serial = [pool_solve(k) for k in ks]
    serial_wall = time.perf_counter() - start
    start = time.perf_counter()
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pooled = pool.map(pool_solve, ks)
    pool_wall = time.perf_counter() - start
    return {"problems": len(ks), "N": 40, "identical": serial == pooled,
            "serial_wall_s": serial_wall, "pool_wall_s": pool_wall}


def timed(call, repeat=7, number=200):
    best = []
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(number):
            call()
        best.append((time.perf_counter() - start) / number)
    return statistics.median(best)


def cxx_evaluations(bench_exe):
    if not bench_exe or not os.path.exists(bench_exe):
        return {}
    out = subprocess.run([bench_exe, "--benchmark_filter=BM_Prr(Hessian/200/1|Jacobian/200|"
                          "Constraints/200)$", "--benchmark_format=json",
                          "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    times = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            name = b["run_name"].split("/")[0].replace("BM_Prr", "").lower()
            scale = {"us": 1e-6, "ms": 1e-3, "ns": 1e-9}[b["time_unit"]]
            times[name] = b["real_time"] * scale
    return times


def alternating(evaluate, points):
    """Evaluations are cached on x inside the NLP (as in C++): alternate between two points, as
    stride_bench_problem does, so that every call works."""
    state = {"flip": False}

    def call():
        state["flip"] = not state["flip"]
        evaluate(points[state["flip"]])

    return call


def evaluations(bench_exe):
    nlp = stride.Nlp(stride.Config().set("problem.N", 200))
    rng = np.random.default_rng(1)
    x = np.array(nlp.x0) + 0.1 * rng.uniform(-1, 1, nlp.n)
    x2 = x.copy()
    x2[1] += 1e-3
    lam = rng.uniform(-1, 1, nlp.m)
    points = (x, x2)
    python = {"hessian": timed(alternating(lambda p: nlp.hessian_values(p, 1.0, lam), points)),
              "jacobian": timed(alternating(nlp.jacobian_values, points)),
              "constraints": timed(alternating(nlp.constraints, points))}
    cxx = cxx_evaluations(bench_exe)
    return {name: {"python_s": python[name], "cxx_s": cxx.get(name),
                   "python_over_cxx": python[name] / cxx[name] if name in cxx else None}
            for name in python}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "bench/results/python_bench.json"))
    parser.add_argument("--instances", type=int, default=4)
    parser.add_argument("--build", default=str(ROOT / "build"))
    args = parser.parse_args()
    stride_exe = os.path.join(args.build, "apps/stride")
    bench_exe = os.path.join(args.build, "bench/stride_bench_problem")
    report = {
        "stride_version": stride.__version__,
        "machine_cores": os.cpu_count(),
        "solve_overhead_N200": solve_overhead(args.instances,
                                              stride_exe if os.path.exists(stride_exe) else None),
        "two_threads_N200_same_instance": two_threads(args.instances, same=True),
        "two_threads_N200_two_instances": two_threads(args.instances, same=False),
        "process_pool": process_pool(),
        "evaluations_N200": evaluations(bench_exe),
    }
    text = json.dumps(report, indent=2)
    pathlib.Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    pathlib.Path(args.out).write_text(text + "\n")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
