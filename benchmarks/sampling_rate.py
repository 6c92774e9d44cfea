"""How the tracking error grows with the controller's period h on the paper's scenarios.

The sampled-data Controller (estimator, tracker; no limits) runs at period h with a zero-order
hold and the plant stepped exactly in between; the continuous closed loop of the paper is the
h → 0 limit. Prints a Markdown table (the one in docs/real-robots.md).

    .venv/bin/python benchmarks/sampling_rate.py
"""

import numpy as np
import unicycle as uc

PERIODS = (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1)


def settled_mask(scenario, t):
    mask = np.zeros_like(t, dtype=bool)
    for start, stop in scenario.settled:
        mask |= (t >= start - 1e-9) & (t < stop - 1e-9)
    return mask


def main():
    rows = []
    for name, scenario in uc.SCENARIOS.items():
        cont = scenario.run(0.001)
        cont_mask = settled_mask(scenario, cont.t)
        base = np.max(np.linalg.norm(cont.error, axis=1)[cont_mask])
        paper = uc.SimulationConfig.paper(scenario.duration)
        for h in PERIODS:
            cfg = uc.SampledSimulationConfig(
                controller=uc.ControllerConfig(period=h), disturbance=paper.disturbance,
                initial_heading=paper.initial_heading, duration=scenario.duration)
            r = uc.simulate(cfg, scenario.reference())
            mask = settled_mask(scenario, r.t)
            err = np.linalg.norm(r.error, axis=1)
            est = np.linalg.norm(r.delta - r.delta_hat, axis=1)
            # distance to the continuous loop at the common instants (continuous grid: 1 ms)
            idx = np.rint(r.t / 0.001).astype(int)
            gap = np.max(np.linalg.norm(r.X - cont.X[idx], axis=1))
            rows.append((name, h, err[mask].max(), base, gap, est[mask].max()))
    print("| scenario | h [s] | rate [Hz] | settled max ‖X − X_d‖ [mm] | continuous loop [mm] "
          "| max distance to continuous loop [mm] | settled max ‖δ − δ̂‖ [mm/s] |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, h, err, base, gap, est in rows:
        print(f"| {name} | {h:g} | {1 / h:g} | {1e3 * err:.3f} | {1e3 * base:.3f} | {1e3 * gap:.3f} | {1e3 * est:.3f} |")


if __name__ == "__main__":
    main()
