"""The result of a run as NumPy arrays, with CSV and NPZ export."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Optional, Union

import numpy as np

from ._core import (
    Circle,
    ClosedLoopSimulation,
    PiecewisePolynomial,
    SampledSimulation,
    SampledSimulationConfig,
    SimulationConfig,
)

Reference = Union[PiecewisePolynomial, Circle]


@dataclasses.dataclass(frozen=True)
class SimulationResult:
    """Arrays of one run, one row per recorded instant.

    ``error`` is ``X - X_d``; ``delta`` the true disturbance, ``delta_hat`` its estimate
    ``η1 − β1(X)``.
    """

    t: np.ndarray
    X: np.ndarray
    theta: np.ndarray
    X_d: np.ndarray
    e_R: np.ndarray
    v: np.ndarray
    r: np.ndarray
    delta: np.ndarray
    delta_hat: np.ndarray
    status: np.ndarray
    #: sampled-data runs only: the tracker's request before the limits, and where they acted
    v_requested: Optional[np.ndarray] = None
    r_requested: Optional[np.ndarray] = None
    saturated: Optional[np.ndarray] = None

    @property
    def error(self) -> np.ndarray:
        return self.X - self.X_d

    @classmethod
    def from_log(cls, log) -> SimulationResult:
        extra = {}
        if hasattr(log, "requested_speed"):
            extra = dict(v_requested=np.asarray(log.requested_speed), r_requested=np.asarray(log.requested_yaw_rate),
                         saturated=np.asarray(log.saturated).astype(bool))
        return cls(
            t=np.asarray(log.time),
            X=np.asarray(log.position),
            theta=np.asarray(log.heading),
            X_d=np.asarray(log.reference),
            e_R=np.asarray(log.attitude_error),
            v=np.asarray(log.speed),
            r=np.asarray(log.yaw_rate),
            delta=np.asarray(log.disturbance),
            delta_hat=np.asarray(log.estimate),
            status=np.asarray(log.status),
            **extra,
        )

    COLUMNS = (
        "t", "x", "y", "theta", "x_d", "y_d", "error_x", "error_y", "e_R", "v", "r",
        "delta_x", "delta_y", "delta_hat_x", "delta_hat_y", "status",
    )

    def table(self) -> np.ndarray:
        """All series side by side, in the order of ``COLUMNS``."""
        return np.column_stack([
            self.t, self.X, self.theta, self.X_d, self.error, self.e_R, self.v, self.r,
            self.delta, self.delta_hat, self.status,
        ])

    def to_csv(self, path: Union[str, Path]) -> Path:
        path = Path(path)
        np.savetxt(path, self.table(), delimiter=",", header=",".join(self.COLUMNS), comments="",
                   fmt="%.17g")
        return path

    def to_npz(self, path: Union[str, Path]) -> Path:
        path = Path(path)
        np.savez(path, **{f.name: getattr(self, f.name) for f in dataclasses.fields(self)
                          if getattr(self, f.name) is not None})
        return path

    @classmethod
    def from_npz(cls, path: Union[str, Path]) -> SimulationResult:
        with np.load(path) as data:
            return cls(**{f.name: data[f.name] for f in dataclasses.fields(cls) if f.name in data})

    def window(self, start: float, stop: float) -> np.ndarray:
        """Boolean mask of the rows with start ≤ t < stop."""
        return (self.t >= start) & (self.t < stop)


def simulate(config: Union[SimulationConfig, SampledSimulationConfig], reference: Reference,
             progress=None) -> SimulationResult:
    """One whole run in C++: the continuous closed loop of the paper for a SimulationConfig, the
    sampled-data Controller with a zero-order hold for a SampledSimulationConfig. Ctrl-C stops
    it (KeyboardInterrupt); progress(done, total), when given, is called every 50 ms with the
    steps done. TypeError when config or reference is not one of the types named."""
    if not isinstance(config, (SimulationConfig, SampledSimulationConfig)):
        raise TypeError(f"config must be a SimulationConfig or a SampledSimulationConfig, got {type(config).__name__}")
    if not isinstance(reference, (PiecewisePolynomial, Circle)):
        raise TypeError(f"reference must be a PiecewisePolynomial or a Circle, got {type(reference).__name__}")
    if isinstance(config, SampledSimulationConfig):
        return SimulationResult.from_log(SampledSimulation(config).run(reference, progress))
    return SimulationResult.from_log(ClosedLoopSimulation(config).run(reference, progress))
