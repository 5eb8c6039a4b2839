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
    # the tuner's optimiser pushed hard against a bound stays inside it
    import optax
    opt = tune.gradient_optimizer(10.0)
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


def test_a_gradient_step_has_the_step_length_along_the_negative_gradient():
    """Normalised descent: z moves by exactly lr, along -g / |g|, whatever the gradient's size;
    an entry 100 times smaller than another moves 100 times less (worked by hand: g = (3, 4, 0.04),
    |g| = 5.00016, lr 0.1; optax adds 1e-6 to |g|, 2e-5 of it at the smallest scale here)."""
    import optax
    opt = tune.gradient_optimizer(0.1)
    z = jnp.zeros(3)
    st = opt.init(z)
    for scale in (1.0, 1e-2, 1e3):
        g = jnp.array([3.0, 4.0, 0.04]) * scale
        u, st = opt.update(g, st, z)
        np.testing.assert_allclose(np.asarray(optax.apply_updates(z, u)), [-0.06, -0.08, -0.0008], rtol=1e-4)


@pytest.mark.slow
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


@pytest.mark.slow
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


@pytest.mark.slow
def test_forward_and_reverse_mode_give_the_same_gradient_on_a_short_horizon():
    """The tuner's gradient by forward mode (early-exit loop) and by reverse mode (full-length,
    rematerialised loop) on the same trials: one derivative, so on a horizon short enough that
    the loop does not magnify the two programs' rounding (pure_jax.bench.mode_agreement) they
    agree to 1e-4 of the gradient's size (targets.md), and the values to float32 rounding."""
    problem = shared_runs.tiny_problem()
    z = jnp.asarray(tune.from_values(P.defaults(), NAMES))
    v_f, g_f, _, _ = problem.smooth_value_and_grad(z, 0, 0.05)
    v_r, g_r, _, _ = problem.smooth_value_and_grad(z, 0, 0.05, reverse=True)
    g_f, g_r = np.asarray(g_f), np.asarray(g_r)
    assert np.all(np.abs(g_f) > 1e-4), g_f   # every parameter moves the objective here
    np.testing.assert_allclose(v_r, v_f, rtol=1e-5)
    np.testing.assert_allclose(g_r, g_f, rtol=1e-4, atol=1e-4 * np.max(np.abs(g_f)))


@pytest.mark.slow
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
    (["--fix", "eta"], "--fix: eta: expected NAME=VALUE"),
    (["--fix", "eta=99"], "eta"),
    (["--fix", "eta=5", "--params", "eta"], "--fix: eta: is also tuned"),
    (["--bounds", "eta=1:30"], "--bounds: eta: [1, 30] leaves the node's range"),
    (["--bounds", "eta=4:3"], "--bounds: eta: expected LO < HI"),
    (["--bounds", "max_speed=0.5:0.9"], "--bounds: max_speed: is not a tuned parameter"),
    (["--budget", "0"], "--budget: must be a positive number of minutes"),
    (["--riders-file", "SMALL"], "cannot be split into 3 folds"),
])
def test_bad_flags_and_files_are_refused_cleanly(tmp_path, capsys, argv, words):
    header = ("id,group,weight_kg,height_m,rom_frontal_deg,rom_sagittal_deg,rom_transverse_deg,"
              "moment_frontal_Nm,moment_sagittal_Nm\n")
    riders, small = tmp_path / "r.csv", tmp_path / "small.csv"
    riders.write_text(header + "r1,abu,heavy,1.7,60,55,90,100,110\n")
    small.write_text(header + "".join(f"r{i},abu,60,1.7,60,55,90,100,110\n" for i in range(5)))
    argv = [{"RIDERS": str(riders), "SMALL": str(small)}.get(a, a) for a in argv]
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


def test_bounds_and_fixed_values_hold_the_space():
    sp = tune.space(("eta", "zeta"), tune.parse_bounds(["eta=3:4"]))
    for z in (-50.0, 0.0, 50.0):
        v = np.asarray(tune.to_values(jnp.full(2, z), sp))
        assert 3.0 <= v[0] <= 4.0 and P.LIVE_PARAMS["zeta"].lo <= v[1] <= P.LIVE_PARAMS["zeta"].hi
    # d value / d z against a central difference of to_values
    z = np.array([0.3, -1.2])
    h = 1e-3
    fd = (np.asarray(tune.to_values(jnp.asarray(z + h), sp), np.float64)
          - np.asarray(tune.to_values(jnp.asarray(z - h), sp), np.float64)) / (2 * h)
    np.testing.assert_allclose(tune.dvalues_dz(z, sp), fd, rtol=2e-3)
    assert tune.parse_fix(["max_speed=0.8"]) == {"max_speed": 0.8}


def _validation(best_change):
    lo, hi = best_change
    iv = lambda m, l, h: {"mean": m, "low": l, "high": h, "n_trials": 1000, "n_riders": 125}
    return {"defaults": {"objective": iv(3.0, 2.8, 3.2)},
            "grad": {"objective": iv(2.9, 2.7, 3.1), "objective_change": {"change": iv(-0.1, -0.3, 0.1)}},
            "es": {"objective": iv(2.5, 2.3, 2.7), "objective_change": {"change": iv((lo + hi) / 2, lo, hi)}}}


def test_the_defaults_are_exported_unless_validation_shows_a_gain_beyond_its_interval():
    assert tune.choose(_validation((-0.8, -0.2)), ["defaults", "grad", "es"])[0] == "es"
    chosen, why = tune.choose(_validation((-0.8, 0.05)), ["defaults", "grad", "es"])
    assert chosen == "defaults" and "no candidate beats the defaults" in why


def test_nonfinite_fitness_is_ranked_last_and_counted():
    fit, bad = tune.rank_last(np.array([2.0, np.nan, 1.0, np.inf]))
    assert bad == 2 and np.all(np.isfinite(fit))
    assert list(np.argsort(fit))[:2] == [2, 0] and min(fit[1], fit[3]) > 2.0


def test_a_gradient_with_a_nonfinite_entry_is_not_stepped_on(tmp_path, monkeypatch):
    problem = shared_runs.tiny_problem()
    calls = {"n": 0}

    def fake(z, step, temperature):
        calls["n"] += 1
        g = np.full(len(NAMES), 0.5)
        if step == 0:
            g[2] = np.nan
        return 1.0, g, 1.0, 0.0

    monkeypatch.setattr(problem, "smooth_value_and_grad", fake)
    state = tune.run_method(problem, "grad", str(tmp_path), "mwcu", resume=False, progress=False)
    h = state["history"]
    assert h[0]["skipped"] and h[0]["nonfinite"] == 1 and "skipped" not in h[1]
    assert state["nonfinite"] == 1 and state["skipped"] == 1
    z0 = tune.from_values(P.defaults(), NAMES)
    assert h[0]["values"] == {n: pytest.approx(float(v), rel=1e-6)
                              for n, v in zip(NAMES, np.asarray(tune.to_values(jnp.asarray(z0), NAMES)))}
    assert np.all(np.asarray(state["z"]) < z0)    # the second step moved against the positive gradient


def test_the_front_keeps_only_points_no_other_beats_in_both():
    pts = [(1.0, 0.10), (2.0, 0.02), (1.5, 0.12), (0.5, 0.30), (2.0, 0.05)]
    assert tune.nondominated(pts) == [3, 0, 1]
    w = objective.GROUP_WEIGHTS["abu"]
    ws = tune.pareto_weights(w, 3)
    assert [x.time for x in ws] == pytest.approx([w.time / 4, w.time, w.time * 4])
    assert all(x._replace(time=w.time) == w for x in ws)


@pytest.mark.slow
def test_the_quick_job_writes_a_node_file_with_its_test_claim(tmp_path, capsys):
    """End to end (--quick sizes): the node's file, its provenance and report; the YAML's header
    carries the pooled test-set change with its interval; the three sets' riders and courses
    are disjoint in the provenance too; every figure behind the claim has its trial count."""
    import json
    out = tmp_path / "q"
    assert cli(["tune", "--group", "abu", "--quick", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "test Ci" in printed and "95 % intervals" in printed
    for name in ("abu.yaml", "abu.json", "abu_report.md", "abu_test.png", "abu_convergence.png"):
        assert (out / name).exists(), name
    header = (out / "abu.yaml").read_text().splitlines()[1]
    assert header.startswith("# test set") and "Ci " in header and "[" in header
    import yaml
    written = yaml.safe_load((out / "abu.yaml").read_text())
    assert set(written) == set(NAMES)     # the tuned names only: the node keeps its own for the rest
    P.validate(written)
    prov = json.loads((out / "abu.json").read_text())
    s = prov["sets"]
    assert not set(s["train"]["courses"]) & set(s["validation"]["courses"])
    assert not set(s["test"]["courses"]) & (set(s["train"]["courses"]) | set(s["validation"]["courses"]))
    assert not set(s["train"]["rider_ids"]) & set(s["test"]["rider_ids"])
    pooled = prov["test"]["blocks"]["pooled"]["vs_defaults"]["tuned"]["Ci"]["change"]
    assert pooled["n_trials"] == prov["test"]["trials_per_set"] >= tune.TuneConfig.quick().test_trials
    assert prov["method"] in ("defaults", "grad", "es") and prov["nonfinite"]["grad"]["count"] >= 0
