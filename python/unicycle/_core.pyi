"""
Geometric trajectory tracking on SO(2) with I&I disturbance rejection (compiled core).
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ActuatorErrors', 'AfterEnd', 'Circle', 'ClosedLoopSimulation', 'Command', 'CommandLimiter', 'CommandLimits', 'ControlOutput', 'Controller', 'ControllerBank', 'ControllerConfig', 'DifferentialDrive', 'Direction', 'Disturbance', 'DisturbanceEstimate', 'DisturbanceKind', 'DynamicFeedbackLinearization', 'EstimatorGains', 'EstimatorModel', 'GeometricTracker', 'HeadingMode', 'IIEstimator', 'InvalidArgument', 'KanayamaTracker', 'Law', 'LegKind', 'LimitedCommand', 'LtvUnicycleTracker', 'OffsetPointTracker', 'PiecewisePolynomial', 'Pose', 'ProgressRegulation', 'ReferenceState', 'Route', 'SO2', 'SampledExtendedEstimator', 'SampledIIEstimator', 'SampledLog', 'SampledSimulation', 'SampledSimulationConfig', 'SamsonTracker', 'Side', 'SimulationConfig', 'SimulationLog', 'Status', 'TrackerGains', 'TrackerOutput', 'TractionMonitoring', 'Trajectory', 'TrajectoryConstraints', 'Unicycle', 'YawRateFilter', 'batch_simulate', 'circle', 'cubic_hermite', 'from_samples', 'line', 'parabola', 'rest_to_rest', 'round_corners', 'solve_dare', 'square']
class InvalidArgument(ValueError):
    """
    A value outside its documented bounds; the message names the argument and the bound.
    """
    def __reduce_ex__(self, protocol):
        ...
class Status:
    """
    Outcome of a per-step call.
    
    Members:
    
      OK
    
      DEGENERATE_REFERENCE
    
      NON_FINITE_INPUT
    
      INVALID_HEADING
    
      STOPPED
    
      OUT_OF_RANGE
    
      TIME_NOT_INCREASING
    
      TRACTION_LOST
    """
    DEGENERATE_REFERENCE: typing.ClassVar[Status]
    INVALID_HEADING: typing.ClassVar[Status]
    NON_FINITE_INPUT: typing.ClassVar[Status]
    OK: typing.ClassVar[Status]
    OUT_OF_RANGE: typing.ClassVar[Status]
    STOPPED: typing.ClassVar[Status]
    TIME_NOT_INCREASING: typing.ClassVar[Status]
    TRACTION_LOST: typing.ClassVar[Status]
    __members__: typing.ClassVar[dict[str, Status]]
    @typing.overload
    def __eq__(self, other: Status) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Status) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SO2:
    """
    A planar rotation, stored as (cos θ, sin θ). R e1 is the forward direction.
    """
    @staticmethod
    def exp(angle: typing.SupportsFloat | typing.SupportsIndex) -> SO2:
        ...
    @staticmethod
    def from_cos_sin(cos: typing.SupportsFloat | typing.SupportsIndex, sin: typing.SupportsFloat | typing.SupportsIndex) -> SO2:
        """
        From (cos θ, sin θ), scaled onto the unit circle.
        """
    @staticmethod
    def from_matrix(matrix: typing.Any, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09) -> SO2:
        """
        From a rotation matrix: max|MᵀM − I| ≤ tolerance and det > 0, else ValueError.
        """
    @staticmethod
    def hat(w: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        """
        hat(w) = [[0, -w], [w, 0]].
        """
    @staticmethod
    def vee(matrix: typing.Any) -> float:
        """
        vee(M) = (M10 − M01)/2.
        """
    def __getstate__(self) -> tuple[float, float]:
        ...
    def __init__(self, angle: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        exp(hat(angle)).
        """
    @typing.overload
    def __mul__(self, arg0: SO2) -> SO2:
        ...
    @typing.overload
    def __mul__(self, arg0: numpy.ndarray) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def act(self, vector: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def angle(self) -> float:
        """
        The angle, in (−π, π].
        """
    def forward(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        R e1.
        """
    def inverse(self) -> SO2:
        ...
    def is_approx(self, other: SO2, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09) -> bool:
        ...
    def left(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        R e2.
        """
    def log(self) -> float:
        """
        The angle, in (−π, π].
        """
    def matrix(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    def minus(self, other: SO2) -> float:
        """
        log(other⁻¹ R), in (−π, π].
        """
    def norm_error(self) -> float:
        ...
    def normalize(self) -> SO2:
        """
        A copy rescaled to unit norm.
        """
    def plus(self, angle: typing.SupportsFloat | typing.SupportsIndex) -> SO2:
        """
        R exp(hat(angle)).
        """
    @property
    def cos(self) -> float:
        ...
    @property
    def sin(self) -> float:
        ...
class EstimatorGains:
    """
    Γ1, Γ2: symmetric positive definite 2x2 (a scalar s means s·I).
    """
    @staticmethod
    def paper() -> EstimatorGains:
        """
        Γ1 = 0.5 I, Γ2 = 0.0625 I.
        """
    @staticmethod
    def robot() -> EstimatorGains:
        """
        The Controller's default: Γ1 = (√2/4) I, Γ2 = 0.0625 I (the paper's natural frequency at damping 1/√2: less of the position's noise in the estimate).
        """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]]:
        ...
    def __init__(self, gamma1: typing.Any = 0.5, gamma2: typing.Any = 0.0625) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def error_matrix(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        A_Z = [[−Γ1, I], [−Γ2, 0]].
        """
    def poles(self) -> list:
        """
        Eigenvalues of A_Z.
        """
    @property
    def gamma1(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @gamma1.setter
    def gamma1(self, arg1: typing.Any) -> None:
        ...
    @property
    def gamma2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @gamma2.setter
    def gamma2(self, arg1: typing.Any) -> None:
        ...
class IIEstimator:
    """
    Continuous-time I&I estimator (eqs. 5–7), state η = (η1, η2).
    """
    def __getstate__(self) -> tuple[EstimatorGains, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]]:
        ...
    def __init__(self, gains: EstimatorGains = ...) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def derivative(self, position: typing.Any, commanded_velocity: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        """
        η̇ for the applied v R e1 (eq. 6).
        """
    def disturbance(self, position: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        δ̂ = η1 + Γ1 X.
        """
    def disturbance_rate(self, position: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        δ̂' = η2 + Γ2 X.
        """
    def reset(self, position: typing.Any, disturbance_prior: typing.Any = None, rate_prior: typing.Any = None) -> None:
        ...
    @property
    def gains(self) -> EstimatorGains:
        ...
    @property
    def state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        """
        η = (η1, η2).
        """
    @state.setter
    def state(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> None:
        ...
class SampledIIEstimator:
    """
    Sampled-data I&I estimator: exact over each period of a zero-order-hold command.
    """
    def __getstate__(self) -> tuple[EstimatorGains, float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], SO2]:
        ...
    def __init__(self, gains: EstimatorGains, period: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def discrete_poles(self) -> list:
        ...
    def disturbance(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def disturbance_rate(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def reset(self, position: typing.Any, heading: typing.Any, disturbance_prior: typing.Any = None, rate_prior: typing.Any = None) -> None:
        ...
    def transition(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        Φ = exp(A_Z h).
        """
    def update(self, position: typing.Any, heading: typing.Any, speed: typing.SupportsFloat | typing.SupportsIndex, yaw_rate: typing.SupportsFloat | typing.SupportsIndex) -> Status:
        """
        New measured pose and the (v, r) held over the period that just ended.
        """
    @property
    def estimate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @property
    def eta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @property
    def gains(self) -> EstimatorGains:
        ...
    @property
    def period(self) -> float:
        ...
class EstimatorModel:
    """
    Which disturbances the Controller estimates: the paper's drift alone by default, a body-frame slip ‖v‖ R c, a yaw-rate bias b0 + b1 v and a yaw-rate scale s (θ̇ = (1 + s) r + b0 + b1 v) beyond it, or nothing.
    """
    body_slip: bool
    drift: bool
    yaw_bias: bool
    yaw_scale: bool
    @staticmethod
    def extended() -> EstimatorModel:
        """
        Drift, body slip, yaw bias and yaw scale (robot() adds the wheels' lag).
        """
    @staticmethod
    def off() -> EstimatorModel:
        """
        No estimate: the law sees δ̂ = 0.
        """
    @staticmethod
    def paper() -> EstimatorModel:
        """
        The paper's drift estimator alone.
        """
    @staticmethod
    def robot() -> EstimatorModel:
        """
        extended() with the wheels' lag, learned from the heading's rate and, once that has shown it, from the translation too (yaw_lag, actuator_lag): the Controller's default.
        """
    def __getstate__(self) -> tuple[bool, bool, bool, float, float, float, float, float, float, bool, float, float, bool, float, float, bool, bool, float, float]:
        ...
    def __init__(self, drift: bool = True, body_slip: bool = False, yaw_bias: bool = False, body_slip_gain: typing.SupportsFloat | typing.SupportsIndex = 1.0, body_slip_speed: typing.SupportsFloat | typing.SupportsIndex = 0.05, max_body_slip: typing.SupportsFloat | typing.SupportsIndex = 0.5, yaw_bias_gain: typing.SupportsFloat | typing.SupportsIndex = 0.5, yaw_bias_speed: typing.SupportsFloat | typing.SupportsIndex = 0.5, filter_time: typing.SupportsFloat | typing.SupportsIndex = 1.0, yaw_scale: bool = False, yaw_scale_rate: typing.SupportsFloat | typing.SupportsIndex = 1.0, max_yaw_scale: typing.SupportsFloat | typing.SupportsIndex = 0.5, actuator_lag: bool = False, max_actuator_lag: typing.SupportsFloat | typing.SupportsIndex = 0.25, actuator_lag_weight: typing.SupportsFloat | typing.SupportsIndex = 25.0, speed_scale: bool = False, yaw_lag: bool = False, yaw_lag_acceleration: typing.SupportsFloat | typing.SupportsIndex = 0.7, lag_evidence: typing.SupportsFloat | typing.SupportsIndex = 0.02) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def actuator_lag(self) -> bool:
        """
        The drive's lag τ (v_a = v − τ v̇) learned from the translation; with yaw_lag, once τ̂ ≥ lag_evidence.
        """
    @actuator_lag.setter
    def actuator_lag(self, arg1: bool) -> None:
        ...
    @property
    def actuator_lag_weight(self) -> float:
        ...
    @actuator_lag_weight.setter
    def actuator_lag_weight(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def beyond_paper(self) -> bool:
        ...
    @property
    def body_slip_gain(self) -> float:
        ...
    @body_slip_gain.setter
    def body_slip_gain(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def body_slip_speed(self) -> float:
        ...
    @body_slip_speed.setter
    def body_slip_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def filter_time(self) -> float:
        ...
    @filter_time.setter
    def filter_time(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lag_evidence(self) -> float:
        """
        With yaw_lag and actuator_lag: the τ̂ [s] from which the translation learns τ too.
        """
    @lag_evidence.setter
    def lag_evidence(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_actuator_lag(self) -> float:
        ...
    @max_actuator_lag.setter
    def max_actuator_lag(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_body_slip(self) -> float:
        ...
    @max_body_slip.setter
    def max_body_slip(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_yaw_scale(self) -> float:
        ...
    @max_yaw_scale.setter
    def max_yaw_scale(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_scale(self) -> bool:
        """
        The forward slip as a speed scale k v R e1 (signed with v) in place of c_x ‖v‖ R e1.
        """
    @speed_scale.setter
    def speed_scale(self, arg1: bool) -> None:
        ...
    @property
    def yaw_bias_gain(self) -> float:
        ...
    @yaw_bias_gain.setter
    def yaw_bias_gain(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_bias_speed(self) -> float:
        ...
    @yaw_bias_speed.setter
    def yaw_bias_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_lag(self) -> bool:
        """
        The drive's lag τ learned from the heading's rate (θ̇ = (1 + s) r + b0 + b1 v − τ ṙ).
        """
    @yaw_lag.setter
    def yaw_lag(self, arg1: bool) -> None:
        ...
    @property
    def yaw_lag_acceleration(self) -> float:
        """
        ṙ_s [rad/s²]: the yaw acceleration that scales yaw_lag's τ against the bias.
        """
    @yaw_lag_acceleration.setter
    def yaw_lag_acceleration(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_scale_rate(self) -> float:
        ...
    @yaw_scale_rate.setter
    def yaw_scale_rate(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DisturbanceEstimate:
    """
    δ̂ = δ̂_w + ‖v‖ R ĉ + k̂ v R e1 and θ̇ = (1 + ŝ) r + b̂0 + b̂1 v: what the estimator knows.
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float, float, float, float, float]:
        ...
    def __init__(self, drift: typing.Any = (0.0, 0.0), drift_rate: typing.Any = (0.0, 0.0), body_slip: typing.Any = (0.0, 0.0), yaw_bias: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw_bias_per_speed: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw_scale: typing.SupportsFloat | typing.SupportsIndex = 0.0, actuator_lag: typing.SupportsFloat | typing.SupportsIndex = 0.0, speed_scale: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def at(self, speed: typing.SupportsFloat | typing.SupportsIndex, heading: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        δ̂ at forward speed v and heading R.
        """
    def turn_rate(self, speed: typing.SupportsFloat | typing.SupportsIndex, yaw_rate: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        The heading's rate under the command (v, r): (1 + ŝ) r + b̂0 + b̂1 v.
        """
    def yaw_rate_for(self, speed: typing.SupportsFloat | typing.SupportsIndex, rate: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        The command r that turns the heading at `rate` at speed v.
        """
    @property
    def actuator_lag(self) -> float:
        ...
    @property
    def body_slip(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def drift(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def drift_rate(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def speed_scale(self) -> float:
        ...
    @property
    def yaw_bias(self) -> float:
        ...
    @property
    def yaw_bias_per_speed(self) -> float:
        ...
    @property
    def yaw_scale(self) -> float:
        ...
class SampledExtendedEstimator:
    """
    World drift (the paper's I&I), body-frame slip and yaw bias from the sampled poses.
    """
    def __getstate__(self) -> tuple[EstimatorGains, EstimatorModel, float, tuple]:
        ...
    def __init__(self, gains: EstimatorGains, model: EstimatorModel, period: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def reset(self, position: typing.Any, heading: typing.Any, disturbance_prior: typing.Any = None, rate_prior: typing.Any = None) -> None:
        ...
    def update(self, position: typing.Any, heading: typing.Any, speed: typing.SupportsFloat | typing.SupportsIndex, yaw_rate: typing.SupportsFloat | typing.SupportsIndex, hold: bool = False) -> Status:
        """
        New measured pose and the (v, r) held over the period that just ended; hold keeps the estimates.
        """
    @property
    def estimate(self) -> DisturbanceEstimate:
        ...
    @property
    def model(self) -> EstimatorModel:
        ...
class HeadingMode:
    """
    BIDIRECTIONAL: the paper's law (θ̃ = 0 and π stable). FORWARD_ONLY: never v < 0, θ̃ = 0 the only stable heading.
    
    Members:
    
      BIDIRECTIONAL
    
      FORWARD_ONLY
    
      BACKWARD_ONLY
    
      DIRECTION_OF_TRAVEL
    """
    BACKWARD_ONLY: typing.ClassVar[HeadingMode]
    BIDIRECTIONAL: typing.ClassVar[HeadingMode]
    DIRECTION_OF_TRAVEL: typing.ClassVar[HeadingMode]
    FORWARD_ONLY: typing.ClassVar[HeadingMode]
    __members__: typing.ClassVar[dict[str, HeadingMode]]
    @typing.overload
    def __eq__(self, other: HeadingMode) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: HeadingMode) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class TrackerGains:
    """
    K_P (symmetric positive definite 2x2, or a scalar) and k_r > 0, both scaled by up to transient_gain ≥ 1 as the position error grows to transient_error [m].
    """
    @staticmethod
    def paper() -> TrackerGains:
        """
        K_P = 0.7 I, k_r = 2.5.
        """
    @staticmethod
    def robot() -> TrackerGains:
        """
        The Controller's default: K_P = I, k_r = 15 (one-way heading loop and turn in place at 3 rad/s), 5 times both from 6 cm of position error on.
        """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"], float, float, float]:
        ...
    def __init__(self, kp: typing.Any = 0.7, kr: typing.SupportsFloat | typing.SupportsIndex = 2.5, transient_gain: typing.SupportsFloat | typing.SupportsIndex = 1.0, transient_error: typing.SupportsFloat | typing.SupportsIndex = 0.2) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def kp(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @kp.setter
    def kp(self, arg1: typing.Any) -> None:
        ...
    @property
    def kr(self) -> float:
        ...
    @kr.setter
    def kr(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def transient_error(self) -> float:
        """
        The position error [m] from which the gains are transient_gain times their own.
        """
    @transient_error.setter
    def transient_error(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def transient_gain(self) -> float:
        """
        The factor on K_P and k_r far from the reference (≥ 1; 1: constant gains, the paper's).
        """
    @transient_gain.setter
    def transient_gain(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TrackerOutput:
    """
    The command (v, r) and every intermediate of the law.
    """
    def __getstate__(self) -> tuple[float, float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], SO2, float, float, float, Status]:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def attitude_error(self) -> float:
        """
        e_R = sin θ̃
        """
    @property
    def desired_heading(self) -> SO2:
        """
        R_d
        """
    @property
    def desired_yaw_rate(self) -> float:
        """
        r_d
        """
    @property
    def speed(self) -> float:
        """
        v
        """
    @property
    def status(self) -> Status:
        ...
    @property
    def trace(self) -> float:
        """
        tr(R̃) = 2 cos θ̃
        """
    @property
    def u(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        u, eq. (8)
        """
    @property
    def u_dot(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def yaw_rate(self) -> float:
        """
        r
        """
class GeometricTracker:
    """
    The geometric tracker on SO(2), eqs. (3), (8), (11).
    """
    def __getstate__(self) -> tuple[TrackerGains, float, HeadingMode]:
        ...
    def __init__(self, gains: TrackerGains = ..., minimum_speed: typing.SupportsFloat | typing.SupportsIndex = 1e-08, mode: HeadingMode = ...) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def compute(self, position: typing.Any, heading: typing.Any, reference_position: typing.Any, reference_velocity: typing.Any, reference_acceleration: typing.Any = None, disturbance_estimate: typing.Any = None, disturbance_rate_estimate: typing.Any = None, reference_heading: typing.Any = None, reference_yaw_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> TrackerOutput:
        """
        The law at one instant; reference_heading [rad] and reference_yaw_rate [rad/s] for a reference that carries them (a turn in place).
        """
    def compute_batch(self, positions: typing.Any, headings: typing.Any, reference_positions: typing.Any, reference_velocities: typing.Any, reference_accelerations: typing.Any = None, disturbance_estimates: typing.Any = None, disturbance_rate_estimates: typing.Any = None) -> dict:
        """
        The law at n instants at once (arrays of shape (n, 2) and headings (n,)); returns a dict of arrays.
        """
    def compute_extended(self, position: typing.Any, heading: typing.Any, reference_position: typing.Any, reference_velocity: typing.Any, reference_acceleration: typing.Any = None, estimate: DisturbanceEstimate = ..., held_heading: typing.Any = None, hold: bool = False) -> TrackerOutput:
        """
        The law with an estimate beyond the paper's (δ = δ_w + ‖v‖ R c, θ̇ = (1 + s) r + b0 + b1 v), the fixed points of v and r_d solved in closed form.
        """
    @property
    def gains(self) -> TrackerGains:
        ...
    @property
    def minimum_speed(self) -> float:
        ...
    @property
    def mode(self) -> HeadingMode:
        ...
class ActuatorErrors:
    """
    The drive's errors the controller does not know: wheel radii and track against the nominal, a first-order wheel-speed lag, a yaw-rate bias.
    """
    def __getstate__(self) -> tuple[float, float, float, float, float, float]:
        ...
    def __init__(self, track_width: typing.SupportsFloat | typing.SupportsIndex = 0.3, left_radius_scale: typing.SupportsFloat | typing.SupportsIndex = 1.0, right_radius_scale: typing.SupportsFloat | typing.SupportsIndex = 1.0, track_scale: typing.SupportsFloat | typing.SupportsIndex = 1.0, wheel_lag: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw_bias: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def body_rates(self, wheels: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        (v, r) that wheel surface speeds (left, right) give on the true drive.
        """
    def delivered(self, speed: typing.SupportsFloat | typing.SupportsIndex, yaw_rate: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        (v, r) delivered for a command held until the lag settles.
        """
    def wheel_command(self, speed: typing.SupportsFloat | typing.SupportsIndex, yaw_rate: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        Wheel surface speeds (left, right) the nominal model commands.
        """
    @property
    def left_radius_scale(self) -> float:
        ...
    @left_radius_scale.setter
    def left_radius_scale(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def nominal(self) -> bool:
        ...
    @property
    def right_radius_scale(self) -> float:
        ...
    @right_radius_scale.setter
    def right_radius_scale(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_scale(self) -> float:
        ...
    @track_scale.setter
    def track_scale(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_width(self) -> float:
        ...
    @track_width.setter
    def track_width(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_lag(self) -> float:
        ...
    @wheel_lag.setter
    def wheel_lag(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_bias(self) -> float:
        ...
    @yaw_bias.setter
    def yaw_bias(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DisturbanceKind:
    """
    Members:
    
      NONE
    
      CONSTANT
    
      SPEED_PROPORTIONAL_SLIP
    
      ROTATING_DRIFT
    
      BODY_SLIP
    """
    BODY_SLIP: typing.ClassVar[DisturbanceKind]
    CONSTANT: typing.ClassVar[DisturbanceKind]
    NONE: typing.ClassVar[DisturbanceKind]
    ROTATING_DRIFT: typing.ClassVar[DisturbanceKind]
    SPEED_PROPORTIONAL_SLIP: typing.ClassVar[DisturbanceKind]
    __members__: typing.ClassVar[dict[str, DisturbanceKind]]
    @typing.overload
    def __eq__(self, other: DisturbanceKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: DisturbanceKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Disturbance:
    """
    Translational disturbance models (none, constant, speed-proportional slip, rotating drift, body slip), with the drive's errors.
    """
    @staticmethod
    def actuators_only(errors: ActuatorErrors) -> Disturbance:
        """
        No translational disturbance, the drive's errors alone.
        """
    @staticmethod
    def body_slip(c: typing.Any) -> Disturbance:
        """
        δ = ‖v‖ R c: a slip constant in the body frame, scaling with speed.
        """
    @staticmethod
    def constant(delta: typing.Any) -> Disturbance:
        ...
    @staticmethod
    def none() -> Disturbance:
        ...
    @staticmethod
    def paper() -> Disturbance:
        """
        δx = δy = 0.1.
        """
    @staticmethod
    def rotating_drift(delta0: typing.Any, rate: typing.SupportsFloat | typing.SupportsIndex) -> Disturbance:
        """
        δ(t) = exp(ω t) δ0: a drift whose direction turns at ω = rate [rad/s].
        """
    @staticmethod
    def speed_proportional_slip(delta_x: typing.SupportsFloat | typing.SupportsIndex, delta_y: typing.SupportsFloat | typing.SupportsIndex) -> Disturbance:
        """
        δ = ‖v‖ diag(δx, δy) R e2 (‖v‖ the absolute forward speed).
        """
    def __call__(self, speed: typing.SupportsFloat | typing.SupportsIndex, heading: typing.Any, time: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def __getstate__(self) -> tuple[DisturbanceKind, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float, ActuatorErrors]:
        ...
    def __init__(self) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def with_actuators(self, errors: ActuatorErrors) -> Disturbance:
        """
        This disturbance with the drive's errors.
        """
    @property
    def actuators(self) -> ActuatorErrors:
        ...
    @property
    def kind(self) -> DisturbanceKind:
        ...
    @property
    def parameters(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def rate(self) -> float:
        ...
class Pose:
    """
    Position X and heading R.
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], SO2]:
        ...
    def __init__(self, position: typing.Any = (0.0, 0.0), heading: typing.Any = 0.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def heading(self) -> SO2:
        ...
    @property
    def position(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class Unicycle:
    """
    Plant: Ẋ = v R e1 + δ, Ṙ = R hat(r).
    """
    def __getstate__(self) -> tuple[Disturbance]:
        ...
    def __init__(self, disturbance: Disturbance = ...) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def delivered(self, wheels: typing.Any, speed: typing.SupportsFloat | typing.SupportsIndex, yaw_rate: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        (v, r) the drive delivers now.
        """
    def exact_step(self, pose: Pose, speed: typing.SupportsFloat | typing.SupportsIndex, yaw_rate: typing.SupportsFloat | typing.SupportsIndex, h: typing.SupportsFloat | typing.SupportsIndex, time: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Pose:
        """
        The exact step of a held (v, r), the wheels starting at the command's speeds.
        """
    def exact_step_with_wheels(self, pose: Pose, wheels: typing.Any, speed: typing.SupportsFloat | typing.SupportsIndex, yaw_rate: typing.SupportsFloat | typing.SupportsIndex, h: typing.SupportsFloat | typing.SupportsIndex, time: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> tuple[Pose, numpy.typing.NDArray[numpy.float64]]:
        """
        The exact step from the wheels' surface speeds (left, right): (pose, wheels) at its end.
        """
    def rk4_step(self, pose: Pose, speed: typing.SupportsFloat | typing.SupportsIndex, yaw_rate: typing.SupportsFloat | typing.SupportsIndex, h: typing.SupportsFloat | typing.SupportsIndex, time: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Pose:
        ...
    def velocity(self, pose: Pose, speed: typing.SupportsFloat | typing.SupportsIndex, time: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def disturbance(self) -> Disturbance:
        ...
class DifferentialDrive:
    """
    The drive's kinematics: body rates (v, r) to wheel angular speeds, back, and odometry.
    """
    def __getstate__(self) -> tuple[float, float, float]:
        ...
    def __init__(self, track_width: typing.SupportsFloat | typing.SupportsIndex, wheel_radius: typing.SupportsFloat | typing.SupportsIndex, right_radius: typing.Any = None) -> None:
        """
        wheel_radius is the left wheel's too unless right_radius is given.
        """
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def body_rates(self, left: typing.SupportsFloat | typing.SupportsIndex, right: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
        """
        (v, r) for the wheel angular speeds: the inverse of wheel_speeds.
        """
    def odometry(self, pose: Pose, left_angle: typing.SupportsFloat | typing.SupportsIndex, right_angle: typing.SupportsFloat | typing.SupportsIndex) -> Pose:
        """
        The pose after the wheels turned by these angles [rad] at constant speeds (the exact arc).
        """
    def wheel_speeds(self, speed: typing.SupportsFloat | typing.SupportsIndex, yaw_rate: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        (ω_left, ω_right) [rad/s] for (v, r).
        """
    @property
    def left_radius(self) -> float:
        ...
    @property
    def right_radius(self) -> float:
        ...
    @property
    def track_width(self) -> float:
        ...
class Side:
    """
    One-sided limit at a breakpoint: LEFT takes (a, t], RIGHT takes [t, b).
    
    Members:
    
      LEFT
    
      RIGHT
    """
    LEFT: typing.ClassVar[Side]
    RIGHT: typing.ClassVar[Side]
    __members__: typing.ClassVar[dict[str, Side]]
    @typing.overload
    def __eq__(self, other: Side) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Side) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class AfterEnd:
    """
    What a piecewise reference does after its last segment.
    
    Members:
    
      EXTRAPOLATE
    
      HOLD
    """
    EXTRAPOLATE: typing.ClassVar[AfterEnd]
    HOLD: typing.ClassVar[AfterEnd]
    __members__: typing.ClassVar[dict[str, AfterEnd]]
    @typing.overload
    def __eq__(self, other: AfterEnd) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: AfterEnd) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Direction:
    """
    Which way the robot faces while it follows a reference, when it says so.
    
    Members:
    
      BACKWARD
    
      ANY
    
      FORWARD
    """
    ANY: typing.ClassVar[Direction]
    BACKWARD: typing.ClassVar[Direction]
    FORWARD: typing.ClassVar[Direction]
    __members__: typing.ClassVar[dict[str, Direction]]
    @typing.overload
    def __eq__(self, other: Direction) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Direction) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ReferenceState:
    """
    X_d, Ẋ_d, Ẍ_d at one instant, the direction of travel if it has one, and the robot's heading and yaw rate if it carries them (a turn in place).
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], Direction, bool, SO2, float]:
        ...
    def __init__(self, position: typing.Any, velocity: typing.Any, acceleration: typing.Any = None, direction: Direction = ..., heading: typing.Any = None, yaw_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def acceleration(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def direction(self) -> Direction:
        ...
    @property
    def has_heading(self) -> bool:
        ...
    @property
    def heading(self) -> typing.Any:
        """
        The heading [rad] the robot is to have, or None where the reference carries none.
        """
    @property
    def position(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def yaw_rate(self) -> float:
        ...
class PiecewisePolynomial:
    """
    Piecewise polynomial reference, degree ≤ 5, local time per segment.
    """
    def __getstate__(self) -> tuple[list[float], typing.Any, AfterEnd, Direction, typing.Any, typing.Any, typing.Any]:
        ...
    def __init__(self, breakpoints: typing.Any, coefficients: typing.Any, after_end: AfterEnd = ..., directions: typing.Any = None, headings: typing.Any = None, turns: typing.Any = None) -> None:
        """
        coefficients[i, axis, k] multiplies (t − breakpoints[i])^k on segment i. Optional, per segment: directions (a Direction each; ANY: the reference's), headings [rad] (NaN: none; a turn in place has one) and turns[i, k], the coefficients of the angle turned from headings[i] in (t − breakpoints[i])^k.
        """
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def breakpoints(self) -> list[float]:
        ...
    def coefficients(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def directions(self) -> list:
        """
        Each segment's own direction (ANY: the reference's).
        """
    def evaluate(self, t: typing.SupportsFloat | typing.SupportsIndex, side: Side = ...) -> ReferenceState:
        ...
    def evaluate_many(self, times: typing.Any, side: Side = ...) -> dict:
        ...
    def headings(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Each segment's heading at its start [rad], NaN where it carries none.
        """
    def turns(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        turns[i, k]: the angle turned from headings[i], coefficient of (t − breakpoints[i])^k.
        """
    @property
    def after_end(self) -> AfterEnd:
        ...
    @property
    def direction(self) -> Direction:
        """
        The direction of travel its states say (ANY: none; BACKWARD: driven in reverse).
        """
    @direction.setter
    def direction(self, arg1: Direction) -> None:
        ...
    @property
    def end_time(self) -> float:
        ...
    @property
    def has_heading(self) -> bool:
        """
        Whether a segment carries a heading of its own (a turn in place).
        """
    @property
    def start_time(self) -> float:
        ...
class Circle:
    """
    X_d = c + ρ (cos(ωt + φ), sin(ωt + φ)).
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float, float, float]:
        ...
    def __init__(self, center: typing.Any, radius: typing.SupportsFloat | typing.SupportsIndex, angular_rate: typing.SupportsFloat | typing.SupportsIndex, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def breakpoints(self) -> list[float]:
        ...
    def evaluate(self, t: typing.SupportsFloat | typing.SupportsIndex, side: Side = ...) -> ReferenceState:
        ...
    def evaluate_many(self, times: typing.Any, side: Side = ...) -> dict:
        ...
    @property
    def angular_rate(self) -> float:
        ...
    @property
    def center(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def phase(self) -> float:
        ...
    @property
    def radius(self) -> float:
        ...
class SimulationConfig:
    """
    Gains, disturbance, initial state, duration and step of a run.
    """
    disturbance: Disturbance
    estimator: EstimatorGains
    mode: HeadingMode
    tracker: TrackerGains
    @staticmethod
    def paper(duration: typing.SupportsFloat | typing.SupportsIndex) -> SimulationConfig:
        """
        The paper's Section 4 set-up.
        """
    def __getstate__(self) -> tuple[TrackerGains, EstimatorGains, Disturbance, Pose, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float, float, float, float, HeadingMode]:
        ...
    def __init__(self, tracker: TrackerGains = ..., estimator: EstimatorGains = ..., disturbance: Disturbance = ..., initial_position: typing.Any = (0.0, 0.0), initial_heading: typing.Any = 0.0, disturbance_prior: typing.Any = None, rate_prior: typing.Any = None, start_time: typing.SupportsFloat | typing.SupportsIndex = 0.0, duration: typing.SupportsFloat | typing.SupportsIndex = 1.0, step: typing.SupportsFloat | typing.SupportsIndex = 0.01, minimum_speed: typing.SupportsFloat | typing.SupportsIndex = 1e-08, mode: HeadingMode = ...) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def disturbance_prior(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @disturbance_prior.setter
    def disturbance_prior(self, arg1: typing.Any) -> None:
        ...
    @property
    def duration(self) -> float:
        ...
    @duration.setter
    def duration(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_heading(self) -> SO2:
        ...
    @initial_heading.setter
    def initial_heading(self, arg1: typing.Any) -> None:
        ...
    @property
    def initial_position(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @initial_position.setter
    def initial_position(self, arg1: typing.Any) -> None:
        ...
    @property
    def minimum_speed(self) -> float:
        ...
    @minimum_speed.setter
    def minimum_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate_prior(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @rate_prior.setter
    def rate_prior(self, arg1: typing.Any) -> None:
        ...
    @property
    def start_time(self) -> float:
        ...
    @start_time.setter
    def start_time(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def step(self) -> float:
        ...
    @step.setter
    def step(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SimulationLog:
    """
    Time series of a run: one row per step boundary.
    """
    def __getstate__(self) -> tuple:
        ...
    def __len__(self) -> int:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def attitude_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def disturbance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def estimate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def heading(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def reference(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def speed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def status(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        ...
    @property
    def time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def yaw_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class ClosedLoopSimulation:
    """
    The continuous closed loop by RK4, steps aligned to the reference's breakpoints.
    """
    def __getstate__(self) -> tuple[SimulationConfig]:
        ...
    def __init__(self, config: SimulationConfig) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @typing.overload
    def run(self, reference: PiecewisePolynomial, progress: typing.Any = None) -> SimulationLog:
        """
        The whole run in one call; returns a SimulationLog.
        """
    @typing.overload
    def run(self, reference: Circle, progress: typing.Any = None) -> SimulationLog:
        ...
    @typing.overload
    def time_grid(self, reference: PiecewisePolynomial) -> list[float]:
        ...
    @typing.overload
    def time_grid(self, reference: Circle) -> list[float]:
        ...
    @property
    def config(self) -> SimulationConfig:
        ...
class Command:
    """
    A command (v, r) to the drive.
    """
    def __getstate__(self) -> tuple[float, float]:
        ...
    def __init__(self, speed: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def speed(self) -> float:
        ...
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_rate(self) -> float:
        ...
    @yaw_rate.setter
    def yaw_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CommandLimits:
    """
    Actuator limits; None means no limit. Wheel limits need track_width and wheel_radius.
    """
    max_acceleration: typing.Any
    max_speed: typing.Any
    max_wheel_speed: typing.Any
    max_yaw_acceleration: typing.Any
    max_yaw_rate: typing.Any
    def __getstate__(self) -> tuple[float, float, float, float, float, float, float]:
        ...
    def __init__(self, max_speed: typing.Any = None, max_yaw_rate: typing.Any = None, max_wheel_speed: typing.Any = None, track_width: typing.SupportsFloat | typing.SupportsIndex = 0.0, wheel_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_acceleration: typing.Any = None, max_yaw_acceleration: typing.Any = None) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def track_width(self) -> float:
        ...
    @track_width.setter
    def track_width(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_radius(self) -> float:
        ...
    @wheel_radius.setter
    def wheel_radius(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LimitedCommand:
    """
    A limited command and how it was limited.
    """
    def __getstate__(self) -> tuple[Command, float, bool, bool, Status]:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def command(self) -> Command:
        ...
    @property
    def curvature_preserved(self) -> bool:
        ...
    @property
    def saturated(self) -> bool:
        ...
    @property
    def scale(self) -> float:
        ...
    @property
    def status(self) -> Status:
        ...
class CommandLimiter:
    """
    Applies CommandLimits, keeping the curvature r/v.
    """
    def __getstate__(self) -> tuple[CommandLimits]:
        ...
    def __init__(self, limits: CommandLimits) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def apply(self, requested: Command, previous: Command | None = None, period: typing.Any = None) -> LimitedCommand:
        """
        Magnitude limits; with previous and period, the rate limits too.
        """
    def wheel_speeds(self, command: Command) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def within_limits(self, command: Command) -> bool:
        ...
    @property
    def limits(self) -> CommandLimits:
        ...
class KanayamaTracker:
    """
    Kanayama et al. 1990: v = v_r cos e_θ + K_x e_x, r = ω_r + v_r (K_y e_y + K_θ sin e_θ).
    """
    def __getstate__(self) -> tuple[float, float, float]:
        ...
    def __init__(self, kx: typing.SupportsFloat | typing.SupportsIndex = 1.0, ky: typing.SupportsFloat | typing.SupportsIndex = 4.0, ktheta: typing.SupportsFloat | typing.SupportsIndex = 2.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def compute(self, position: typing.Any, heading: typing.Any, reference_position: typing.Any, reference_velocity: typing.Any, reference_acceleration: typing.Any = None, direction: Direction = ...) -> tuple:
        """
        (v, r, status) at one instant; BACKWARD tracks the reference in reverse.
        """
class SamsonTracker:
    """
    Samson-type law (Ramsete): v = v_r cos e_θ + k e_x, r = ω_r + k e_θ + b v_r sinc(e_θ) e_y.
    """
    def __getstate__(self) -> tuple[float, float]:
        ...
    def __init__(self, b: typing.SupportsFloat | typing.SupportsIndex = 2.0, zeta: typing.SupportsFloat | typing.SupportsIndex = 0.7) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def compute(self, position: typing.Any, heading: typing.Any, reference_position: typing.Any, reference_velocity: typing.Any, reference_acceleration: typing.Any = None, direction: Direction = ...) -> tuple:
        """
        (v, r, status) at one instant; BACKWARD tracks the reference in reverse.
        """
class OffsetPointTracker:
    """
    Input-output linearisation of the point X + b R e1.
    """
    def __getstate__(self) -> tuple[float, float]:
        ...
    def __init__(self, offset: typing.SupportsFloat | typing.SupportsIndex = 0.2, k: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def compute(self, position: typing.Any, heading: typing.Any, reference_position: typing.Any, reference_velocity: typing.Any, reference_acceleration: typing.Any = None, direction: Direction = ...) -> tuple:
        """
        (v, r, status) at one instant; BACKWARD tracks the reference in reverse.
        """
class DynamicFeedbackLinearization:
    """
    Oriolo, De Luca, Vendittelli 2002: a compensator ξ = v makes ë + K_d ė + K_p e = 0.
    """
    def __getstate__(self) -> tuple[float, float]:
        ...
    def __init__(self, kp: typing.SupportsFloat | typing.SupportsIndex = 1.0, kd: typing.SupportsFloat | typing.SupportsIndex = 2.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def compute(self, position: typing.Any, heading: typing.Any, reference_position: typing.Any, reference_velocity: typing.Any, reference_acceleration: typing.Any, xi: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float, float, Status]:
        """
        (v, r, ξ̇, status) for compensator state ξ.
        """
class LtvUnicycleTracker:
    """
    WPILib's LTV unicycle controller: an LQR of the error linearised at the reference speed, Bryson costs, a gain table over speed.
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float, float]:
        ...
    def __init__(self, tolerance: typing.Any = (0.0625, 0.125, 2.0), effort: typing.Any = (1.0, 2.0), max_speed: typing.SupportsFloat | typing.SupportsIndex = 3.0, period: typing.SupportsFloat | typing.SupportsIndex = 0.02) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def compute(self, position: typing.Any, heading: typing.Any, reference_position: typing.Any, reference_velocity: typing.Any, reference_acceleration: typing.Any = None, direction: Direction = ...) -> tuple:
        """
        (v, r, status) at one instant; BACKWARD tracks the reference in reverse.
        """
    def gain(self, speed: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 3]"]:
        """
        K(v_r) from the table, linear between its nodes.
        """
    def solve_gain(self, speed: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 3]"]:
        """
        K(v_r) solved directly.
        """
    @property
    def effort(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def max_speed(self) -> float:
        ...
    @property
    def period(self) -> float:
        ...
    @property
    def tolerance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
class YawRateFilter:
    """
    The Controller's yaw-rate filter: two first-order stages of filter_time/2 on the feedback part of r, r - omega_ff (0: none), each kept within band of it (inf: the linear filter).
    """
    def __getstate__(self) -> tuple[float, float, float]:
        ...
    def __init__(self, filter_time: typing.SupportsFloat | typing.SupportsIndex = 0.1, period: typing.SupportsFloat | typing.SupportsIndex = 0.01, band: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def apply(self, feedback: typing.SupportsFloat | typing.SupportsIndex, last: typing.SupportsFloat | typing.SupportsIndex, stage: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
        """
        One period: (y, next_stage) from the law's feedback part, the last output and the first stage's state.
        """
    @property
    def band(self) -> float:
        """
        B [rad/s]: the stages are kept within B of the input.
        """
    @property
    def enabled(self) -> bool:
        """
        False when filter_time is 0.
        """
    @property
    def filter_time(self) -> float:
        ...
    @property
    def gain(self) -> float:
        """
        Each stage's gain, 1 - exp(-2 period / filter_time).
        """
    @property
    def period(self) -> float:
        ...
class ProgressRegulation:
    """
    Progress regulation: the reference tracked at a time of the Controller's own, which waits for a robot behind it along its path and catches up within the limits.
    """
    enabled: bool
    @staticmethod
    def off() -> ProgressRegulation:
        """
        Regulation off: step(t, ...) tracks the reference at t itself.
        """
    def __getstate__(self) -> tuple[bool, float, float, float, bool]:
        ...
    def __init__(self, enabled: bool = True, tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.02, catch_up_speed: typing.SupportsFloat | typing.SupportsIndex = 0.0, catch_up_rate: typing.SupportsFloat | typing.SupportsIndex = 0.5, stall_detection: bool = False) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def catch_up_rate(self) -> float:
        """
        The largest rise of the reference clock's rate per second [1/s].
        """
    @catch_up_rate.setter
    def catch_up_rate(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def catch_up_speed(self) -> float:
        """
        The largest speed [m/s] of the reference while it catches up; 0: 0.8 of the speed limit.
        """
    @catch_up_speed.setter
    def catch_up_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stall_detection(self) -> bool:
        """
        Wait for a robot found not following its commands (held still, blocked); off by default.
        """
    @stall_detection.setter
    def stall_detection(self, arg1: bool) -> None:
        ...
    @property
    def tolerance(self) -> float:
        """
        The along-track error [m] beyond which the reference slows down for a stalled robot; at twice it, it waits.
        """
    @tolerance.setter
    def tolerance(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TractionMonitoring:
    """
    Traction monitoring: the motion measured against the motion the commands and the estimates predict; a large, fast residual is a loss of traction, which holds the estimates and limits the yaw rate until it clears.
    """
    enabled: bool
    @staticmethod
    def off() -> TractionMonitoring:
        """
        Monitoring off: traction is never reported lost.
        """
    def __getstate__(self) -> tuple[bool, float, float, float, float, float, float, float, float, float]:
        ...
    def __init__(self, enabled: bool = True, filter_time: typing.SupportsFloat | typing.SupportsIndex = 1.0, speed_threshold: typing.SupportsFloat | typing.SupportsIndex = 0.08, speed_share: typing.SupportsFloat | typing.SupportsIndex = 0.25, yaw_rate_threshold: typing.SupportsFloat | typing.SupportsIndex = 0.3, yaw_rate_share: typing.SupportsFloat | typing.SupportsIndex = 0.25, clear_time: typing.SupportsFloat | typing.SupportsIndex = 0.5, recovery_yaw_rate: typing.SupportsFloat | typing.SupportsIndex = 0.3, release_rate: typing.SupportsFloat | typing.SupportsIndex = 2.0, back_out_after: typing.SupportsFloat | typing.SupportsIndex = 3.0) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def back_out_after(self) -> float:
        """
        lost this long [s] (inf: never), the geometric law drives either way until traction is back and the robot near the reference
        """
    @back_out_after.setter
    def back_out_after(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def clear_time(self) -> float:
        """
        how long [s] both residuals stay below half their thresholds before traction is regained
        """
    @clear_time.setter
    def clear_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def filter_time(self) -> float:
        """
        τ_t [s] of the residual's low-pass
        """
    @filter_time.setter
    def filter_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def recovery_yaw_rate(self) -> float:
        """
        the bound on the yaw rate's magnitude [rad/s] while traction is lost (inf: none)
        """
    @recovery_yaw_rate.setter
    def recovery_yaw_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def release_rate(self) -> float:
        """
        the rate [rad/s²] at which that bound grows once traction is regained
        """
    @release_rate.setter
    def release_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_share(self) -> float:
        ...
    @speed_share.setter
    def speed_share(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_threshold(self) -> float:
        """
        the translational residual [m/s] beyond which, plus speed_share of the largest commanded speed, traction is lost
        """
    @speed_threshold.setter
    def speed_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_rate_share(self) -> float:
        ...
    @yaw_rate_share.setter
    def yaw_rate_share(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_rate_threshold(self) -> float:
        """
        the residual of the heading's rate [rad/s] beyond which, plus yaw_rate_share of the largest commanded yaw rate, traction is lost
        """
    @yaw_rate_threshold.setter
    def yaw_rate_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Law:
    """
    The tracking law a Controller runs: the paper's (GEOMETRIC) or a classic baseline.
    
    Members:
    
      GEOMETRIC
    
      KANAYAMA
    
      SAMSON
    
      OFFSET_POINT
    
      DYNAMIC_FEEDBACK_LINEARIZATION
    
      LTV
    """
    DYNAMIC_FEEDBACK_LINEARIZATION: typing.ClassVar[Law]
    GEOMETRIC: typing.ClassVar[Law]
    KANAYAMA: typing.ClassVar[Law]
    LTV: typing.ClassVar[Law]
    OFFSET_POINT: typing.ClassVar[Law]
    SAMSON: typing.ClassVar[Law]
    __members__: typing.ClassVar[dict[str, Law]]
    @typing.overload
    def __eq__(self, other: Law) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Law) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ControllerConfig:
    """
    Gains, limits and period of the sampled-data Controller.
    """
    estimator: EstimatorGains
    estimator_model: EstimatorModel
    law: Law
    limits: CommandLimits
    mode: HeadingMode
    tracker: TrackerGains
    @staticmethod
    def paper() -> ControllerConfig:
        """
        The paper's controller: the bidirectional law (11), the paper's gains, no yaw-rate filter.
        """
    def __getstate__(self) -> tuple[TrackerGains, EstimatorGains, CommandLimits, float, float, float, HeadingMode, int, float, Law, KanayamaTracker, SamsonTracker, OffsetPointTracker, DynamicFeedbackLinearization, EstimatorModel, float, float, float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float, bool, float, ProgressRegulation, TractionMonitoring]:
        ...
    def __init__(self, tracker: TrackerGains = ..., estimator: EstimatorGains = ..., limits: CommandLimits = ..., period: typing.SupportsFloat | typing.SupportsIndex = 0.01, stop_speed: typing.SupportsFloat | typing.SupportsIndex = 0.01, stop_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.05, mode: HeadingMode = ..., input_delay: typing.SupportsInt | typing.SupportsIndex = 0, heading_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.001, law: Law = ..., kanayama: KanayamaTracker = ..., samson: SamsonTracker = ..., offset_point: OffsetPointTracker = ..., dynamic_linearization: DynamicFeedbackLinearization = ..., estimator_model: EstimatorModel = ..., reversal_angle: typing.SupportsFloat | typing.SupportsIndex = 1.7453292519943295, reversal_window: typing.SupportsFloat | typing.SupportsIndex = 0.5, yaw_rate_filter_time: typing.SupportsFloat | typing.SupportsIndex = 0.1, ltv: LtvUnicycleTracker = ..., predict_hold: bool = True, yaw_rate_filter_band: typing.SupportsFloat | typing.SupportsIndex = 1.0, progress: ProgressRegulation = ..., traction: TractionMonitoring = ...) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def with_bandwidth(self, position_tolerance: typing.SupportsFloat | typing.SupportsIndex, speed_effort: typing.SupportsFloat | typing.SupportsIndex, speed: typing.SupportsFloat | typing.SupportsIndex) -> ControllerConfig:
        """
        This configuration with every law's gains at the bandwidth ω = speed_effort / position_tolerance (Bryson style), the posture laws linearised at `speed` (tuning.hpp).
        """
    def with_tolerances(self, position_tolerance: typing.SupportsFloat | typing.SupportsIndex, speed_effort: typing.SupportsFloat | typing.SupportsIndex) -> ControllerConfig:
        """
        This configuration with the geometric law's transient at ω = speed_effort / position_tolerance from position_tolerance on (Bryson style, as WPILib's LTV controller takes its first tolerance and effort), within what the period allows (tuning.hpp).
        """
    @property
    def heading_tolerance(self) -> float:
        ...
    @heading_tolerance.setter
    def heading_tolerance(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def input_delay(self) -> int:
        ...
    @input_delay.setter
    def input_delay(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def ltv(self) -> LtvUnicycleTracker:
        """
        The LTV baseline's tolerances, as a tracker at this period.
        """
    @property
    def period(self) -> float:
        ...
    @period.setter
    def period(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def predict_hold(self) -> bool:
        """
        The geometric law evaluated where its command acts, at the middle of its hold (input_delay periods on), from the measured pose carried forward through the commands already sent; off, at the pose as measured (the paper's law sampled).
        """
    @predict_hold.setter
    def predict_hold(self, arg1: bool) -> None:
        ...
    @property
    def progress(self) -> ProgressRegulation:
        """
        Progress regulation of step(t, ...) (ProgressRegulation; off in paper()).
        """
    @progress.setter
    def progress(self, arg1: ProgressRegulation) -> None:
        ...
    @property
    def reversal_angle(self) -> float:
        ...
    @reversal_angle.setter
    def reversal_angle(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reversal_window(self) -> float:
        ...
    @reversal_window.setter
    def reversal_window(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stop_speed(self) -> float:
        ...
    @stop_speed.setter
    def stop_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stop_tolerance(self) -> float:
        ...
    @stop_tolerance.setter
    def stop_tolerance(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def traction(self) -> TractionMonitoring:
        """
        Traction monitoring (TractionMonitoring; off in paper()).
        """
    @traction.setter
    def traction(self, arg1: TractionMonitoring) -> None:
        ...
    @property
    def yaw_rate_filter_band(self) -> float:
        """
        B [rad/s] of the yaw-rate filter: of a change of r's feedback part, all but B passes at once (inf: the linear filter).
        """
    @yaw_rate_filter_band.setter
    def yaw_rate_filter_band(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def yaw_rate_filter_time(self) -> float:
        ...
    @yaw_rate_filter_time.setter
    def yaw_rate_filter_time(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ControlOutput:
    """
    One period of the Controller: the command and how it came about.
    """
    def __getstate__(self) -> tuple[Command, Command, bool, TrackerOutput, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], Status, DisturbanceEstimate, float, float, bool, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float]:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def command(self) -> Command:
        """
        to the actuators: limited, zero on a fault
        """
    @property
    def disturbance_estimate(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def disturbance_rate_estimate(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def estimate(self) -> DisturbanceEstimate:
        """
        every component of the estimate
        """
    @property
    def lag(self) -> float:
        """
        t − τ: how far the reference's clock is behind the caller's [s]
        """
    @property
    def reference_time(self) -> float:
        """
        the reference time τ tracked (step(t, ...); NaN otherwise)
        """
    @property
    def requested(self) -> Command:
        """
        the tracker's (v, r) before the limits
        """
    @property
    def saturated(self) -> bool:
        ...
    @property
    def speed(self) -> float:
        ...
    @property
    def status(self) -> Status:
        ...
    @property
    def tracker(self) -> TrackerOutput:
        ...
    @property
    def traction_lost(self) -> bool:
        """
        traction is lost (the status is then TRACTION_LOST)
        """
    @property
    def traction_residual(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        the low-passed residual of the motion against the commands', body frame [m/s]
        """
    @property
    def traction_yaw_residual(self) -> float:
        """
        the low-passed residual of the heading's rate [rad/s]
        """
    @property
    def yaw_rate(self) -> float:
        ...
class Controller:
    """
    The sampled-data controller for a real-time loop: estimator, tracker and limits, once per period.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, config: ControllerConfig, reference: typing.Any = None) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def command(self, t: float, x: float, y: float, theta: float) -> tuple[float, float, int]:
        """
        step() for a tight Python loop: plain floats in, (v, r, status) out.
        """
    def hold_estimates(self, hold: bool) -> None:
        """
        Hold every estimate (a fault, a known loss of traction) until released; it lasts through reset().
        """
    def pause(self) -> None:
        """
        Stop the reference's clock (an emergency stop, an obstacle stop): step(t, ...) holds the reference where it is and every estimate until resume(), then catches up (progress regulation on).
        """
    def reset(self, position: typing.Any, heading: typing.Any, disturbance_prior: typing.Any = None, rate_prior: typing.Any = None) -> None:
        """
        Start from a measured pose, at rest.
        """
    def resume(self) -> None:
        """
        Start the reference's clock again.
        """
    def step(self, t: float, position: typing.Any, heading: typing.Any) -> ControlOutput:
        """
        One period at time t with the measured pose; the reference is the one given at construction.
        """
    def step_with(self, position: typing.Any, heading: typing.Any, reference_position: typing.Any, reference_velocity: typing.Any, reference_acceleration: typing.Any = None, direction: Direction | None = None) -> ControlOutput:
        """
        One period with the reference state given directly; `direction` is the way the reference is driven (Direction.BACKWARD for a reversed trajectory), None for a reference that says none.
        """
    @property
    def applied_command(self) -> Command:
        ...
    @property
    def config(self) -> ControllerConfig:
        ...
    @property
    def direction(self) -> Direction:
        """
        The direction of travel in force (ANY until the reference first moves, and after a stop).
        """
    @property
    def estimate(self) -> DisturbanceEstimate:
        """
        The estimates in force now, whichever estimator runs.
        """
    @property
    def estimates_held(self) -> bool:
        ...
    @property
    def estimator_state(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]]:
        """
        (δ̂, δ̂') and η of the sampled estimator.
        """
    @property
    def held_heading(self) -> SO2:
        ...
    @property
    def paused(self) -> bool:
        ...
    @property
    def reference_time(self) -> float:
        """
        The reference time τ the last accepted step(t, ...) tracked; NaN before the first.
        """
    @property
    def stopped(self) -> bool:
        ...
class ControllerBank:
    """
    N Controllers with one configuration on one reference, stepped from arrays in one call without the GIL. Robot i is exactly the Controller it would be alone.
    """
    def __getstate__(self) -> tuple[ControllerConfig, typing.Any, list]:
        ...
    def __init__(self, config: ControllerConfig, robots: typing.SupportsInt | typing.SupportsIndex, reference: typing.Any) -> None:
        ...
    def __len__(self) -> int:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def pause(self, robot: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Stop robot `robot`'s reference clock (Controller.pause).
        """
    def reset(self, positions: typing.Any, headings: typing.Any) -> None:
        """
        Start every robot from its measured pose, at rest.
        """
    def resume(self, robot: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Start robot `robot`'s reference clock again (Controller.resume).
        """
    def step(self, t: typing.SupportsFloat | typing.SupportsIndex, positions: typing.Any, headings: typing.Any) -> dict:
        """
        One period for every robot: positions (n, 2) and headings (n,) in; a dict of arrays speed, yaw_rate and status (the Status values as integers) out.
        """
    @property
    def config(self) -> ControllerConfig:
        ...
class SampledSimulationConfig:
    """
    A robot under the Controller: zero-order hold, exact plant, noise and delay.
    """
    controller: ControllerConfig
    disturbance: Disturbance
    def __getstate__(self) -> tuple[ControllerConfig, Disturbance, Pose, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float, float, float, float, int, list, list]:
        ...
    def __init__(self, controller: ControllerConfig = ..., disturbance: Disturbance = ..., initial_position: typing.Any = (0.0, 0.0), initial_heading: typing.Any = 0.0, disturbance_prior: typing.Any = None, start_time: typing.SupportsFloat | typing.SupportsIndex = 0.0, duration: typing.SupportsFloat | typing.SupportsIndex = 1.0, position_noise: typing.SupportsFloat | typing.SupportsIndex = 0.0, heading_noise: typing.SupportsFloat | typing.SupportsIndex = 0.0, seed: typing.SupportsInt | typing.SupportsIndex = 1, stops: typing.Any = [], speed_zones: typing.Any = []) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def disturbance_prior(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @disturbance_prior.setter
    def disturbance_prior(self, arg1: typing.Any) -> None:
        ...
    @property
    def duration(self) -> float:
        ...
    @duration.setter
    def duration(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_noise(self) -> float:
        ...
    @heading_noise.setter
    def heading_noise(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_heading(self) -> SO2:
        ...
    @initial_heading.setter
    def initial_heading(self, arg1: typing.Any) -> None:
        ...
    @property
    def initial_position(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @initial_position.setter
    def initial_position(self, arg1: typing.Any) -> None:
        ...
    @property
    def position_noise(self) -> float:
        ...
    @position_noise.setter
    def position_noise(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_zones(self) -> list:
        """
        Slow zones: a list of tuples of a start and an end time [s] and a speed limit [m/s], the Controller's speed limit lowered to it from the start to the end.
        """
    @speed_zones.setter
    def speed_zones(self, arg1: typing.Any) -> None:
        ...
    @property
    def start_time(self) -> float:
        ...
    @start_time.setter
    def start_time(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stops(self) -> list:
        """
        Wheel stops: a list of tuples of a start time [s], a length [s] and whether the Controller is told (it is then paused over the stop); the wheels are held still whatever the command.
        """
    @stops.setter
    def stops(self, arg1: typing.Any) -> None:
        ...
class SampledLog(SimulationLog):
    """
    One row per sample; commands are those in effect from that sample on.
    """
    def __getstate__(self) -> tuple[tuple, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]]:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def requested_speed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def requested_yaw_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def saturated(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        ...
class SampledSimulation:
    """
    Runs a SampledSimulationConfig on a reference, in C++.
    """
    def __getstate__(self) -> tuple[SampledSimulationConfig]:
        ...
    def __init__(self, config: SampledSimulationConfig) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def run(self, reference: typing.Any, progress: typing.Any = None) -> SampledLog:
        """
        The whole run in one call; returns a SampledLog. Ctrl-C stops it (KeyboardInterrupt); progress(done, total), when given, is called with the samples done every 50 ms.
        """
    @property
    def config(self) -> SampledSimulationConfig:
        ...
class TrajectoryConstraints:
    """
    The limits a trajectory is timed under; None means no such limit (speed, acceleration and deceleration are required).
    """
    max_centripetal_acceleration: typing.Any
    max_wheel_speed: typing.Any
    max_yaw_rate: typing.Any
    def __getstate__(self) -> tuple[float, float, float, float, float, float, float, float, float, float, float, bool, float, bool]:
        ...
    def __init__(self, max_speed: typing.SupportsFloat | typing.SupportsIndex = 1.0, max_acceleration: typing.SupportsFloat | typing.SupportsIndex = 1.0, max_deceleration: typing.SupportsFloat | typing.SupportsIndex = 1.0, max_centripetal_acceleration: typing.Any = None, max_yaw_rate: typing.Any = None, max_wheel_speed: typing.Any = None, track_width: typing.SupportsFloat | typing.SupportsIndex = 0.3, wheel_radius: typing.SupportsFloat | typing.SupportsIndex = 0.05, start_speed: typing.SupportsFloat | typing.SupportsIndex = 0.0, end_speed: typing.SupportsFloat | typing.SupportsIndex = 0.0, step: typing.SupportsFloat | typing.SupportsIndex = 0.01, reversed: bool = False, max_yaw_acceleration: typing.Any = None, optimize_shape: bool = False) -> None:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def end_speed(self) -> float:
        ...
    @end_speed.setter
    def end_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_acceleration(self) -> float:
        ...
    @max_acceleration.setter
    def max_acceleration(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_deceleration(self) -> float:
        ...
    @max_deceleration.setter
    def max_deceleration(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_speed(self) -> float:
        ...
    @max_speed.setter
    def max_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_yaw_acceleration(self) -> typing.Any:
        """
        The largest yaw acceleration in a turn in place [rad/s²] (a Route); None: each wheel within max_acceleration and max_deceleration.
        """
    @max_yaw_acceleration.setter
    def max_yaw_acceleration(self, arg1: typing.Any) -> None:
        ...
    @property
    def optimize_shape(self) -> bool:
        """
        Shape the path for time: each inner pose's curvature and each segment's tangent length chosen for the shortest duration (tens of ms for 100 poses), the curvature still continuous.
        """
    @optimize_shape.setter
    def optimize_shape(self, arg0: bool) -> None:
        ...
    @property
    def reversed(self) -> bool:
        """
        The robot drives the path backwards (the reference says BACKWARD).
        """
    @reversed.setter
    def reversed(self, arg0: bool) -> None:
        ...
    @property
    def start_speed(self) -> float:
        ...
    @start_speed.setter
    def start_speed(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def step(self) -> float:
        ...
    @step.setter
    def step(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_width(self) -> float:
        ...
    @track_width.setter
    def track_width(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_radius(self) -> float:
        ...
    @wheel_radius.setter
    def wheel_radius(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Trajectory:
    """
    A curvature-continuous path through poses (quintic Hermite), timed under constraints by the forward-backward pass: the fastest profile that meets them at every sample.
    """
    def __getstate__(self) -> tuple[numpy.typing.NDArray[numpy.float64], TrajectoryConstraints, bool]:
        ...
    def __init__(self, poses: typing.Any, constraints: TrajectoryConstraints = ...) -> None:
        """
        poses: (n, 3) array of x, y, heading [rad], the heading the direction of travel. Inner rows may all leave the heading NaN (a start pose, points, an end pose, as WPILib takes them): the headings are then those of WPILib's spline through the points, and of the shape searched for time (optimize_shape) and WPILib's clamped cubic the trajectory takes the faster.
        """
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def evaluate(self, t: typing.SupportsFloat | typing.SupportsIndex) -> ReferenceState:
        ...
    def reference(self) -> PiecewisePolynomial:
        """
        The trajectory as a PiecewisePolynomial (quintic Hermite through every sample), for the Controller, the simulations and batch_simulate.
        """
    @property
    def constraints(self) -> TrajectoryConstraints:
        ...
    @property
    def duration(self) -> float:
        ...
    @property
    def length(self) -> float:
        ...
    @property
    def pose_curvatures(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The path's curvature at each pose [1/m] (0 unless shaped for time).
        """
    @property
    def poses(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The poses the path goes through, (n, 3): x, y, heading (the headings chosen where they were left NaN).
        """
    @property
    def samples(self) -> dict:
        """
        The profile: arrays t, s (arc length), x, y, heading, speed, yaw_rate, curvature and acceleration (the tangential acceleration over the interval that starts at each sample).
        """
    @property
    def tangent_scales(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Each segment's tangent length over its chord (1.2 unless shaped for time).
        """
class LegKind:
    """
    A leg of a Route: a drive (forwards or backwards) or a turn in place.
    
    Members:
    
      DRIVE
    
      TURN
    """
    DRIVE: typing.ClassVar[LegKind]
    TURN: typing.ClassVar[LegKind]
    __members__: typing.ClassVar[dict[str, LegKind]]
    @typing.overload
    def __eq__(self, other: LegKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: LegKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Route:
    """
    A route through the robot's poses as a planner gives them (the heading is the way the robot faces): consecutive poses at one point are a turn in place, a segment whose chord points against the poses is driven backwards, and each leg is timed under the constraints (turns under max_yaw_rate and max_yaw_acceleration, each wheel within the centre's limits).
    """
    def __getstate__(self) -> tuple[numpy.typing.NDArray[numpy.float64], TrajectoryConstraints, bool]:
        ...
    def __init__(self, poses: typing.Any, constraints: TrajectoryConstraints = ...) -> None:
        """
        poses: (n, 3) array of x, y, heading [rad], the heading the way the robot faces; inner rows may all leave it NaN, as for Trajectory.
        """
    def __reduce_ex__(self, protocol):
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def evaluate(self, t: typing.SupportsFloat | typing.SupportsIndex, side: Side = ...) -> ReferenceState:
        ...
    def reference(self) -> PiecewisePolynomial:
        """
        The route as a PiecewisePolynomial (each drive's direction, each turn's heading), for the Controller, the simulations and batch_simulate.
        """
    @property
    def constraints(self) -> TrajectoryConstraints:
        ...
    @property
    def duration(self) -> float:
        ...
    @property
    def legs(self) -> list:
        """
        Per leg a dict: kind, start, duration, first_pose, last_pose, and direction and length (a drive) or angle and peak_yaw_rate (a turn).
        """
    @property
    def length(self) -> float:
        """
        The distance driven [m] (turns in place add none).
        """
    @property
    def poses(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def samples(self) -> dict:
        """
        The profile as the robot drives it: arrays t, leg, x, y, heading (the robot's), speed (negative backwards), yaw_rate, curvature (of the robot's heading over its signed distance, so that speed × curvature is the yaw rate; 0 in a turn in place, where the yaw rate says the turn) and acceleration (signed as the speed).
        """
def batch_simulate(base: SampledSimulationConfig, reference: typing.Any, initial_positions: typing.Any = None, initial_headings: typing.Any = None, kp: typing.Any = None, kr: typing.Any = None, gamma1: typing.Any = None, gamma2: typing.Any = None, disturbances: typing.Any = None, seeds: typing.Any = None, settle_after: typing.SupportsFloat | typing.SupportsIndex = 0.0, settle_band: typing.SupportsFloat | typing.SupportsIndex = 0.01, threads: typing.SupportsInt | typing.SupportsIndex = 0, record_every: typing.SupportsInt | typing.SupportsIndex = 0, progress: typing.Any = None) -> dict:
    """
    Many sampled-data runs of `base` on one reference in one call, spread over `threads` threads (0: all cores) with no Python in the loop. Each array (one row per run) replaces that part of `base`: initial_positions (n, 2), initial_headings (n,), kp, kr, gamma1, gamma2 (n,) isotropic gains, disturbances (n, 2) parameters of base's disturbance model, seeds (n,) for the noise. Returns a dict of arrays of metrics, one entry per run, and with record_every > 0 also t, X (n, records, 2), theta. Ctrl-C stops it (KeyboardInterrupt); progress(done, total), when given, is called with the samples done over all runs every 50 ms.
    """
def circle(center: typing.Any, radius: typing.SupportsFloat | typing.SupportsIndex, angular_rate: typing.SupportsFloat | typing.SupportsIndex, phase: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Circle:
    ...
def cubic_hermite(delta: typing.Any, slope0: typing.Any, slope1: typing.Any, h: typing.Any) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
    """
    Per interval, the cubic Hermite on [0, h] from 0 to delta with slopes slope0 and slope1: its coefficients of τ² and τ³ (the library's one form, as the references' headings use it).
    """
def from_samples(times: typing.Any, positions: typing.Any, velocities: typing.Any = None, accelerations: typing.Any = None, after_end: AfterEnd = ...) -> PiecewisePolynomial:
    """
    Reference through sampled points: quintic Hermite (p, v, a), cubic Hermite (p, v) or natural spline (p).
    """
def line(start: typing.Any, velocity: typing.Any, duration: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> PiecewisePolynomial:
    ...
def parabola(A: typing.SupportsFloat | typing.SupportsIndex = 0.05, B: typing.SupportsFloat | typing.SupportsIndex = 0.001) -> PiecewisePolynomial:
    """
    The paper's Table 2.
    """
def rest_to_rest(waypoints: typing.Any, durations: typing.Any, dwell: typing.SupportsFloat | typing.SupportsIndex = 0.0, face_next: bool = False) -> PiecewisePolynomial:
    """
    Rest-to-rest quintic moves through waypoints, pausing `dwell` s at each, holding the last; with `face_next` each pause carries the heading of the move after it (the robot turns during the pause).
    """
def round_corners(points: typing.Any, max_deviation: typing.SupportsFloat | typing.SupportsIndex) -> dict:
    """
    A polyline's corners turned for a Trajectory: points (n, 2) to a dict of poses (m, 3) (each corner two poses, `cut` before and after it along its segments), and per inner point the deviation [m] by which the path passes it (at most max_deviation; less where a segment is short: a corner takes at most 45 % of each) and the cut [m].
    """
def solve_dare(a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], b: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 2]"], q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], r: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    The stabilising solution P of P = AᵀPA − AᵀPB(R + BᵀPB)⁻¹BᵀPA + Q for 3 states and 2 inputs (the LTV baseline's size), by the structure-preserving doubling algorithm.
    """
def square(A: typing.SupportsFloat | typing.SupportsIndex = 0.15) -> PiecewisePolynomial:
    """
    The paper's Table 1.
    """
__version__: str = '0.1.0'
