"""
A fleet environment for learning
================================

A gymnasium-style environment of N differential-drive robots with the paper's wheel slip, for
fleet simulators and learning: one ``step`` advances every robot by one control period, the
plant in NumPy (the exact step of a held command, as the library's own plant), the tracking
controller of the library for all N in one C++ call (``unicycle.ControllerBank``).

The action is each robot's command (v, r), clipped to the limits; ``expert()`` is the library's
controller as a policy (call it once per period, before ``step``, and give ``step`` what it
returns or something else: its estimator assumes its own command was applied, so a different
command is to it one more disturbance to estimate). The observation of a robot is its tracking
error in its own frame, the heading error to the reference's direction (sin, cos), and the
reference's speed; the reward is minus the squared tracking error.

    python examples/fleet_env.py       # 256 robots on a circle, the expert driving

With gymnasium installed, ``observation_space`` and ``action_space`` are ``gymnasium.spaces.Box``.
"""

from __future__ import annotations

import math
from typing import Any, Dict, Optional, Tuple

import numpy as np
import unicycle as uc

#: The paper's slip, δ = |v| diag(0.1, 0.1) R e2, the plant's default.
PAPER_SLIP = (0.1, 0.1)


def exact_step(X: np.ndarray, theta: np.ndarray, v: np.ndarray, r: np.ndarray, h: float,
               slip: Tuple[float, float]) -> Tuple[np.ndarray, np.ndarray]:
    """Every robot over one period h with (v, r) held: the arc ∫ R(s) ds exactly (its series for
    small turns, as the library's arcIntegral), plus the slip |v| diag(slip) ∫ R(s) e2 ds."""
    phi = r * h
    p2 = phi * phi
    small = np.abs(phi) < 0.01
    medium = ~small & (np.abs(phi) < 0.1)
    big = ~(small | medium)
    along = np.empty_like(phi)
    across = np.empty_like(phi)
    along[small] = h * (1 + p2[small] * (-1 / 6 + p2[small] / 120))
    across[small] = h * phi[small] * (0.5 + p2[small] * (-1 / 24 + p2[small] / 720))
    q = p2[medium]
    along[medium] = h * (1 + q * (-1 / 6 + q * (1 / 120 + q * (-1 / 5040 + q / 362880))))
    across[medium] = h * phi[medium] * (0.5 + q * (-1 / 24 + q * (1 / 720 + q * (-1 / 40320 + q / 3628800))))
    along[big] = np.sin(phi[big]) / r[big]
    across[big] = (1 - np.cos(phi[big])) / r[big]
    c, s = np.cos(theta), np.sin(theta)
    forward = np.stack([c * along - s * across, s * along + c * across], axis=1)
    left = np.stack([-c * across - s * along, -s * across + c * along], axis=1)
    slip_x, slip_y = slip
    X = X + v[:, None] * forward + np.abs(v)[:, None] * np.array([slip_x, slip_y]) * left
    return X, theta + phi


class SlipFleetEnv:
    """N robots tracking one reference, each from its own start, with the paper's slip."""

    metadata: Dict[str, Any] = {"render_modes": []}

    def __init__(self, robots: int, reference=None, *, config: Optional[uc.ControllerConfig] = None,
                 horizon: float = 30.0, slip: Tuple[float, float] = PAPER_SLIP, spread: float = 0.3):
        self.n = int(robots)
        self.reference = reference if reference is not None else uc.circle([0.0, 0.0], 2.0, 0.1)
        self.config = config if config is not None else uc.ControllerConfig(
            limits=uc.CommandLimits(max_speed=0.6, max_yaw_rate=2.0))
        self.period = self.config.period
        self.horizon, self.slip, self.spread = float(horizon), tuple(slip), float(spread)
        self.bank = uc.ControllerBank(self.config, self.n, self.reference)
        limits = self.config.limits
        self.action_high = np.array([limits.max_speed, limits.max_yaw_rate])
        try:
            from gymnasium import spaces
        except ImportError:
            self.observation_space = self.action_space = None
        else:
            self.observation_space = spaces.Box(-np.inf, np.inf, shape=(self.n, 5), dtype=np.float64)
            self.action_space = spaces.Box(-self.action_high, self.action_high, shape=(self.n, 2), dtype=np.float64)
        self.rng = np.random.default_rng()
        self.t, self.k = 0.0, 0
        self.X, self.theta = np.zeros((self.n, 2)), np.zeros(self.n)

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        """Robots spread around the reference's start (``options``: ``positions`` (n, 2),
        ``headings`` (n,) to choose them). Returns (observation, info)."""
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        start = self.reference.evaluate(0.0)
        direction = math.atan2(start.velocity[1], start.velocity[0])
        options = options or {}
        self.X = np.array(options.get("positions", np.asarray(start.position)
                                      + self.rng.uniform(-self.spread, self.spread, (self.n, 2))), float)
        self.theta = np.array(options.get("headings", direction + self.rng.uniform(-1.0, 1.0, self.n)), float)
        self.t, self.k = 0.0, 0
        self.bank.reset(self.X, self.theta)
        return self._observation(), {"t": self.t}

    def expert(self) -> np.ndarray:
        """The library's controller for every robot at this period: (n, 2) commands."""
        out = self.bank.step(self.t, self.X, self.theta)
        return np.stack([out["speed"], out["yaw_rate"]], axis=1)

    def step(self, action: np.ndarray):
        """(observation, reward, terminated, truncated, info), one entry per robot."""
        a = np.clip(np.asarray(action, float).reshape(self.n, 2), -self.action_high, self.action_high)
        self.X, self.theta = exact_step(self.X, self.theta, a[:, 0], a[:, 1], self.period, self.slip)
        self.k += 1
        self.t = self.k * self.period  # from the sample count, as the library's sampled loop
        error = self.X - np.asarray(self.reference.evaluate(self.t).position)
        reward = -np.einsum("ij,ij->i", error, error)
        terminated = np.sqrt(-reward) > 5.0  # lost: 5 m from the reference
        truncated = np.full(self.n, self.t >= self.horizon - 1e-9)
        return self._observation(), reward, terminated, truncated, {"t": self.t}

    def _observation(self) -> np.ndarray:
        ref = self.reference.evaluate(self.t)
        e = self.X - np.asarray(ref.position)
        c, s = np.cos(self.theta), np.sin(self.theta)
        body = np.stack([c * e[:, 0] + s * e[:, 1], -s * e[:, 0] + c * e[:, 1]], axis=1)
        v = np.asarray(ref.velocity)
        psi = math.atan2(v[1], v[0])
        return np.column_stack([body, np.sin(self.theta - psi), np.cos(self.theta - psi),
                                np.full(self.n, np.hypot(*v))])


def main():
    env = SlipFleetEnv(256)
    obs, _ = env.reset(seed=1)
    total = np.zeros(env.n)
    while True:
        obs, reward, terminated, truncated, info = env.step(env.expert())
        total += reward
        if truncated.all() or terminated.any():
            break
    error = np.hypot(obs[:, 0], obs[:, 1])
    print(f"{env.n} robots, {info['t']:.0f} s with the paper's slip: tracking error at the end "
          f"median {1e3 * np.median(error):.2f} mm, largest {1e3 * error.max():.2f} mm; "
          f"mean return {total.mean():.1f}")


if __name__ == "__main__":
    main()
