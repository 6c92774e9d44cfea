"""10,000 sampled-data runs of the paper's square at 100 Hz (random initial poses, the paper's
slip), in one call, on one core and on every core; times and speed-up from one run.

    .venv/bin/python benchmarks/batch_speed.py
"""

import os
import time

import numpy as np
import unicycle as uc


def main(n=10_000):
    base = uc.SampledSimulationConfig(controller=uc.ControllerConfig(period=0.01), disturbance=uc.Disturbance.paper(),
                                      initial_heading=np.pi / 3, duration=120.0)
    rng = np.random.default_rng(1)
    positions = rng.uniform(-0.5, 0.5, (n, 2))
    headings = rng.uniform(-np.pi, np.pi, n)
    times = {}
    for threads in (1, os.cpu_count() or 1):
        start = time.perf_counter()
        out = uc.batch_simulate(base, uc.square(), initial_positions=positions, initial_headings=headings,
                                threads=threads, settle_after=100.0)
        times[threads] = time.perf_counter() - start
    cores = max(times)
    print(f"| {n} runs of the square at 100 Hz (12,001 samples each) | time [s] | speed-up |")
    print("|---|---:|---:|")
    for threads, t in times.items():
        print(f"| {threads} thread{'s' if threads > 1 else ''} | {t:.2f} | {times[1] / t:.2f}× |")
    print(f"\nmedian final tracking error {np.median(out['final_position_error']):.2e} m over {n} runs "
          f"({cores} cores)")


if __name__ == "__main__":
    main()
