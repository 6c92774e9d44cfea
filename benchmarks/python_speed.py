"""The paper's square (120 s) three ways, timed in one run, with the accuracy of each against a
tight reference (the cost of one controller step called from Python: python_calls.py).

    (a) the module, one call: RK4 at h = 0.01 s with steps cut at the corners, in C++;
    (b) a pure-NumPy loop of the same math and the same RK4 steps;
    (c) SciPy's solve_ivp (DOP853) of the same closed loop in NumPy, at the loosest tolerance
        whose error is no larger than the module's;
    reference: DOP853 at rtol = atol = 3e-14 (about the finest it takes), split at the corners.

    .venv/bin/python benchmarks/python_speed.py
"""

import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).parents[1] / "tests" / "python"))
import unicycle as uc  # noqa: E402
from model import closed_loop_rhs, slip, square_pieces  # noqa: E402  (the independent NumPy model)

KP, KR, G1, G2 = 0.7 * np.eye(2), 2.5, 0.5 * np.eye(2), 0.0625 * np.eye(2)
ARGS = (KP, KR, G1, G2, slip)
X0 = np.array([0.0, 0.0, np.arctan2(0.8660, 0.5), 0.0, 0.0, 0.0, 0.0])


def best_of(f, repeat):
    best, value = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        value = f()
        best = min(best, time.perf_counter() - t)
    return best, value


T_GRID = np.concatenate([np.linspace(30.0 * i, 30.0 * (i + 1), 3001)[: (3001 if i == 3 else 3000)] for i in range(4)])


def module_run():
    r = uc.paper_square.run()
    return r.X


def numpy_rk4():
    z = X0.copy()
    out = [z[:2].copy()]
    for a, b, f in square_pieces():
        n = int(round((b - a) / 0.01))
        h = (b - a) / n
        for j in range(n):
            t = a + j * h
            k1 = closed_loop_rhs(t, z, f, *ARGS)
            k2 = closed_loop_rhs(t + h / 2, z + h / 2 * k1, f, *ARGS)
            k3 = closed_loop_rhs(t + h / 2, z + h / 2 * k2, f, *ARGS)
            k4 = closed_loop_rhs(t + h, z + h * k3, f, *ARGS)
            z = z + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            out.append(z[:2].copy())
    return np.array(out)


def scipy_run(tol):
    """DOP853 piece by piece, its dense output read at the module's 12,001 instants."""
    z = X0.copy()
    out = []
    for k, (a, b, f) in enumerate(square_pieces()):
        sol = solve_ivp(closed_loop_rhs, (a, b), z, method="DOP853", rtol=tol, atol=tol, dense_output=True,
                        args=(f, *ARGS))
        z = sol.y[:, -1]
        times = T_GRID[(T_GRID >= a) & ((T_GRID <= b) if k == 3 else (T_GRID < b))]
        out.append(sol.sol(times)[:2].T)
    return np.vstack(out)


def error(trajectory, reference):
    """Largest position difference along the whole run [m]."""
    return float(np.max(np.linalg.norm(trajectory - reference, axis=1)))


def main():
    reference = scipy_run(3e-14)
    t_module, final_module = best_of(module_run, 20)
    e_module = error(final_module, reference)
    t_numpy, final_numpy = best_of(numpy_rk4, 1)
    e_numpy = error(final_numpy, reference)
    chosen = None
    for tol in (1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 3e-10, 1e-10, 3e-11, 1e-11, 3e-12, 1e-12, 3e-13, 1e-13):
        if error(scipy_run(tol), reference) <= e_module:
            chosen = tol
            break
    if chosen is None:
        raise SystemExit(f"DOP853 did not reach the module's accuracy {e_module:.1e} m down to 1e-13")
    t_scipy, final_scipy = best_of(lambda: scipy_run(chosen), 3)
    e_scipy = error(final_scipy, reference)

    print("| the paper's square, 120 s | time [ms] | max position error vs reference [m] | module faster by |")
    print("|---|---:|---:|---:|")
    print(f"| (a) module, one call (RK4, h = 0.01 s) | {1e3 * t_module:.2f} | {e_module:.1e} | 1 |")
    print(f"| (b) pure NumPy loop, same RK4 | {1e3 * t_numpy:.0f} | {e_numpy:.1e} | {t_numpy / t_module:.0f}× |")
    print(f"| (c) SciPy solve_ivp DOP853, rtol = atol = {chosen:g} | {1e3 * t_scipy:.0f} | {e_scipy:.1e} | {t_scipy / t_module:.0f}× |")


if __name__ == "__main__":
    main()
