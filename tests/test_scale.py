"""Scale-out: sharding over local devices and jax.distributed over processes give the
same trials as one device in one process (pure_jax.shard)."""
import os
import socket
import subprocess
import sys

import numpy as np
import pytest

SCRIPT = os.path.join(os.path.dirname(__file__), "scripts", "multiprocess_trials.py")


def _run(args, env_extra=None):
    env = {k: v for k, v in os.environ.items() if k != "XLA_FLAGS"}
    env.update(env_extra or {})
    return subprocess.Popen([sys.executable, SCRIPT, *args], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)


def _wait(p, timeout=600):
    out, err = p.communicate(timeout=timeout)
    assert p.returncode == 0, err[-3000:]


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def single(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("single") / "one.npz")
    _wait(_run([path]))
    return dict(np.load(path))


COUNTS = ("Ci", "Ct", "Cm", "failures", "completed", "fell", "diverged")


def _assert_same(a, b, exact_all=True):
    """Counts must agree exactly; with ``exact_all`` every figure must. Across device
    counts XLA's CPU code generation may round a continuous figure differently in the
    last place (seen: 1 ulp in one accumulated metric), so there it is held to 1e-6."""
    for k in a:
        if k in ("devices", "processes"):
            continue
        if exact_all or k in COUNTS:
            np.testing.assert_array_equal(a[k], b[k], err_msg=k)
        else:
            np.testing.assert_allclose(a[k], b[k], rtol=1e-6, atol=1e-9, err_msg=k)


def test_sharded_over_two_cpu_devices_is_identical(single, tmp_path):
    path = str(tmp_path / "sharded.npz")
    _wait(_run([path], {"XLA_FLAGS": "--xla_force_host_platform_device_count=2"}))
    sharded = dict(np.load(path))
    assert int(sharded["devices"]) == 2
    _assert_same(single, sharded, exact_all=False)


def test_two_processes_on_loopback_agree_with_one(single, tmp_path):
    addr = f"127.0.0.1:{_free_port()}"
    paths = [str(tmp_path / f"p{i}.npz") for i in range(2)]
    procs = [_run([paths[i], addr, "2", str(i)]) for i in range(2)]
    for p in procs:
        _wait(p)
    for path in paths:
        multi = dict(np.load(path))
        assert int(multi["processes"]) == 2
        _assert_same(single, multi)


TUNE_SCRIPT = os.path.join(os.path.dirname(__file__), "scripts", "multiprocess_tune.py")


def test_the_tuners_objective_and_gradient_over_two_processes_agree_with_one(tmp_path):
    """Each process runs its share of the trials (3 split 2 + 1) and the sums are added over
    processes: the CMA-ES fitnesses, the smooth objective and its gradient are one process's,
    up to float32 rounding of the partial sums (1e-5 relative)."""
    def run(args):
        env = {k: v for k, v in os.environ.items() if k != "XLA_FLAGS"}
        return subprocess.Popen([sys.executable, TUNE_SCRIPT, *args], env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
    addr = f"127.0.0.1:{_free_port()}"
    paths = [str(tmp_path / f"p{i}.npz") for i in range(2)] + [str(tmp_path / "one.npz")]
    procs = [run([paths[i], addr, "2", str(i)]) for i in range(2)] + [run([paths[2]])]  # all three at once
    for p in procs:
        _wait(p)
    one = dict(np.load(paths[2]))
    assert int(one["processes"]) == 1
    for path in paths[:2]:
        multi = dict(np.load(path))
        assert int(multi["processes"]) == 2
        for k in ("fit", "ci", "value", "grad", "exact", "ci_g"):
            np.testing.assert_allclose(multi[k], one[k], rtol=1e-5, atol=1e-8, err_msg=k)
        assert np.all(np.sign(multi["grad"]) == np.sign(one["grad"]))
