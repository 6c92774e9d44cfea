"""The cost of one controller period called from Python, each call timed in the same run as a
Python function of the same arguments that does nothing (for scale: what any call costs here).

    .venv/bin/python benchmarks/python_calls.py

Each figure is the best of 7 rounds of 100,000 calls, the time per call, loop included.
"""

import timeit

import numpy as np
import unicycle as uc


def per_call(stmt, names, number=100_000, repeat=7):
    setup = "import itertools; clock = itertools.count(0.01, 0.01)"
    return 1e9 * min(timeit.repeat(stmt, setup=setup, globals=names, number=number, repeat=repeat)) / number


def main():
    controller = uc.Controller(uc.ControllerConfig(), uc.square())
    controller.reset([0.0, 0.0], 1.047)
    ref = uc.square().evaluate(0.5)
    names = {"c": controller, "x": np.array([0.01, 0.0]), "rp": ref.position, "rv": ref.velocity,
             "ra": ref.acceleration, "noop": lambda *args: None}
    rows = [
        ("a Python function that does nothing, 4 arguments", per_call("noop(next(clock), 0.01, 0.0, 1.047)", names)),
        ("Controller.command(t, x, y, θ) → (v, r, status)", per_call("c.command(next(clock), 0.01, 0.0, 1.047)", names)),
        ("Controller.step(t, X, θ) → ControlOutput", per_call("c.step(next(clock), x, 1.047)", names)),
        ("Controller.step_with(X, θ, X_d, Ẋ_d, Ẍ_d) → ControlOutput", per_call("c.step_with(x, 1.047, rp, rv, ra)", names)),
    ]
    bank = uc.ControllerBank(uc.ControllerConfig(), 1000, uc.square())
    positions, headings = np.zeros((1000, 2)), np.full(1000, 1.047)
    names.update(bank=bank, positions=positions, headings=headings)
    bank_call = per_call("bank.step(next(clock), positions, headings)", names, number=2_000)
    rows.append(("ControllerBank.step, 1000 robots, per robot", bank_call / 1000))
    noop = rows[0][1]
    print("| one call from Python | time [ns] | / no-op call |")
    print("|---|---:|---:|")
    for name, t in rows:
        print(f"| {name} | {t:.0f} | {t / noop:.2f} |")


if __name__ == "__main__":
    main()
