"""Scale-out: sharding over local devices and jax.distributed over processes give the
same trials as one device in one process (pure_jax.shard)."""
import os
import socket
import subprocess
import sys

import numpy as np
import pytest

import shared_runs

SCRIPT = os.path.join(os.path.dirname(__file__), "scripts", "multiprocess_scale.py")
TOY_SCRIPT = os.path.join(os.path.dirname(__file__), "scripts", "shard_jit_two_devices.py")
TWO_DEVICES = {"XLA_FLAGS": "--xla_force_host_platform_device_count=2"}


def _run(args, env_extra=None, script=SCRIPT):
    env = {k: v for k, v in os.environ.items() if k != "XLA_FLAGS"}
    env.update(env_extra or {})
    return subprocess.Popen([sys.executable, script, *args], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)


def _wait(p, timeout=900):
    """The process's stdout, once it has exited with status 0."""
    out, err = p.communicate(timeout=timeout)
    assert p.returncode == 0, err[-3000:]
    return out


def _report(p):
    """The JSON line a toy-script process printed last, once it has exited with status 0."""
    import json
    return json.loads(_wait(p, timeout=300).strip().splitlines()[-1])


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Two jax.distributed processes on loopback of two devices each (a run of the script is
    mostly tracing and compiling: one run covers the device split and the process split, the
    trials and the tuner), beside this process's one-device figures of the same inputs
    (tests/shared_runs.py: the 12 trials other tests run too, and the tiny tuning job's)."""
    tmp = tmp_path_factory.mktemp("scale")
    addr = f"127.0.0.1:{_free_port()}"
    paths = [str(tmp / f"p{i}.npz") for i in range(2)]
    procs = [_run([paths[i], addr, "2", str(i)], TWO_DEVICES) for i in range(2)]
    try:   # while they trace and compile (this process's programs are compiled already, or soon)
        one = {f"trial_{k}": v for k, v in shared_runs.two_course_results().items()}
        one.update(shared_runs.tuner_figures(shared_runs.tiny_problem()))
    finally:
        for p in procs:
            _wait(p)
    multi = [dict(np.load(path)) for path in paths]
    for m in multi:
        assert int(m["processes"]) == 2 and int(m["devices"]) == 2
    return one, multi


def _assert_same(a, b):
    """Every figure of every trial, counts and continuous ones alike, bit for bit."""
    assert set(a) == set(b)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


@pytest.mark.slow
def test_trials_over_two_processes_of_two_devices_are_one_devices_bit_for_bit(runs):
    """12 trials, 6 a process and 1 + 1 a call between the devices: every TrialResult field of
    every trial, gathered in trial order by each process, equals what one device in one process
    gives them in one batch."""
    one, multi = runs
    trial_fields = lambda r: {k: v for k, v in r.items() if k.startswith("trial_")}
    assert len(one["trial_Ci"]) == 12
    for m in multi:
        _assert_same(trial_fields(one), trial_fields(m))


@pytest.mark.slow
def test_the_tuners_objective_and_gradient_over_two_processes_of_two_devices_agree_with_one(runs):
    """The tuner's 3 trials split 2 + 1 between the processes, the 2 again 1 + 1 between the
    first one's devices; every trial's terms and forward-mode gradient rows are gathered and
    added up in trial order, so the CMA-ES fitnesses and the smooth and exact objectives are
    one device's, bit for bit, and the gradient within float32 rounding. (Before
    shard.over_devices ran a lone trial as two copies, the gradient differed by 1.8e-6
    relative here: a trial alone rounds otherwise. Bit for bit on an AMD EPYC (AVX2); on an
    Intel Xeon with AVX-512 4 of the 5 entries differed by up to 9.3e-8 relative:
    presumably a batch of 3 and one of 2 round a forward-mode tangent differently there.)"""
    one, multi = runs
    for m in multi:
        for k in ("fit", "ci", "value", "exact", "ci_g"):
            np.testing.assert_array_equal(m[k], one[k], err_msg=k)
        np.testing.assert_allclose(m["grad"], one["grad"], rtol=1e-6, atol=0, err_msg="grad")


@pytest.mark.slow
def test_shard_jit_is_jax_jit_on_each_device_and_inside_another_jit():
    """On a toy program (a static scale, an array, a Python number, compile options given as a
    function): each call's result is ``jax.jit``'s, on the device its argument is committed to,
    and inside another jit the function traces as ``jax.jit``'s does."""
    r = _report(_run([], TWO_DEVICES, TOY_SCRIPT))
    assert r["devices"] == [[0], [1], [0]] and r["equal"] == [True, True, True]
    assert r["nested_equal"]


@pytest.mark.slow
def test_shard_jit_and_gather_in_two_processes():
    """The toy program in two jax.distributed processes of two devices each: every result is
    ``jax.jit``'s, and :func:`shard.gather` gives both processes both rows, in process order
    (the toy's sums 18, 66, 114 plus the process index)."""
    addr = f"127.0.0.1:{_free_port()}"
    reports = [_report(p) for p in [_run([addr, "2", str(i)], TWO_DEVICES, TOY_SCRIPT) for i in range(2)]]
    for r in reports:
        assert r["equal"] == [True, True, True] and r["nested_equal"]
        assert r["gathered"] == [[18.5, 66.5, 114.5], [19.5, 67.5, 115.5]]


@pytest.mark.slow
def test_a_trials_figures_do_not_depend_on_the_trials_beside_it():
    """What makes the device split exact: the first 2 of 840 trials alone give every figure
    the 840 give them. XLA:CPU hands a reduction of 4096 elements or more to YNNPACK, which
    adds in an order that depends on the batch (840 trials x 6 route segments, x 5 speed
    limits, x 72 boxes are all past 4096, 2 trials are not): such sums are reductions.sum.
    (Before, the route length differed in every trial, and a few trials' intrusiveness,
    oscillation and peak speed.) A trial alone gets the same figures too. (Two trials, not
    more: a lone trial runs as two copies of it, so both small runs are one compiled program.)

    Not every batch: over 6 s on st_narrow and zz_wide, 12 trials got the same figures in
    batches of 12, 24 and 96, and other last bits (intrusiveness, oscillation, clearance...) in
    batches of 512 and 840 when the exact controller's far strip sums were jnp.sum, which
    YNNPACK adds in an order that changes between those sizes; as reductions.lane_sums the 12
    agree in all four (`python -m pure_jax.bench.batch_dependence`). The smooth controller's are still jnp.sum (as reductions.sums the smooth
    objective ran 55 % slower, pure_jax.bench.ab): its device split stays exact where the per-device
    shape does not depend on the device count (run_trials' chunk) and in the tuner's batches."""
    import jax
    import jax.numpy as jnp
    from optimise import trials
    from pure_jax import params as P, sim
    from pure_jax.rider import profile as rider_profile
    from pure_jax.world import course as world_course
    specs = [world_course.load_course(n) for n in world_course.STUDY_COURSES.values()]
    courses = world_course.stack_courses(specs)
    profiles = rider_profile.sample_population(jax.random.key(0), "all", 16)
    n = 840
    table = trials.TrialTable(np.arange(n) % 16, np.arange(n) % len(specs), np.arange(n) // 64, np.full(n, sim.MODE_SC))
    inputs = (jnp.asarray(table.mode, jnp.int32), trials.take(profiles, table.rider),
              trials.take(courses, table.course), trials.trial_keys(0, table))
    cfg = sim.SimConfig(max_seconds=0.25)
    run = lambda *a: jax.device_get(sim.batched_rollout(cfg, P.controller_params(), *a))._asdict()
    every = run(*inputs)
    first = run(*jax.tree_util.tree_map(lambda x: x[:2], inputs))
    _assert_same({k: v[:2] for k, v in every.items()}, first)
    # and one trial alone (run as two copies of it: a batch of one rounds otherwise)
    lone = run(*jax.tree_util.tree_map(lambda x: x[5:6], inputs))
    _assert_same({k: v[5:6] for k, v in every.items()}, lone)


def test_over_devices_runs_a_lone_trial_as_two_copies_and_keeps_one():
    """The contract behind the exact lone trial: fn sees the trial twice, the caller gets it once;
    batches of two or more (and shared arguments) go to fn as they are."""
    import jax.numpy as jnp
    from pure_jax import shard
    seen = []

    def fn(scale, x, key):
        seen.append((x.shape, key.shape))
        return x * scale, x[:, 0] + key

    x = np.arange(6.0).reshape(2, 3)
    y, first = shard.concat(shard.over_devices(fn, (2.0,), (jnp.asarray(x[1:]), np.array([5.0]))))
    assert seen == [((2, 3), (2,))]
    np.testing.assert_array_equal(y, 2.0 * x[1:])
    np.testing.assert_array_equal(first, [8.0])
    seen.clear()
    y, first = shard.concat(shard.over_devices(fn, (2.0,), (jnp.asarray(x), np.array([5.0, 6.0]))))
    # one device: the two trials as they are; two devices: each one's lone trial twice
    assert seen and all(shapes == ((2, 3), (2,)) for shapes in seen)
    np.testing.assert_array_equal(y, 2.0 * x)
    np.testing.assert_array_equal(first, [5.0, 9.0])
