"""Tuning (optimise.tune): bounded parameters, gradients against finite differences,
resume after an interruption, and clean refusals."""
import os

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import shared_runs
from optimise import objective, tune
from pure_jax import params as P
from pure_jax import sim
from pure_jax.cli import main as cli
from pure_jax.rider import profile as rider_profile

NAMES = P.DEFAULT_TUNED


def test_reparametrisation_never_leaves_the_nodes_range():
    for z in (-1e4, -30.0, 0.0, 30.0, 1e4):
        v = np.asarray(tune.to_values(jnp.full(len(NAMES), z), NAMES))
        for n, x in zip(NAMES, v):
            assert P.LIVE_PARAMS[n].lo <= x <= P.LIVE_PARAMS[n].hi
        exported = tune.export_values(np.full(len(NAMES), z), NAMES, P.defaults())
        P.validate(exported)  # raises if anything is out of range
    # an optimiser pushed hard against a bound stays inside it
    import optax
    opt = optax.adam(10.0)
    z = jnp.zeros(len(NAMES))
    st = opt.init(z)
    for _ in range(50):
        u, st = opt.update(-jnp.ones(len(NAMES)) * 1e3, st, z)
        z = optax.apply_updates(z, u)
    exported = tune.export_values(z, NAMES, P.defaults())
    assert exported["eta"] == P.LIVE_PARAMS["eta"].hi and exported["epsilon"] <= 1.0
    # defaults round-trip through the parametrisation
    back = tune.to_values(jnp.asarray(tune.from_values(P.defaults(), NAMES)), NAMES)
    np.testing.assert_allclose(np.asarray(back), [P.defaults()[n] for n in NAMES], rtol=1e-4)


def test_smooth_objective_gradient_matches_central_differences():
    """Forward-mode gradient of the smooth objective over a short horizon, every tuned
    parameter, against central differences in float64 (targets.md: within 5 %, same sign)."""
    from optimise import trials
    from pure_jax.world import course as world_course
    with jax.enable_x64(True):
        cfg = sim.SimConfig(max_seconds=1.5, early_exit=False)
        specs = [world_course.load_course("st_narrow")]
        courses = world_course.stack_courses(specs)
        prof = rider_profile.sample_population(jax.random.key(0), "abu", 2)
        table = trials.TrialTable(np.array([0, 1]), np.array([0, 0]), np.array([0, 0]), np.array([3, 3]))
        keys = trials.trial_keys(0, table)
        prof_b, courses_b = trials.take(prof, table.rider), trials.take(courses, table.course)
        w = objective.Weights()
        ref = objective.Reference(jnp.array([30.0, 30.0]), jnp.array([0.9, 0.9]))
        base = tuple(sorted(P.defaults().items()))

        def f(z):
            res = tune._sc_results(cfg, NAMES, base, z, prof_b, courses_b, keys, jnp.float64(0.1))
            return objective.combine(objective.smooth_terms(res, ref, w, cfg.max_seconds), w, 1.0 - res["diverged"])

        z0 = jnp.asarray(tune.from_values(P.defaults(), NAMES), jnp.float64)
        # one compiled program gives the gradient and, as its aux, the value: the central
        # differences below evaluate f by it too (the suite is mostly tracing and compiling,
        # and the gradient runs in 0.1 s here)
        def value_and_aux(z):
            v = f(z)
            return v, v

        grad_and_value = jax.jit(jax.jacfwd(value_and_aux, has_aux=True))
        g = np.asarray(grad_and_value(z0)[0])
        # Central differences at a ladder of steps: too large a step meets the curvature where
        # contact begins, too small meets the rounding of modules that keep float32 state; the
        # gradient must match FD at the best of them.
        steps = np.array([1e-3, 3e-4, 1e-4])
        d = len(NAMES)
        vals = np.array([float(grad_and_value(z0.at[i].add(sg * h))[1])
                         for i in range(d) for h in steps for sg in (1.0, -1.0)]).reshape(d, len(steps), 2)
        fds = (vals[..., 0] - vals[..., 1]) / (2 * steps)
        for i, n in enumerate(NAMES):
            fd = fds[i][np.argmin(np.abs(fds[i] - g[i]))]
            assert abs(fd) > 1e-6, f"{n}: the scenario has no sensitivity to test"
            assert np.sign(g[i]) == np.sign(fd), (n, g[i], fds[i])
            assert abs(g[i] - fd) <= 0.05 * abs(fd), (n, g[i], fds[i])


def test_smooth_value_is_the_mean_of_the_steps_smooth_terms():
    """Problem.smooth_value (bench's tuner-step ratio times it against the gradient step):
    the mean over the step's valid trials of the smooth objective, worked out here from the
    step's rollouts through objective.combine, and refused at temperature 0."""
    problem = shared_runs.tiny_problem()   # its programs, as tests/test_scale.py's reference runs them
    cfg = problem.cfg
    z = jnp.asarray(tune.from_values(P.defaults(), NAMES))
    got = problem.smooth_value(z, 0, 0.05)
    table = problem.step_table(0)
    prof_b, courses_b, keys, ref = problem._inputs(0, table)
    res = tune._sc_results(problem.smooth_cfg, NAMES, tuple(sorted(P.defaults().items())), z, prof_b, courses_b,
                           keys, jnp.float32(0.05))
    want = objective.combine(objective.smooth_terms(res, ref, problem.w, cfg.max_seconds), problem.w,
                             1.0 - res["diverged"])
    np.testing.assert_allclose(got, float(want), rtol=1e-5)
    with pytest.raises(ValueError, match="temperature > 0"):
        problem.smooth_value(z, 0, 0.0)


def test_resume_after_interruption_gives_the_same_parameters(tmp_path, monkeypatch):
    problem = shared_runs.tiny_problem()   # its programs, as tests/test_scale.py's reference runs them
    full = tune.run_method(problem, "es", str(tmp_path / "a"), "mwcu", resume=False, progress=False)

    real_save = tune.save_checkpoint
    calls = {"n": 0}

    def save_then_die(path, state):
        real_save(path, state)
        calls["n"] += 1
        if calls["n"] == 1:
            raise KeyboardInterrupt  # killed right after the first step's checkpoint

    monkeypatch.setattr(tune, "save_checkpoint", save_then_die)
    with pytest.raises(KeyboardInterrupt):
        tune.run_method(problem, "es", str(tmp_path / "b"), "mwcu", resume=False, progress=False)
    monkeypatch.setattr(tune, "save_checkpoint", real_save)
    resumed = tune.run_method(problem, "es", str(tmp_path / "b"), "mwcu", resume=True, progress=False)
    assert resumed["step"] == full["step"] == 2
    np.testing.assert_array_equal(resumed["z"], full["z"])
    assert [h["objective"] for h in resumed["history"]] == [h["objective"] for h in full["history"]]


@pytest.mark.parametrize("argv, words", [
    (["--params", "etaa"], "--params: etaa: unknown parameter"),
    (["--per-rider"], "--per-rider: needs --riders-file"),
    (["--steps", "0"], "--steps: must be at least 1"),
    (["--riders-file", "RIDERS"], "row 1, column weight_kg"),
    (["--weights", "time=fast"], "--weights: time: not a number"),
    (["--weights", "speed=1"], "--weights: speed: expected NAME=VALUE"),
    (["--weights", "ci=-1"], "--weights: ci: must be a finite number >= 0"),
])
def test_bad_flags_and_files_are_refused_cleanly(tmp_path, capsys, argv, words):
    riders = tmp_path / "r.csv"
    riders.write_text("id,group,weight_kg,height_m,rom_frontal_deg,rom_sagittal_deg,rom_transverse_deg,"
                      "moment_frontal_Nm,moment_sagittal_Nm\nr1,abu,heavy,1.7,60,55,90,100,110\n")
    argv = [str(riders) if a == "RIDERS" else a for a in argv]
    out = tmp_path / "out"
    assert cli(["tune", "--out", str(out), "--quick", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert words in err and len(err.splitlines()) == 1 and "Traceback" not in err
    assert not out.exists() or os.listdir(out) == []


def test_weights_override_the_groups_defaults_by_name():
    base = objective.GROUP_WEIGHTS["mwcu"]
    w = objective.parse_weights("time=2.5, ci=3", base)
    assert (w.time, w.ci) == (2.5, 3.0)
    assert w._replace(time=base.time, ci=base.ci) == base
    assert objective.parse_weights("", base) == base
