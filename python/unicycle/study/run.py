"""Running the study: one C++ run per (scenario, disturbance, condition, controller) with the
metrics of ``batch_simulate``, the time series of one run, and the region-of-attraction sweeps
over initial heading and position offsets."""

from __future__ import annotations

import concurrent.futures
import dataclasses
import math
import os
from typing import Callable, Dict, Iterable, List, Optional, Sequence

import numpy as np

from .. import _core
from .. import sweeps as _sweeps
from ..result import SimulationResult, simulate
from .suite import CONDITIONS, CONTROLLERS, DISTURBANCES, METRICS, SETTLE_BAND, Case, run_config


@dataclasses.dataclass
class Run:
    scenario: str
    disturbance: str
    condition: str
    controller: str
    metrics: Dict[str, float]

def _disturbances(case: Case, names: Sequence[str]) -> Dict[str, object]:
    if case.disturbances is not None:
        return case.disturbances
    return {n: DISTURBANCES[n]() for n in names}

def _select(name: str, given: Optional[Sequence[str]], known: Iterable[str]) -> List[str]:
    known = list(known)
    if not given:
        return known
    for g in given:
        if g not in known:
            raise _core.InvalidArgument(f"{name}: unknown '{g}'; choose from {', '.join(known)}")
    return list(dict.fromkeys(given))

def run_suite(cases: Sequence[Case], disturbances: Optional[Sequence[str]] = None,
              conditions: Optional[Sequence[str]] = None, controllers: Optional[Sequence[str]] = None,
              threads: int = 0, progress: Optional[Callable[[int], None]] = None, bandwidth=None) -> List[Run]:
    """Every (scenario, disturbance, condition, controller) of the selection, one C++ run each,
    the runs spread over `threads` threads (0: every core); progress(1), when given, after each.
    `bandwidth` (``ControllerConfig.with_bandwidth``'s arguments, e.g. ``EQUAL_BANDWIDTH``)
    puts every law at that bandwidth instead of its own gains."""
    dnames = _select("disturbances", disturbances, DISTURBANCES)
    cnames = _select("conditions", conditions, CONDITIONS)
    lnames = _select("controllers", controllers, CONTROLLERS)
    jobs = []
    for case in cases:
        reference = case.reference()
        for dname, dist in _disturbances(case, dnames).items():
            for cond in cnames:
                for lname in lnames:
                    jobs.append((case, reference, dname, dist, cond, lname))

    def one(job) -> Run:
        case, reference, dname, dist, cond, lname = job
        config = run_config(case, dist, cond, CONTROLLERS[lname], bandwidth=bandwidth)
        out = _core.batch_simulate(config, reference, seeds=[1], settle_after=case.settle_after,
                                   settle_band=SETTLE_BAND, threads=1)
        if progress is not None:
            progress(1)
        return Run(case.name, dname, cond, lname, {k: float(out[k][0]) for k, _, _ in METRICS})

    workers = threads if threads > 0 else (os.cpu_count() or 1)
    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:  # the C++ runs drop the GIL
        return list(pool.map(one, jobs))

def trace(case: Case, disturbance_name: str, condition: str, controller: str) -> SimulationResult:
    """The whole time series of one run of the study (for plots and for checking its metrics)."""
    dist = _disturbances(case, [disturbance_name])[disturbance_name]
    return simulate(run_config(case, dist, condition, CONTROLLERS[controller]), case.reference())

@dataclasses.dataclass
class RoaSweep:
    scenario: str
    condition: str
    controller: str
    heading_offsets: np.ndarray   #: [rad], columns of the maps
    position_offsets: np.ndarray  #: [m], rows of the maps, along `axis`
    final_error: np.ndarray       #: [m], position offset × heading
    settling_time: np.ndarray     #: [s], the last time the error left nominal_error + band
    nominal_error: float          #: the final error from a start on the reference
    duration: float
    #: "lateral": offsets to the left of the reference's direction; "longitudinal": ahead of it
    axis: str = "lateral"

    @property
    def converged(self) -> np.ndarray:
        """final_error ≤ nominal_error + ROA_BAND, per start."""
        return self.final_error <= self.nominal_error + ROA_BAND

    @property
    def share(self) -> float:
        return float(self.converged.mean())

    def settling_percentile(self, q: float) -> float:
        """The q-th percentile of the settling time over the converged starts (inf if none)."""
        t = self.settling_time[self.converged]
        return float(np.percentile(t, q)) if t.size else math.inf

#: The directions of the position offsets of a sweep.
ROA_AXES = ("lateral", "longitudinal")

#: Converged: the final error is within this of the law's own final error from a perfect start
#: (for the offset-point law, whose axle centre stays about b off the path, that error is b) [m].
ROA_BAND = SETTLE_BAND

def region_of_attraction(case: Case, condition: str, controllers: Optional[Sequence[str]] = None,
                         heading_offsets_deg: Optional[np.ndarray] = None,
                         position_offsets: Optional[np.ndarray] = None, threads: int = 0,
                         axis: str = "lateral", client=None) -> List[RoaSweep]:
    """Starts offset from the reference's initial posture by a heading and a distance along
    `axis` (sideways or along the track), without disturbance, one batch of runs per
    controller. Each law is first run from the reference's own posture; a start converges if it
    ends within ROA_BAND of that run's final error, and its settling time is the last time it
    was further. With ``client`` (a ``dask.distributed.Client``) the starts run on the cluster
    (``unicycle.sweeps.batch_simulate``), with the same results."""
    lnames = _select("controllers", controllers, CONTROLLERS)
    headings = np.radians(np.linspace(-179.0, 179.0, 37) if heading_offsets_deg is None
                          else np.asarray(heading_offsets_deg, float))
    if axis not in ROA_AXES:
        raise _core.InvalidArgument(f"axis: unknown '{axis}'; choose from {', '.join(ROA_AXES)}")
    offsets = np.linspace(-2.0, 2.0, 21) if position_offsets is None else np.asarray(position_offsets, float)
    reference = case.reference()
    s0 = reference.evaluate(0.0)
    v0 = np.asarray(s0.velocity)
    psi0 = math.atan2(v0[1], v0[0]) if np.linalg.norm(v0) > 1e-9 else case.initial_heading
    direction = (np.array([-math.sin(psi0), math.cos(psi0)]) if axis == "lateral"
                 else np.array([math.cos(psi0), math.sin(psi0)]))
    L, H = np.meshgrid(offsets, headings, indexing="ij")
    positions = np.asarray(s0.position)[None, :] + L.reshape(-1, 1) * direction[None, :]
    heads = psi0 + H.reshape(-1)
    sweeps = []
    for lname in lnames:
        config = run_config(case, _core.Disturbance.none(), condition, CONTROLLERS[lname])
        nominal = float(_core.batch_simulate(config, reference, initial_positions=[np.asarray(s0.position)],
                                             initial_headings=[psi0], settle_after=case.settle_after,
                                             threads=1)["final_position_error"][0])
        spread = {"client": client} if client is not None else {"threads": threads}
        out = _sweeps.batch_simulate(config, reference, initial_positions=positions, initial_headings=heads,
                                     settle_after=case.settle_after, settle_band=nominal + ROA_BAND, **spread)
        final = np.asarray(out["final_position_error"]).reshape(L.shape)
        settle = np.asarray(out["settling_time"]).reshape(L.shape)
        sweeps.append(RoaSweep(case.name, condition, lname, headings, offsets, final, settle, nominal,
                               case.duration, axis))
    return sweeps
