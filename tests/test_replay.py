"""Replay of controller logs: faithfulness against the reference node, and the command.

The reference (tests/reference_node.py) is a plain-Python, float64, beam-by-beam
transcription of onboard.md. targets.md: replay matches it to 1e-3 rad/s on >= 99.5 % of
ticks in all four modes with NaN and inf beams; we check every tick.
"""
import importlib
import os
import subprocess
import sys

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import reference_node as ref
from pure_jax import cli, sim
from pure_jax.papf import replay
from pure_jax.papf.replay import OUTPUT_ARRAYS, load_log, replay_log
from pure_jax.params import controller_params

SPIN_ALARM = dict(spin_thre_upper=0.9, spin_thre_lower=0.3, alarm_thre_upper=0.6, alarm_thre_lower=0.3,
                  eta=3.0, zeta=2.0, epsilon=0.8, FB_coef=0.6, LR_coef=1.4)
PARAM_SETS = {"defaults": {}, "spin_alarm": SPIN_ALARM}


@pytest.fixture(scope="module")
def log():
    lg = ref.corridor_log(n_ticks=600, n_beams=180, seed=0)
    r = lg["ranges"]
    # the scenario holds what it should
    assert np.isnan(r).any() and np.isposinf(r).any() and np.isneginf(r).any() and (r == 0).any()
    assert np.isnan(r).all(axis=1).any()  # an empty scan
    zero = (lg["usr_cmd"] == 0).all(axis=1) & (lg["odom_vel"] == 0).all(axis=1)
    assert zero.sum() >= 30                # a stretch of exactly zero odom and usr
    return lg


def fraction_within(out, expected, tol=1e-3):
    """Fraction of ticks on which every output array is within tol."""
    ok = np.ones(expected["alarm"].shape[0], bool)
    for k in OUTPUT_ARRAYS:
        err = np.abs(np.asarray(out[k], np.float64) - expected[k])
        ok &= (err.reshape(err.shape[0], -1) <= tol).all(axis=1)
    return ok.mean()


@pytest.mark.parametrize("pset", list(PARAM_SETS))
@pytest.mark.parametrize("mode", [0, 1, 2, 3])
def test_replay_matches_reference_node(log, mode, pset):
    pv = PARAM_SETS[pset]
    expected = ref.node_replay(pv, log, mode)
    out32 = replay_log(controller_params(pv), log, mode)          # float32, as in the closed loop
    assert out32["vel_cmd"].dtype == np.float32
    assert fraction_within(out32, expected, 1e-3) == 1.0
    with jax.enable_x64(True):                                   # float64, as the command runs
        out64 = replay_log(controller_params(pv), log, mode)
        assert fraction_within(out64, expected, 1e-9) == 1.0
    for k in OUTPUT_ARRAYS:
        assert np.all(np.isfinite(np.asarray(out32[k])))
    if mode in (2, 3):  # the log exercises the controller: forces, saturation, braking, filter memory
        u = log["usr_cmd"][:, :2]
        assert np.mean(np.abs(expected["force_ideal"] - u) > 1e-3) > 0.2
        assert np.mean(np.abs(expected["vel_cmd"][:, :2] - u) > 1e-3) > 0.5
        if pset == "spin_alarm":
            assert np.sum(np.abs(expected["vel_cmd"][:, 2] - log["usr_cmd"][:, 2]) > 1e-3) >= 5
    if mode in (1, 3):
        assert 10 <= np.count_nonzero(expected["alarm"]) < len(expected["alarm"])


def test_controller_compiled_as_the_closed_loop_matches_reference_node(log, monkeypatch):
    """The closed loop's programs compile with ``sim.LOOP_CPU_COMPILER_OPTIONS`` (min and max
    without NaN propagation). Compiled so, the controller still matches the node on this log's
    NaN, +-inf, zero and empty scans, with the spin and alarm thresholds in play."""
    if jax.default_backend() != "cpu":
        pytest.skip("the options are XLA:CPU's")
    module = importlib.import_module("pure_jax.papf.replay")   # (the package's `replay` is the function)
    run = jax.jit(module._run, static_argnames=("temperature",), compiler_options=sim.LOOP_CPU_COMPILER_OPTIONS)
    monkeypatch.setattr(module, "_run_static_t", run)
    expected = ref.node_replay(SPIN_ALARM, log, 3)
    out = replay_log(controller_params(SPIN_ALARM), log, 3)
    assert fraction_within(out, expected, 1e-3) == 1.0
    assert 10 <= np.count_nonzero(np.asarray(out["alarm"])) < len(expected["alarm"])


def test_replay_with_override_matches_reference(log):
    override = np.zeros(log["ranges"].shape[0], bool)
    override[100:140] = True
    expected = ref.node_replay({}, log, 3, override=override)
    out = replay_log(controller_params(), log, 3, override=override)
    assert fraction_within(out, expected, 1e-3) == 1.0
    np.testing.assert_allclose(np.asarray(out["vel_cmd"])[100:140], log["usr_cmd"][100:140], rtol=1e-6)


def test_replay_traced_mode_and_temperature_zero_equal_exact(log):
    # a traced temperature of 0 selects the exact computation itself: bit for bit the
    # static exact path (same runtime arguments; closing over the log in an outer jit would
    # let XLA constant-fold and round differently, so the arrays are passed as arguments)
    short = {k: (v[:50] if np.ndim(v) == 2 else v) for k, v in log.items()}
    exact = replay_log(controller_params(), short, 3)
    traced = replay_log(controller_params(), short, jnp.int32(3), temperature=jnp.float32(0.0))
    for k in OUTPUT_ARRAYS:
        np.testing.assert_array_equal(np.asarray(exact[k]), np.asarray(traced[k]))
    under_jit = jax.jit(lambda lg, m, t: replay_log(controller_params(), lg, m, temperature=t))(short, 3, 0.0)
    for k in OUTPUT_ARRAYS:
        np.testing.assert_allclose(np.asarray(under_jit[k]), np.asarray(exact[k]), rtol=1e-5, atol=1e-6)


# --------------------------------------------------------------------------- the command

@pytest.fixture(scope="module")
def small_log(tmp_path_factory):
    d = tmp_path_factory.mktemp("logs")
    lg = ref.corridor_log(n_ticks=40, n_beams=36, seed=1)
    path = d / "log.npz"
    np.savez(path, **lg)
    return path, lg


def run_cli(argv, capsys):
    rc = cli.main(argv)
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def test_cli_replay_writes_outputs(small_log, tmp_path, capsys):
    path, lg = small_log
    params = tmp_path / "p.yaml"
    params.write_text("# tuned\neta: 3.0\nspin_thre_upper: 0.6\nspin_thre_lower: 0.2\n")
    out = tmp_path / "out.npz"
    rc, stdout, stderr = run_cli(["replay", str(path), "--params", str(params), "--out", str(out), "--mode", "2"],
                                 capsys)
    assert rc == 0, stderr
    assert "40 ticks" in stdout and len(stdout.strip().splitlines()) == 1
    with np.load(out) as z:
        got = {k: z[k] for k in z.files}
    assert set(got) == set(OUTPUT_ARRAYS)
    T = lg["ranges"].shape[0]
    assert got["vel_cmd"].shape == (T, 3) and got["alarm"].shape == (T,)
    for k in ("force_ideal", "force_corrected", "force_smoothed"):
        assert got[k].shape == (T, 2)
    expected = ref.node_replay(dict(eta=3.0, spin_thre_upper=0.6, spin_thre_lower=0.2), lg, 2)
    for k in OUTPUT_ARRAYS:
        np.testing.assert_allclose(got[k], expected[k], atol=1e-9)
    # default params and mode 3
    out3 = tmp_path / "out3.npz"
    rc, _, _ = run_cli(["replay", str(path), "--out", str(out3)], capsys)
    assert rc == 0
    with np.load(out3) as z:
        np.testing.assert_allclose(z["vel_cmd"], ref.node_replay({}, lg, 3)["vel_cmd"], atol=1e-9)


def _bad_logs(d, lg):
    cases = {}

    def save(name, **arrays):
        p = d / f"{name}.npz"
        np.savez(p, **arrays)
        cases[name] = p

    save("missing", **{k: v for k, v in lg.items() if k != "odom_vel"})
    save("mismatch", **{**lg, "usr_cmd": lg["usr_cmd"][:-1]})
    save("shape", **{**lg, "odom_vel": lg["odom_vel"][:, :1]})
    save("nonscalar", **{**lg, "angle_min": np.array([0.0, 1.0])})
    save("ranges1d", **{**lg, "ranges": lg["ranges"][0]})
    save("text", **{**lg, "ranges": np.array(["a", "b"])})
    p = d / "garbage.npz"
    p.write_text("not a zip archive\n")
    cases["garbage"] = p
    p = d / "single.npy"
    np.save(p, lg["ranges"])
    cases["single"] = p
    cases["nofile"] = d / "does_not_exist.npz"
    cases["directory"] = d
    return cases


PROBLEMS = {"missing": "odom_vel", "mismatch": "usr_cmd", "shape": "odom_vel", "nonscalar": "angle_min",
            "ranges1d": "ranges", "text": "ranges", "garbage": "NPZ", "single": "NPZ", "nofile": "no such file",
            "directory": "not a file"}


def test_cli_malformed_logs(small_log, tmp_path, capsys):
    _, lg = small_log
    d = tmp_path / "bad"
    d.mkdir()
    cases = _bad_logs(d, lg)
    for name, path in cases.items():
        out = tmp_path / f"{name}_out.npz"
        rc, stdout, stderr = run_cli(["replay", str(path), "--out", str(out)], capsys)
        assert rc == 2, name
        lines = stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in stderr, (name, stderr)
        assert str(path) in lines[0] and PROBLEMS[name] in lines[0], (name, lines[0])
        assert not out.exists(), name
    assert sorted(os.listdir(tmp_path)) == ["bad"]  # no partial or temporary file anywhere


def test_load_log_raises_input_error_fields(small_log, tmp_path):
    from pure_jax.errors import InputError

    _, lg = small_log
    cases = _bad_logs(tmp_path, lg)
    with pytest.raises(InputError) as e:
        load_log(cases["mismatch"])
    assert e.value.field == "usr_cmd" and "ticks" in e.value.problem
    with pytest.raises(InputError) as e:
        load_log(cases["missing"])
    assert e.value.field == "odom_vel" and e.value.source == str(cases["missing"])


@pytest.mark.parametrize("text, problem", [
    ("eta: 3.0\nbogus: 1.0\n", "bogus"),            # unknown name
    ("eta: 30.0\n", "outside the node's range"),    # out of range
    ("eta: [1, 2\n", "not valid YAML"),             # not YAML
])
def test_cli_malformed_params(small_log, tmp_path, capsys, text, problem):
    path, _ = small_log
    params = tmp_path / "p.yaml"
    params.write_text(text)
    out = tmp_path / "out.npz"
    rc, _, stderr = run_cli(["replay", str(path), "--params", str(params), "--out", str(out)], capsys)
    assert rc == 2
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and str(params) in lines[0] and problem in lines[0] and "Traceback" not in stderr
    assert not out.exists()


def test_cli_entry_point_subprocess(small_log, tmp_path):
    """The installed ``pure-jax`` command, once each way (each start costs a JAX import)."""
    path, _ = small_log
    exe = os.path.join(os.path.dirname(sys.executable), "pure-jax")
    out = tmp_path / "out.npz"
    ok = subprocess.run([exe, "replay", str(path), "--out", str(out), "--mode", "3"], capture_output=True, text=True,
                        timeout=120)
    assert ok.returncode == 0, ok.stderr
    assert out.exists() and "ticks" in ok.stdout
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"\x00\x01garbage")
    out2 = tmp_path / "out2.npz"
    res = subprocess.run([exe, "replay", str(bad), "--out", str(out2)], capture_output=True, text=True, timeout=120)
    assert res.returncode == 2
    assert res.stderr.strip().count("\n") == 0 and str(bad) in res.stderr and "Traceback" not in res.stderr
    assert not out2.exists()


def test_replay_function_shapes_and_final_state():
    lg = ref.corridor_log(n_ticks=12, n_beams=36, seed=2)
    out, final = replay(controller_params(), lg["ranges"], lg["angle_min"], lg["angle_increment"], lg["usr_cmd"],
                        lg["odom_vel"], mode=3, return_state=True)
    np.testing.assert_array_equal(np.asarray(final.old), np.asarray(out["force_smoothed"][-1]))
    # the memory carries across calls: two halves equal one run
    h = {k: (v[:6] if np.ndim(v) == 2 else v) for k, v in lg.items()}
    t = {k: (v[6:] if np.ndim(v) == 2 else v) for k, v in lg.items()}
    o1, s1 = replay_log(controller_params(), h, 3, return_state=True)
    o2 = replay_log(controller_params(), t, 3, state=s1)
    np.testing.assert_allclose(np.asarray(o2["vel_cmd"]), np.asarray(out["vel_cmd"][6:]), rtol=1e-6, atol=1e-6)
