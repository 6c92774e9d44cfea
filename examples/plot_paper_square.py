"""
The paper's square
==================

The first simulation of the paper's Section 4: the square of side 4.5 m at 0.15 m/s, traced with the
paper's gains (K_P = 0.7 I, k_r = 2.5, Γ1 = 0.5 I, Γ2 = 0.0625 I) under its slip
δ = ‖v‖ diag(0.1, 0.1) R e2, from X(0) = 0 and θ(0) = 60°. ``unicycle reproduce square`` runs
the same and writes the paper's five figures; here are the path, the tracking error and the
estimate of the slip.
"""

import matplotlib.pyplot as plt
import numpy as np
import unicycle as uc

config = uc.SimulationConfig.paper(120.0)  # the paper's gains, slip and initial pose
run = uc.simulate(config, uc.square(0.15))
error = np.linalg.norm(run.error, axis=1)

# %%
# The path
# --------
# The robot starts at the origin heading 60° off and joins the square within its first side.
# At each corner the reference's velocity turns by 90° at once, the law's unstable
# equilibrium (the guide's *The geometric law and the estimator*): the robot reverses, then
# rejoins.

fig, ax = plt.subplots(figsize=(5, 5))
ax.plot(run.X_d[:, 0], run.X_d[:, 1], "k--", lw=1, label="reference")
ax.plot(run.X[:, 0], run.X[:, 1], lw=1.2, label="robot")
ax.set_aspect("equal")
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
ax.legend()

# %%
# The tracking error and the estimate
# -----------------------------------
# Along each side the error converges and the estimate δ̂ of eq. (5)-(7) meets the slip: the
# slip turns with the robot only at the corners.

fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
a1.semilogy(run.t, np.maximum(error, 1e-9))
a1.set_ylim(1e-4, 1)
a1.set_ylabel("‖X − X_d‖ [m]")
a2.plot(run.t, run.delta[:, 0], "k--", lw=1, label="δ₁")
a2.plot(run.t, run.delta_hat[:, 0], lw=1, label="δ̂₁")
a2.plot(run.t, run.delta[:, 1], "0.5", ls="--", lw=1, label="δ₂")
a2.plot(run.t, run.delta_hat[:, 1], lw=1, label="δ̂₂")
a2.set_xlabel("t [s]")
a2.set_ylabel("slip [m/s]")
a2.legend(ncol=4, fontsize=8)

# The claim of the figure: on the last 10 s of each side the robot is within a centimetre.
settled = np.zeros_like(run.t, dtype=bool)
for side in range(4):
    settled |= (run.t >= 30 * side + 20) & (run.t <= 30 * side + 30)
print(f"largest error on the settled part of each side: {1e3 * error[settled].max():.2f} mm")
assert error[settled].max() < 0.01
