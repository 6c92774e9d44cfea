"""unicycle: geometric trajectory tracking on SO(2) with Immersion-and-Invariance rejection of
translational disturbances (wheel slip) for differential-drive robots.

Every class here is the compiled C++ library (``unicycle._core``, double precision): Python
drives the identical code that C++ robot stacks include.
"""

from ._core import (
    SO2,
    AfterEnd,
    Circle,
    ClosedLoopSimulation,
    Command,
    CommandLimiter,
    CommandLimits,
    Controller,
    ControllerBank,
    ControllerConfig,
    ControlOutput,
    Disturbance,
    DisturbanceKind,
    DynamicFeedbackLinearization,
    EstimatorGains,
    GeometricTracker,
    HeadingMode,
    IIEstimator,
    InvalidArgument,
    KanayamaTracker,
    Law,
    LimitedCommand,
    OffsetPointTracker,
    PiecewisePolynomial,
    Pose,
    ReferenceState,
    SampledIIEstimator,
    SampledLog,
    SampledSimulation,
    SampledSimulationConfig,
    SamsonTracker,
    Side,
    SimulationConfig,
    SimulationLog,
    Status,
    TrackerGains,
    TrackerOutput,
    Trajectory,
    TrajectoryConstraints,
    Unicycle,
    __version__,
)

# every reference builder from its one home
from .references import (
    back_and_forth,
    circle,
    figure_eight,
    from_samples,
    line,
    parabola,
    rest_to_rest,
    square,
    stop_and_go,
)
from .result import SimulationResult, simulate
from .scenarios import SCENARIOS, Scenario, paper_parabola, paper_square
from .sweeps import batch_simulate, gain_sweep


def __getattr__(name):
    # The study (and its deprecated name) load on first use: `import unicycle` stays light.
    if name in ("study", "compare"):
        import importlib

        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'unicycle' has no attribute {name!r}")

__all__ = [
    "Trajectory",
    "TrajectoryConstraints",
    "Law",
    "KanayamaTracker",
    "SamsonTracker",
    "OffsetPointTracker",
    "DynamicFeedbackLinearization",
    "batch_simulate",
    "gain_sweep",
    "Command",
    "CommandLimits",
    "CommandLimiter",
    "LimitedCommand",
    "ControllerConfig",
    "ControlOutput",
    "Controller",
    "ControllerBank",
    "HeadingMode",
    "InvalidArgument",
    "SampledSimulationConfig",
    "SampledSimulation",
    "SampledLog",
    "rest_to_rest",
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
    "back_and_forth",
    "figure_eight",
    "stop_and_go",
    "study",
]
