"""The paper's figures for a run, written as PNG files with matplotlib."""

from __future__ import annotations

from pathlib import Path
from typing import Dict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .result import SimulationResult  # noqa: E402


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def figures(result: SimulationResult, out_dir, name: str, title: str, numbers: Dict[str, int]) -> Dict[str, Path]:
    """Writes the five figures of one scenario; returns their paths by kind."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    t = result.t
    paths: Dict[str, Path] = {}

    fig, ax = plt.subplots(figsize=(7, 3.8))
    ax.plot(t, result.error[:, 0], label=r"$x - x_d$")
    ax.plot(t, result.error[:, 1], label=r"$y - y_d$")
    ax.set(xlabel="t [s]", ylabel="tracking error [m]",
           title=f"{title}: tracking errors (paper Fig. {numbers['tracking_error']})")
    ax.grid(True, alpha=0.3)
    ax.legend()
    paths["tracking_error"] = _save(fig, out / f"{name}_tracking_error.png")

    fig, ax = plt.subplots(figsize=(7, 3.8))
    ax.plot(t, result.e_R, color="C2")
    ax.set(xlabel="t [s]", ylabel=r"$e_R$",
           title=f"{title}: attitude error (paper Fig. {numbers['attitude_error']})")
    ax.grid(True, alpha=0.3)
    paths["attitude_error"] = _save(fig, out / f"{name}_attitude_error.png")

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5.2), sharex=True)
    a1.plot(t, result.v, color="C0")
    a1.set(ylabel="v [m/s]", title=f"{title}: controls (paper Fig. {numbers['controls']})")
    a2.plot(t, result.r, color="C3")
    a2.set(xlabel="t [s]", ylabel="r [rad/s]")
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
    paths["controls"] = _save(fig, out / f"{name}_controls.png")

    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot(result.X_d[:, 0], result.X_d[:, 1], "k--", lw=1.2, label="reference $X_d$")
    ax.plot(result.X[:, 0], result.X[:, 1], color="C0", lw=1.5, label="robot $X$")
    ax.plot(result.X[0, 0], result.X[0, 1], "o", color="C0")
    step = max(1, len(t) // 12)
    ax.quiver(result.X[::step, 0], result.X[::step, 1], np.cos(result.theta[::step]),
              np.sin(result.theta[::step]), color="C1", width=0.004, scale=25, label="heading")
    ax.set(xlabel="x [m]", ylabel="y [m]", title=f"{title}: path (paper Fig. {numbers['path']})")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    paths["path"] = _save(fig, out / f"{name}_path.png")

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5.2), sharex=True)
    for axis, (a, label) in enumerate(((a1, "x"), (a2, "y"))):
        a.plot(t, result.delta[:, axis], "k--", lw=1.2, label=rf"true $\delta_{label}$")
        a.plot(t, result.delta_hat[:, axis], color=f"C{axis}", label=rf"estimate $\hat\delta_{label} = \eta_1 - \beta_1$")
        a.set(ylabel="[m/s]")
        a.grid(True, alpha=0.3)
        a.legend(loc="best", fontsize=8)
    a1.set_title(f"{title}: disturbance and its estimate (paper Fig. {numbers['disturbance']})")
    a2.set_xlabel("t [s]")
    paths["disturbance"] = _save(fig, out / f"{name}_disturbance.png")
    return paths


def trajectory_figure(trajectory, path: Path) -> Path:
    """A generated trajectory: the path coloured by curvature, and the speed and tangential
    acceleration profiles against their limits."""
    s, c = trajectory.samples, trajectory.constraints
    fig, (ax_path, ax_v, ax_a) = plt.subplots(1, 3, figsize=(15, 4.5))
    points = ax_path.scatter(s["x"], s["y"], c=s["curvature"], s=3, cmap="coolwarm")
    fig.colorbar(points, ax=ax_path, label="curvature κ [1/m]")
    ax_path.set(xlabel="x [m]", ylabel="y [m]", title="path", aspect="equal")
    ax_v.plot(s["t"], np.abs(s["speed"]), label="|v|")
    ax_v.axhline(c.max_speed, color="k", ls="--", lw=0.8, label="max_speed")
    if c.max_centripetal_acceleration is not None:
        with np.errstate(divide="ignore"):
            bound = np.sqrt(c.max_centripetal_acceleration / np.abs(s["curvature"]))
        ax_v.plot(s["t"], np.minimum(bound, 2 * c.max_speed), ":", lw=0.8, label="centripetal bound")
    ax_v.set(xlabel="t [s]", ylabel="speed [m/s]", title="speed", ylim=(0, 1.1 * 2 * c.max_speed))
    ax_v.legend(fontsize=8)
    # signed as the speed (negative backwards) in the file: here d|v|/dt over each interval
    backwards = (s["speed"] < 0) | (np.append(s["speed"][1:], 0.0) < 0)
    ax_a.step(s["t"], np.where(backwards, -1, 1) * s["acceleration"], where="post", label="d|v|/dt")
    ax_a.axhline(c.max_acceleration, color="k", ls="--", lw=0.8, label="limits")
    ax_a.axhline(-c.max_deceleration, color="k", ls="--", lw=0.8)
    ax_a.set(xlabel="t [s]", ylabel="tangential acceleration [m/s²]", title="acceleration")
    ax_a.legend(fontsize=8)
    return _save(fig, Path(path))
