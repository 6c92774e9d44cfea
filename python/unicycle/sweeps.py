"""Many runs in one call, on this machine or on a Dask cluster.

``batch_simulate`` is the C++ batch (``_core.batch_simulate``: threads, no Python in the loop)
and, given a ``dask.distributed.Client``, the same runs cut into chunks, each chunk one C++
batch on a worker, the results put back in run order: identical to the local call, number for
number, since every run depends on its own configuration alone. ``gain_sweep`` runs a grid of
gains through it.

Worth it when the runs take longer than shipping them: a worker core does about as many runs per
second as a local one (docs/performance.md measures both), so a cluster of k cores cuts a sweep
of minutes on one machine by about k, and a sweep of a second not at all.
"""

from __future__ import annotations

import itertools
import math
from typing import Any, Callable, Dict, Optional, Sequence

import numpy as np

from . import _core

#: The arguments of batch_simulate with one row per run; the others are shared by every run.
PER_RUN = ("initial_positions", "initial_headings", "kp", "kr", "gamma1", "gamma2", "disturbances", "seeds")

#: Entries of the result shared by all runs rather than one per run.
_SHARED = ("t",)


def _runs(arrays: Dict[str, Any]) -> int:
    """The number of runs: the common length of the per-run arrays (the C++ batch's rule)."""
    n = None
    for name in PER_RUN:
        if arrays.get(name) is None:
            continue
        a = np.asarray(arrays[name])
        if a.ndim == 0:
            raise _core.InvalidArgument(f"{name} must be an array with one entry per run")
        if n is not None and a.shape[0] != n:
            raise _core.InvalidArgument(f"{name} must have {n} rows (one per run), got {a.shape[0]}")
        n = a.shape[0]
    if n is None:
        raise _core.InvalidArgument(f"{', '.join(PER_RUN[:-1])} or seeds: give at least one array")
    return n


def _chunk_runs(n: int, client, chunk_runs: Optional[int]) -> int:
    if chunk_runs is not None:
        if isinstance(chunk_runs, bool) or not isinstance(chunk_runs, (int, np.integer)) or chunk_runs < 1:
            raise _core.InvalidArgument(f"chunk_runs must be a whole number >= 1, got {chunk_runs!r}")
        return int(chunk_runs)
    # Four chunks per worker thread: the cluster stays busy while the last chunks finish.
    threads = max(1, sum(client.nthreads().values()))
    return max(1, math.ceil(n / (4 * threads)))


def _concatenate(parts: Sequence[Dict[str, np.ndarray]]) -> Dict[str, np.ndarray]:
    out = {}
    for key in parts[0]:
        if key in _SHARED:
            out[key] = np.asarray(parts[0][key])
        else:
            out[key] = np.concatenate([np.asarray(p[key]) for p in parts], axis=0)
    return out


def batch_simulate(base, reference, *per_run, client=None, chunk_runs: Optional[int] = None,
                   progress: Optional[Callable[[int, int], Any]] = None, **kwargs) -> Dict[str, np.ndarray]:
    """``_core.batch_simulate(base, reference, ...)`` (see its documentation for the per-run
    arrays and the result), or with ``client`` (a ``dask.distributed.Client``) the same runs on
    the cluster in chunks of ``chunk_runs`` runs (default: four chunks per worker thread). Each
    chunk runs single-threaded on the worker thread Dask gives it (``threads`` is for the local
    call); ``progress(done, total)`` then counts runs as their chunks come back.

    The per-run arrays may be given positionally after ``reference``, in the order of
    ``PER_RUN`` (``initial_positions, initial_headings, kp, ...``), as the compiled call takes them."""
    if len(per_run) > len(PER_RUN):
        raise TypeError(f"batch_simulate takes at most {2 + len(PER_RUN)} positional arguments "
                        f"(base, reference, {', '.join(PER_RUN)}), got {2 + len(per_run)}")
    for name, value in zip(PER_RUN, per_run):
        if name in kwargs:
            raise TypeError(f"batch_simulate got multiple values for argument '{name}'")
        kwargs[name] = value
    if client is None:
        return _core.batch_simulate(base, reference, progress=progress, **kwargs)
    if kwargs.get("threads", 0) not in (0, 1):
        raise _core.InvalidArgument("threads: a batch on a cluster runs one thread per chunk; leave threads out")
    kwargs.pop("threads", None)
    n = _runs(kwargs)
    size = _chunk_runs(n, client, chunk_runs)
    from distributed import as_completed

    futures = {}
    # hash=False: a new key per call (a key of an earlier call may be being released just now)
    base_f, reference_f = client.scatter([base, reference], broadcast=True, hash=False)
    for start in range(0, n, size):
        part = {k: (np.asarray(v)[start:start + size] if k in PER_RUN and v is not None else v)
                for k, v in kwargs.items()}
        future = client.submit(_core.batch_simulate, base_f, reference_f, threads=1, pure=False, **part)
        futures[future] = start
    results, done = {}, 0
    try:
        for future in as_completed(futures):
            start = futures[future]
            results[start] = future.result()
            done += min(size, n - start)
            if progress is not None:
                progress(done, n)
    except BaseException:
        client.cancel(list(futures))
        raise
    return _concatenate([results[s] for s in sorted(results)])


def gain_sweep(base, reference, *, kp: Sequence[float] = (), kr: Sequence[float] = (),
               gamma1: Sequence[float] = (), gamma2: Sequence[float] = (), client=None,
               **kwargs) -> Dict[str, np.ndarray]:
    """Every combination of the isotropic gains given (an empty sequence keeps ``base``'s),
    run by ``batch_simulate`` (locally, or on ``client``). Returns the metrics shaped as the
    grid, axes in the order kp, kr, gamma1, gamma2 of the gains given, and each gain's grid
    under its own name."""
    axes = {name: np.asarray(values, float) for name, values in
            (("kp", kp), ("kr", kr), ("gamma1", gamma1), ("gamma2", gamma2)) if len(values)}
    if not axes:
        raise _core.InvalidArgument("kp, kr, gamma1 or gamma2: give at least one sequence of gains")
    for name, values in axes.items():
        if values.ndim != 1:
            raise _core.InvalidArgument(f"{name} must be a sequence of numbers, got shape {values.shape}")
    shape = tuple(len(v) for v in axes.values())
    grid = np.array(list(itertools.product(*axes.values())), float).reshape(-1, len(axes))
    columns = {name: grid[:, i] for i, name in enumerate(axes)}
    out = batch_simulate(base, reference, client=client, **columns, **kwargs)
    result = {key: (np.asarray(v) if key in _SHARED else np.asarray(v).reshape(shape + np.asarray(v).shape[1:]))
              for key, v in out.items()}
    result.update({name: columns[name].reshape(shape) for name in axes})
    return result
