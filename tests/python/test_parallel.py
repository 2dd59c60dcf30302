"""Parallel by design: the GIL is released while stride solves, so two threads solve two
problems at once, and configurations and results cross process boundaries by pickle."""

import multiprocessing
import threading

import stride
from conftest import small_prr


def instance(k, N=20):
    return small_prr(N, **{"problem.slope": 0.01 * k})


def solve_one(k):
    r = stride.solve(instance(k))
    return r.status, r.iterations, r.objective, r.trajectory.table


def test_two_threads_give_what_one_after_the_other_gives():
    serial = [solve_one(k) for k in (1, 2)]
    results = [None, None]

    def run(i, k):
        results[i] = solve_one(k)

    threads = [threading.Thread(target=run, args=(i, k)) for i, k in enumerate((1, 2))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(serial, results):
        assert a[:3] == b[:3]
        assert (a[3] == b[3]).all()


def test_the_nlp_evaluates_without_the_gil_from_threads():
    nlps = [stride.Nlp(instance(k, 10)) for k in (1, 2)]
    expected = [n.hessian_values(n.x0, 1.0, n.x0[:n.m] * 0 + 1) for n in nlps]
    out = [None, None]

    def run(i):
        n = nlps[i]
        for _ in range(20):
            out[i] = n.hessian_values(n.x0, 1.0, n.x0[:n.m] * 0 + 1)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(expected, out):
        assert (a == b).all()


def test_a_process_pool_gives_what_a_serial_run_gives():
    ks = list(range(16))
    serial = [solve_one(k) for k in ks]
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pooled = pool.map(solve_one, ks)
    for a, b in zip(serial, pooled):
        assert a[:3] == b[:3]
        assert (a[3] == b[3]).all()


def test_configs_and_results_go_to_worker_processes():
    configs = [instance(k) for k in (0, 3)]
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        results = pool.map(stride.solve, configs)
    for c, r in zip(configs, results):
        assert r.config == c and r.converged


def test_a_plant_is_used_by_one_thread_at_a_time():
    config = small_prr(20)
    plant = stride.mpc.Plant(config)
    q0 = plant.q
    errors = []

    def advance():
        try:
            for _ in range(20):
                plant.advance([5.0, -5.0], 0.05)
        except Exception as e:  # a failed integration is a result here, not the point
            errors.append(e)

    t = threading.Thread(target=advance)
    t.start()
    for _ in range(200):
        plant.reset(q0)
        assert plant.q.shape == (3,)
    t.join()


def test_joblib_runs_solves_in_worker_processes_and_in_threads():
    import joblib
    configs = [instance(k) for k in (1, 2, 3)]
    serial = [stride.solve(c) for c in configs]
    for backend in ("loky", "threading"):
        results = joblib.Parallel(n_jobs=2, backend=backend)(
            joblib.delayed(stride.solve)(c) for c in configs)
        for a, b in zip(serial, results):
            assert (a.status, a.iterations, a.objective) == (b.status, b.iterations, b.objective)
