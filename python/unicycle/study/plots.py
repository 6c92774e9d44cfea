"""The study's figures: path and error overlays per (scenario, disturbance, condition), and
region-of-attraction maps. Written to files with matplotlib's Agg backend."""

from __future__ import annotations

from pathlib import Path
from typing import Dict, List, Sequence, Tuple

import numpy as np

from .run import RoaSweep, trace
from .suite import Case


def plot_case(case: Case, disturbance: str, condition: str, controllers: Sequence[str], out_dir: Path) -> Path:
    """Paths (left) and ‖X − X_d‖ against time (right) of every controller, overlaid."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.6), gridspec_kw={"width_ratios": [1, 1.4]})
    reference_drawn = False
    for name in controllers:
        r = trace(case, disturbance, condition, name)
        if not reference_drawn:
            a1.plot(r.X_d[:, 0], r.X_d[:, 1], "k--", lw=1.2, label="reference")
            reference_drawn = True
        style = "--" if name == "geometric_forward" else "-"  # it often overlays the paper's law
        a1.plot(r.X[:, 0], r.X[:, 1], style, lw=1, label=name)
        a2.semilogy(r.t, np.maximum(np.linalg.norm(r.error, axis=1), 1e-7), style, lw=1, label=name)
    a1.plot(*case.initial_position, "ko", ms=4)
    a1.set_aspect("equal", adjustable="datalim")
    a1.set_xlabel("x [m]")
    a1.set_ylabel("y [m]")
    a1.grid(alpha=0.3)
    a2.axvline(case.settle_after, color="0.6", lw=0.8, ls=":")
    a2.set_xlabel("t [s]")
    a2.set_ylabel("‖X − X_d‖ [m]")
    a2.grid(alpha=0.3, which="both")
    a2.legend(fontsize=8, loc="upper right")
    fig.suptitle(f"{case.title} — disturbance {disturbance}, condition {condition}")
    fig.tight_layout()
    path = out_dir / f"{case.name}_{disturbance}_{condition}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_roa(groups: Dict[Tuple[str, str, str], List[RoaSweep]], fig_dir: Path) -> Dict[str, Path]:
    """One map of settling time over the initial offsets per (scenario, condition, axis), a panel
    per controller; red where a start does not converge."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig_dir.mkdir(parents=True, exist_ok=True)
    paths: Dict[str, Path] = {}
    for (scen, cond, axis), group in groups.items():
        cols = min(3, len(group))
        rows = (len(group) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.9 * rows), squeeze=False,
                                 constrained_layout=True)
        top = max(float(np.max(s.settling_time)) for s in group) or 1.0
        image = None
        for ax, s in zip(axes.flat, group):
            shown = np.where(s.converged, s.settling_time, np.nan)
            image = ax.pcolormesh(np.degrees(s.heading_offsets), s.position_offsets, shown, vmin=0,
                                  vmax=top, cmap="viridis", shading="nearest")
            if not s.converged.all():
                ax.contourf(np.degrees(s.heading_offsets), s.position_offsets, (~s.converged).astype(float),
                            levels=[0.5, 1.5], colors="red", alpha=0.6)
            ax.set_title(f"{s.controller}\n{100 * s.share:.0f}% converge, "
                         f"median settling {s.settling_percentile(50):.1f} s", fontsize=9)
            ax.set_xlabel("initial heading offset [°]")
            ax.set_ylabel(f"initial {axis} offset [m]")
        for ax in list(axes.flat)[len(group):]:
            ax.set_visible(False)
        fig.colorbar(image, ax=axes.ravel().tolist(), label="settling time [s]")
        fig.suptitle(f"Region of attraction: {scen}, condition {cond}\n"
                     f"(colour: settling time; red: no convergence)", fontsize=10)
        path = fig_dir / (f"roa_{scen}_{cond}.png" if axis == "lateral" else f"roa_{scen}_{cond}_{axis}.png")
        fig.savefig(path, dpi=100)
        plt.close(fig)
        paths[f"roa figure {scen}/{cond}/{axis}"] = path
    return paths
