"""unicycle: geometric trajectory tracking on SO(2) with Immersion-and-Invariance rejection of
translational disturbances (wheel slip) for differential-drive robots.

Every class here is the compiled C++ library (``unicycle._core``, double precision): Python
drives the identical code that C++ robot stacks include.
"""

from ._core import (
    AfterEnd,
    Circle,
    ClosedLoopSimulation,
    Disturbance,
    DisturbanceKind,
    EstimatorGains,
    GeometricTracker,
    IIEstimator,
    PiecewisePolynomial,
    Pose,
    ReferenceState,
    SampledIIEstimator,
    Side,
    SimulationConfig,
    SimulationLog,
    SO2,
    Status,
    TrackerGains,
    TrackerOutput,
    Unicycle,
    __version__,
    circle,
    from_samples,
    line,
    parabola,
    square,
)
from .result import SimulationResult, simulate
from .scenarios import SCENARIOS, Scenario, paper_parabola, paper_square

__all__ = [
    "AfterEnd",
    "Circle",
    "ClosedLoopSimulation",
    "Disturbance",
    "DisturbanceKind",
    "EstimatorGains",
    "GeometricTracker",
    "IIEstimator",
    "PiecewisePolynomial",
    "Pose",
    "ReferenceState",
    "SampledIIEstimator",
    "SCENARIOS",
    "Scenario",
    "Side",
    "SimulationConfig",
    "SimulationLog",
    "SimulationResult",
    "SO2",
    "Status",
    "TrackerGains",
    "TrackerOutput",
    "Unicycle",
    "__version__",
    "circle",
    "from_samples",
    "line",
    "paper_parabola",
    "paper_square",
    "parabola",
    "simulate",
    "square",
]
