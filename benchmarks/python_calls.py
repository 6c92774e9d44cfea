"""The cost of one controller period called from Python, each call timed in the same run as a
Python function of the same arguments that does nothing (for scale: what any call costs here).

    .venv/bin/python benchmarks/python_calls.py

The calls replay the poses of a sampled simulation of the same Controller on the paper's
square (100 Hz), so that every period is one the law meets on a robot that moves as asked: a
robot held still while its reference moves would be told as lost traction instead. Each figure is the best of 7 rounds of 100,000 calls (2,000
for the bank), the time per call, loop included.
"""

import timeit

import numpy as np
import unicycle as uc
from unicycle.result import simulate

PERIOD = 0.01


def poses(n):
    """(t, position, heading, reference states) of n periods of the default Controller on the
    paper's square with the paper's slip, from a sampled simulation: the calls below replay the
    poses that Controller was given."""
    square = uc.square()
    s0 = square.evaluate(0.0)
    config = uc.SampledSimulationConfig(uc.ControllerConfig(period=PERIOD), uc.Disturbance.paper(),
                                        initial_position=list(s0.position),
                                        initial_heading=float(np.arctan2(s0.velocity[1], s0.velocity[0])),
                                        duration=n * PERIOD)
    run = simulate(config, square)
    t, position, heading = run.t[:n], np.asarray(run.X)[:n], np.asarray(run.theta)[:n]
    return t, position, heading, square.evaluate_many(t)


def per_call(stmt, calls, names, repeat=7):
    """ns per call of `stmt`, which reads its arguments from `calls` (a fresh iterator each
    round), each round after `names["reset"]()`."""
    setup = "it = iter(calls)\nreset()"
    best = min(timeit.repeat(stmt, setup=setup, globals=dict(names, calls=calls), number=len(calls), repeat=repeat))
    return 1e9 * best / len(calls)


def main():
    n = 100_000
    t, position, heading, states = poses(n)
    controller = uc.Controller(uc.ControllerConfig(period=PERIOD), uc.square())
    start = (list(position[0]), float(heading[0]))
    names = {"c": controller, "noop": lambda *args: None, "reset": lambda: controller.reset(*start)}
    scalars = [(float(t[k]), float(position[k, 0]), float(position[k, 1]), float(heading[k])) for k in range(n)]
    arrays = [(float(t[k]), position[k].copy(), float(heading[k])) for k in range(n)]
    reference = [(position[k].copy(), float(heading[k]), position[k].copy(), np.asarray(states["velocity"][k]),
                  np.asarray(states["acceleration"][k])) for k in range(n)]
    rows = [
        ("a Python function that does nothing, 4 arguments", per_call("noop(*next(it))", scalars, names)),
        ("Controller.command(t, x, y, θ) → (v, r, status)", per_call("c.command(*next(it))", scalars, names)),
        ("Controller.step(t, X, θ) → ControlOutput", per_call("c.step(*next(it))", arrays, names)),
        ("Controller.step_with(X, θ, X_d, Ẋ_d, Ẍ_d) → ControlOutput", per_call("c.step_with(*next(it))", reference,
                                                                           names)),
    ]
    robots, m = 1000, 2_000
    bank = uc.ControllerBank(uc.ControllerConfig(), robots, uc.square())
    fleet = [(float(t[k]), np.tile(position[k], (robots, 1)), np.full(robots, heading[k])) for k in range(m)]
    names_bank = {"bank": bank, "reset": lambda: bank.reset(fleet[0][1], fleet[0][2])}
    rows.append(("ControllerBank.step, 1000 robots, per robot", per_call("bank.step(*next(it))", fleet, names_bank)
                 / robots))
    noop = rows[0][1]
    print("| one call from Python | time [ns] | / no-op call |")
    print("|---|---:|---:|")
    for name, time in rows:
        print(f"| {name} | {time:.0f} | {time / noop:.2f} |")


if __name__ == "__main__":
    main()
