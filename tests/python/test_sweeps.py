"""Sweeps past one machine: batch_simulate and the region-of-attraction and gain sweeps on a
Dask cluster (a LocalCluster of two worker processes here) give the local results exactly."""

import numpy as np
import pytest
import unicycle as uc

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=40) as cluster, distributed.Client(cluster) as c:
        yield c


def base(duration=6.0):
    return uc.SampledSimulationConfig(disturbance=uc.Disturbance.paper(), duration=duration, position_noise=1e-3,
                                      initial_heading=1.0)


def test_batch_on_the_cluster_equals_the_local_batch_run_for_run(client):
    rng = np.random.default_rng(3)
    n = 37  # not a multiple of the chunk size: a short last chunk
    args = dict(initial_positions=rng.uniform(-0.3, 0.3, (n, 2)), initial_headings=rng.uniform(-3, 3, n),
                kp=rng.uniform(0.3, 1.5, n), seeds=np.arange(n), settle_after=2.0, record_every=50)
    local = uc.batch_simulate(base(), uc.square(), threads=2, **args)
    seen = []
    remote = uc.batch_simulate(base(), uc.square(), client=client, chunk_runs=5,
                               progress=lambda done, total: seen.append((done, total)), **args)
    assert set(remote) == set(local)
    for key in local:
        np.testing.assert_array_equal(remote[key], local[key], err_msg=key)
    assert remote["X"].shape == (n, local["t"].shape[0], 2)
    assert len(seen) == 8 and seen[-1] == (n, n) and all(a[0] < b[0] for a, b in zip(seen, seen[1:]))
    # the runs differ from each other: the comparison above is not of one repeated run
    assert np.unique(local["rms_position_error"]).size == n


def test_the_default_chunks_and_a_single_run(client):
    one = dict(initial_headings=[0.5])
    ref = uc.circle([0, 0], 1.0, 0.2)
    np.testing.assert_array_equal(uc.batch_simulate(base(), ref, client=client, **one)["rms_position_error"],
                                  uc.batch_simulate(base(), ref, **one)["rms_position_error"])


def test_region_of_attraction_on_the_cluster_equals_the_local_sweep(client):
    case = uc.study.SUITE["circle"] if "circle" in uc.study.SUITE else next(iter(uc.study.SUITE.values()))
    kw = dict(controllers=["geometric", "kanayama"], heading_offsets_deg=[-150.0, -60.0, 0.0, 90.0],
              position_offsets=[-0.5, 0.0, 0.8])
    local = uc.study.region_of_attraction(case, "ideal", threads=1, **kw)
    remote = uc.study.region_of_attraction(case, "ideal", client=client, **kw)
    assert [s.controller for s in remote] == ["geometric", "kanayama"]
    for a, b in zip(local, remote):
        assert a.controller == b.controller
        np.testing.assert_array_equal(a.final_error, b.final_error)
        np.testing.assert_array_equal(a.settling_time, b.settling_time)


def test_gain_sweep_is_the_grid_of_single_runs_locally_and_on_the_cluster(client):
    kp, kr = [0.4, 0.7, 1.2], [1.0, 2.5]
    local = uc.gain_sweep(base(4.0), uc.square(), kp=kp, kr=kr)
    remote = uc.gain_sweep(base(4.0), uc.square(), kp=kp, kr=kr, client=client)
    assert local["rms_position_error"].shape == (3, 2)
    for key in local:
        np.testing.assert_array_equal(remote[key], local[key], err_msg=key)
    # one cell, run alone with those gains
    alone = uc.batch_simulate(base(4.0), uc.square(), kp=[1.2], kr=[1.0])
    assert local["rms_position_error"][2, 0] == alone["rms_position_error"][0]
    assert local["kp"][2, 0] == 1.2 and local["kr"][2, 0] == 1.0
    # a larger kp tracks the square more tightly (the paper's error dynamics are Ẋ̃ = −K_P X̃)
    assert local["rms_position_error"][2, 1] < local["rms_position_error"][0, 1]


@pytest.mark.parametrize("call,needle", [
    (lambda c: uc.batch_simulate(base(), uc.square(), client=c, kp=[1.0, 2.0], kr=[1.0]), "kr must have 2 rows"),
    (lambda c: uc.batch_simulate(base(), uc.square(), client=c), "give at least one array"),
    (lambda c: uc.batch_simulate(base(), uc.square(), client=c, kp=[1.0], chunk_runs=0), "chunk_runs must be"),
    (lambda c: uc.batch_simulate(base(), uc.square(), client=c, kp=[1.0], threads=4), "threads"),
    (lambda c: uc.gain_sweep(base(), uc.square(), client=c), "give at least one sequence"),
])
def test_bad_arguments_are_refused_before_anything_is_sent(client, call, needle):
    with pytest.raises(uc.InvalidArgument, match=needle):
        call(client)


def test_an_error_on_a_worker_comes_back_as_itself(client):
    with pytest.raises(ValueError, match="kp"):
        uc.batch_simulate(base(), uc.square(), client=client, kp=[1.0, -1.0])


def test_the_per_run_arrays_may_be_given_positionally(client):
    """batch_simulate(base, reference, positions, headings) as the compiled call takes it, locally
    and on the cluster, gives what the keyword form gives; a name given twice is a TypeError."""
    positions, headings = [[0.1, -0.2], [0.0, 0.3], [-0.2, 0.0]], [0.5, -1.0, 2.0]
    keywords = uc.batch_simulate(base(3.0), uc.square(), initial_positions=positions, initial_headings=headings)
    for kw in ({}, {"client": client}):
        positional = uc.batch_simulate(base(3.0), uc.square(), positions, headings, **kw)
        np.testing.assert_array_equal(positional["rms_position_error"], keywords["rms_position_error"])
    assert np.unique(keywords["rms_position_error"]).size == 3
    with pytest.raises(TypeError, match="multiple values for argument 'initial_positions'"):
        uc.batch_simulate(base(3.0), uc.square(), positions, initial_positions=positions)
    with pytest.raises(TypeError, match="at most 10 positional arguments"):
        uc.batch_simulate(base(3.0), uc.square(), *([None] * 9))
