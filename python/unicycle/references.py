"""Every reference trajectory builder of the library, one name each.

The compiled ones (``square``, ``parabola``, ``line``, ``circle``, ``from_samples``,
``rest_to_rest``) are the C++ library's; ``figure_eight``, ``back_and_forth``, ``stop_and_go`` and
``square_path`` are built here from them. Each returns a ``PiecewisePolynomial`` or a ``Circle``, which every
controller, simulation, ``batch_simulate`` and the scenario files take.
"""

from __future__ import annotations

import math

import numpy as np

from . import _core
from ._core import (
    AfterEnd,
    Circle,
    PiecewisePolynomial,
    ReferenceState,
    Side,
    circle,
    from_samples,
    line,
    parabola,
    rest_to_rest,
    square,
)

__all__ = ["AfterEnd", "Circle", "PiecewisePolynomial", "ReferenceState", "Side", "back_and_forth", "circle",
           "figure_eight", "from_samples", "line", "parabola", "rest_to_rest", "square", "square_path", "stop_and_go"]


def _from_function(position, velocity, acceleration, duration: float, spacing: float = 0.25):
    """Quintic Hermite interpolation of an analytic curve, sampled with its exact derivatives."""
    t = np.arange(0.0, duration + spacing / 2, spacing)
    return _core.from_samples(t, position(t), velocity(t), acceleration(t))

def figure_eight(half_width: float = 1.5, lap: float = 40.0, laps: int = 2):
    """A lemniscate of Gerono: x = a sin ωt, y = (a/2) sin 2ωt, one lap every `lap` seconds."""
    a, w = half_width, 2 * math.pi / lap
    return _from_function(
        lambda t: np.column_stack([a * np.sin(w * t), a / 2 * np.sin(2 * w * t)]),
        lambda t: np.column_stack([a * w * np.cos(w * t), a * w * np.cos(2 * w * t)]),
        lambda t: np.column_stack([-a * w * w * np.sin(w * t), -2 * a * w * w * np.sin(2 * w * t)]),
        laps * lap)

def back_and_forth(amplitude: float = 1.0, period: float = 20.0, duration: float = 60.0):
    """x = A sin(2πt/T), y = 0: the reference velocity reverses every T/2 seconds."""
    w = 2 * math.pi / period
    zero = lambda t: np.zeros_like(t)  # noqa: E731
    return _from_function(
        lambda t: np.column_stack([amplitude * np.sin(w * t), zero(t)]),
        lambda t: np.column_stack([amplitude * w * np.cos(w * t), zero(t)]),
        lambda t: np.column_stack([-amplitude * w * w * np.sin(w * t), zero(t)]),
        duration)

def stop_and_go():
    """A 2 m × 1.5 m loop of rest-to-rest moves of 10 s, pausing 4 s at every corner, each pause
    facing the move after it (as a planner's route turns in place at a stop)."""
    corners = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.5], [0.0, 1.5], [0.0, 0.0]]
    return _core.rest_to_rest(corners, [10.0] * 4, 4.0, face_next=True)

def square_path(side: float = 4.5, corner_deviation: float = 0.05, max_speed: float = 0.15,
                max_acceleration: float = 0.1, max_centripetal_acceleration: float = 0.05):
    """The paper's square (4.5 m sides from the origin, anticlockwise) as a path: its corners
    turned within `corner_deviation` of them (``round_corners``) and timed under the limits
    (``Trajectory``), from rest to rest. A feasible reference where the paper's square turns its
    velocity by 90° at once."""
    corners = side * np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]])
    poses = _core.round_corners(corners, corner_deviation)["poses"]
    limits = _core.TrajectoryConstraints(max_speed=max_speed, max_acceleration=max_acceleration,
                                         max_deceleration=max_acceleration,
                                         max_centripetal_acceleration=max_centripetal_acceleration)
    return _core.Trajectory(poses, limits).reference()
