"""
Slip and a drive's errors on a circle
=====================================

The default ``Controller`` at 100 Hz on a circle of radius 1.5 m at 0.3 m/s, on a robot with
the paper's slip and a right wheel 3 % larger than the controller's model. It is run three
times, with three ``EstimatorModel`` settings: nothing estimated, the paper's drift estimate
alone, and the default's extended estimates (drift, body slip, yaw-rate bias and scale). The
guide's *Slip and the drive's errors* says which estimate takes which error.
"""

import matplotlib.pyplot as plt
import numpy as np
import unicycle as uc

drive = uc.ActuatorErrors(track_width=0.3, right_radius_scale=1.03)
disturbance = uc.Disturbance.paper().with_actuators(drive)
reference = uc.circle([0.0, 0.0], 1.5, 0.2)
models = {"off": uc.EstimatorModel.off(), "paper": uc.EstimatorModel.paper(),
          "extended (the default)": uc.EstimatorModel.extended()}

runs = {}
for name, model in models.items():
    config = uc.ControllerConfig(estimator_model=model)
    runs[name] = uc.simulate(uc.SampledSimulationConfig(config, disturbance, [1.5, 0.0], np.pi / 2,
                                                         duration=60.0), reference)

# %%
# The tracking error
# ------------------
# Without an estimate the slip and the wheel leave a constant offset; the paper's drift estimate
# chases a disturbance that turns with the robot and keeps a lag; the extended estimates hold it.

fig, ax = plt.subplots(figsize=(7, 4))
for name, run in runs.items():
    ax.semilogy(run.t, np.maximum(np.linalg.norm(run.error, axis=1), 1e-9), lw=1, label=name)
ax.set_xlabel("t [s]")
ax.set_ylabel("‖X − X_d‖ [m]")
ax.grid(alpha=0.3, which="both")
ax.legend()

settled = {name: 1e3 * np.sqrt(np.mean(np.sum(run.error[run.t >= 30] ** 2, axis=1)))
           for name, run in runs.items()}
for name, rms in settled.items():
    print(f"{name:24s} settled RMS error {rms:.3g} mm")
assert settled["extended (the default)"] < settled["paper"] / 10 and settled["paper"] < settled["off"]
