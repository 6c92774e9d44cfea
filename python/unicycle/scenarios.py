"""The paper's two simulations (Section 4), exactly as the specification states them.

Both use K_P = 0.7 I, k_r = 2.5, Γ1 = 0.5 I, Γ2 = 0.0625 I, X(0) = 0, θ(0) = 60° with R(0) as
printed in the paper, and the slip δ = ‖v‖ diag(0.1, 0.1) R e2.
"""

from __future__ import annotations

import dataclasses
from typing import Callable, Dict, Tuple

import numpy as np

from ._core import SimulationConfig, parabola, square
from .result import SimulationResult, simulate


@dataclasses.dataclass(frozen=True)
class Scenario:
    name: str
    title: str
    duration: float
    make_reference: Callable[[], object]
    #: windows (start, stop) after each transient, where the claims of convergence are checked
    settled: Tuple[Tuple[float, float], ...]
    #: the paper's figure numbers: errors, e_R, controls, path, disturbance
    figures: Dict[str, int]

    def config(self, step: float = 0.01) -> SimulationConfig:
        c = SimulationConfig.paper(self.duration)
        if step == c.step:
            return c
        return SimulationConfig(
            tracker=c.tracker, estimator=c.estimator, disturbance=c.disturbance,
            initial_position=c.initial_position, initial_heading=c.initial_heading,
            duration=c.duration, step=step)

    def reference(self):
        return self.make_reference()

    def run(self, step: float = 0.01) -> SimulationResult:
        return simulate(self.config(step), self.reference())

    def summary(self, result: SimulationResult) -> Dict[str, float]:
        """Max and final tracking error after the transients, final e_R, estimate error."""
        mask = np.zeros_like(result.t, dtype=bool)
        for start, stop in self.settled:
            mask |= result.window(start, stop)
        error = np.linalg.norm(result.error, axis=1)
        estimate = np.linalg.norm(result.delta - result.delta_hat, axis=1)
        return {
            "max_tracking_error_settled": float(error[mask].max()),
            "final_tracking_error": float(error[-1]),
            "max_abs_e_R_settled": float(np.abs(result.e_R[mask]).max()),
            "final_e_R": float(result.e_R[-1]),
            "max_estimate_error_settled": float(estimate[mask].max()),
            "final_estimate_error": float(estimate[-1]),
        }


paper_square = Scenario(
    name="square",
    title="Square (Table 1, A = 0.15)",
    duration=120.0,
    make_reference=lambda: square(0.15),
    settled=tuple((30.0 * i + 20.0, 30.0 * i + 30.0) for i in range(4)),
    figures={"tracking_error": 2, "attitude_error": 3, "controls": 4, "path": 5, "disturbance": 6},
)

paper_parabola = Scenario(
    name="parabola",
    title="Parabola (Table 2, A = 0.05, B = 0.001)",
    duration=100.0,
    make_reference=lambda: parabola(0.05, 0.001),
    settled=((40.0, 50.0), (90.0, 100.0)),
    figures={"path": 7, "tracking_error": 8, "attitude_error": 9, "controls": 10, "disturbance": 11},
)

SCENARIOS: Dict[str, Scenario] = {s.name: s for s in (paper_square, paper_parabola)}

