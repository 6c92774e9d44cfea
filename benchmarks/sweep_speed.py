"""Runs per second per core of a sweep on this machine and on a Dask cluster (a LocalCluster of
two single-threaded worker processes on the same machine: the cost of going through Dask, with
no network), in one run, and the results compared run for run.

    .venv/bin/python benchmarks/sweep_speed.py
"""

import time

import numpy as np
import unicycle as uc
from distributed import Client, LocalCluster


def main():
    base = uc.SampledSimulationConfig(disturbance=uc.Disturbance.paper(), duration=20.0)
    rng = np.random.default_rng(1)
    rows = []
    for n in (200, 4000):
        headings = rng.uniform(-3, 3, n)

        def timed(headings=headings, **kw):
            start = time.perf_counter()
            out = uc.batch_simulate(base, uc.square(), initial_headings=headings, **kw)
            return time.perf_counter() - start, out

        t1, local = timed(threads=1)
        t2, _ = timed(threads=2)
        with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None, silence_logs=40) as cluster, \
                Client(cluster) as client:
            td, remote = timed(client=client)
        assert np.array_equal(local["rms_position_error"], remote["rms_position_error"])
        rows += [(n, "local, 1 thread", 1, t1), (n, "local, 2 threads", 2, t2), (n, "Dask, 2 workers × 1 thread", 2, td)]
    print("| runs of 20 s (2,001 samples) | spread | time [s] | runs / s / core | / local 1 thread |")
    print("|---:|---|---:|---:|---:|")
    for n, name, cores, t in rows:
        single = next(r[3] for r in rows if r[0] == n and r[1] == "local, 1 thread")
        print(f"| {n} | {name} | {t:.3f} | {n / t / cores:.0f} | {(n / t / cores) / (n / single):.2f} |")


if __name__ == "__main__":
    main()
