"""The rider calibration: the shipped file, refusals, what a file changes, randomised riders,
the study's per-population cells, and the fit on problems with a known answer."""
from __future__ import annotations

import os
import subprocess
import sys

import jax
import numpy as np
import pytest
import yaml

from optimise import calibrate, study
from pure_jax.errors import InputError
from pure_jax.rider import calibration, profile as rider_profile


def _shipped_doc():
    with open(calibration.SHIPPED, encoding="utf-8") as f:
        return yaml.safe_load(f)


def _write(tmp_path, doc, name="c.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(doc), encoding="utf-8")
    return str(path)


def test_shipped_file_loads_and_is_used_by_default():
    f = calibration.load(calibration.SHIPPED)
    assert set(calibration.NAMES) == set(f.values._fields)
    for name in calibration.NAMES:
        c = calibration.CONSTANTS[name]
        assert c.lo <= getattr(f.values, name) <= c.hi
    calibration.use()
    riders = rider_profile.sample_population(jax.random.key(0), "abu", 4)
    # the behaviour constants are carried per rider at the file's value
    for name in rider_profile.BEHAVIOUR_CONSTANTS:
        np.testing.assert_allclose(np.asarray(getattr(riders, name)), getattr(f.values, name), rtol=1e-6)
    assert calibration.describe()["file"].startswith("shipped")


@pytest.mark.parametrize("edit, field, problem", [
    (lambda d: d["constants"].pop("room_time"), "constants.room_time", "missing"),
    (lambda d: d["constants"]["room_time"].update(value=5.0), "constants.room_time.value", "outside its range"),
    (lambda d: d["constants"]["room_time"].update(value="fast"), "constants.room_time.value", "not a number"),
    (lambda d: d["constants"]["room_time"].update(value=float("nan")), "constants.room_time.value", "not a finite"),
    (lambda d: d["constants"].update(courage={"value": 1.0}), "constants.courage", "unknown constant"),
    (lambda d: d.update(format="something else"), "format", "expected"),
    (lambda d: d["constants"]["torso_wn_min"].update(value=3.4) or d["constants"]["torso_wn_max"].update(value=3.2),
     "constants.torso_wn_min.value", "above torso_wn_max"),
    (lambda d: d.update(fitted=["room_time", "jitter"], covariance=[[1.0, 0.0]]), "covariance", "2 x 2"),
    (lambda d: d.update(fitted=["room_time", "jitter"], covariance=[[1.0, 0.5], [0.0, 1.0]]), "covariance",
     "not symmetric"),
    (lambda d: d.update(fitted=["room_time", "jitter"], covariance=[[1.0, 2.0], [2.0, 1.0]]), "covariance",
     "positive semi-definite"),
    (lambda d: d.update(fitted=["room_time", "nerve"], covariance=[[1.0, 0.0], [0.0, 1.0]]), "fitted",
     "constant names"),
])
def test_malformed_files_are_refused_naming_file_field_and_problem(tmp_path, edit, field, problem):
    doc = _shipped_doc()
    edit(doc)
    path = _write(tmp_path, doc)
    with pytest.raises(InputError) as e:
        calibration.load(path)
    msg = str(e.value)
    assert msg.startswith(path) and field in msg and problem in msg and "\n" not in msg


def test_bad_yaml_and_missing_file(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("constants: [unclosed\n", encoding="utf-8")
    with pytest.raises(InputError, match="not valid YAML"):
        calibration.load(str(bad))
    with pytest.raises(InputError, match="no such file"):
        calibration.load(str(tmp_path / "absent.yaml"))


def test_command_refuses_a_malformed_calibration_in_one_line(tmp_path):
    doc = _shipped_doc()
    doc["constants"]["anticipation"]["value"] = -1.0
    path = _write(tmp_path, doc)
    p = subprocess.run([sys.executable, "-m", "pure_jax.cli", "study", "--calibration", path, "--out",
                        str(tmp_path / "out")], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert lines == [f"pure-jax: error: {path}: constants.anticipation.value: -1 is outside its range [0.2, 1.2]"]
    assert not (tmp_path / "out").exists()


def test_a_file_changes_the_riders_by_exactly_its_constants(tmp_path):
    """A trait is base * exp(a c + s z): with the same key, halving the base halves every
    rider's trait that the clip leaves alone; the behaviour constants are copied."""
    doc = _shipped_doc()
    base = doc["constants"]["preferred_speed"]["value"]
    doc["constants"]["preferred_speed"]["value"] = 0.5
    doc["constants"]["heading_lead"]["value"] = 0.8
    key = jax.random.key(3)
    calibration.use()
    a = rider_profile.sample_population(key, "all", 40)
    calibration.use(_write(tmp_path, doc))
    try:
        b = rider_profile.sample_population(key, "all", 40)
    finally:
        calibration.use()
    va, vb = np.asarray(a.preferred_speed), np.asarray(b.preferred_speed)
    lo, hi = rider_profile.TRAIT_MODEL["preferred_speed"][2:]
    free = (va > lo) & (va < hi) & (vb > lo) & (vb < hi)
    assert free.sum() > 30
    np.testing.assert_allclose(vb[free], va[free] * 0.5 / base, rtol=1e-5)
    np.testing.assert_allclose(np.asarray(b.heading_lead), 0.8)
    np.testing.assert_array_equal(np.asarray(a.weight_kg), np.asarray(b.weight_kg))


def test_randomised_riders_follow_the_files_covariance(tmp_path):
    doc = _shipped_doc()
    cov = np.array([[0.01 ** 2, 0.6 * 0.01 * 0.05], [0.6 * 0.01 * 0.05, 0.05 ** 2]])
    doc.update(fitted=["room_time", "anticipation"], covariance=cov.tolist())
    f = calibration.load(_write(tmp_path, doc))
    d = calibration.draw(jax.random.key(0), f, 20000)
    x = np.stack([np.asarray(d.room_time), np.asarray(d.anticipation)], 1).astype(np.float64)
    np.testing.assert_allclose(x.mean(0), [f.values.room_time, f.values.anticipation], atol=3 * 0.05 / np.sqrt(20000) * 3)
    np.testing.assert_allclose(np.cov(x.T), cov, rtol=0.06, atol=1e-7)
    np.testing.assert_allclose(np.asarray(d.jitter), f.values.jitter)   # not fitted: held
    # in the profile: one draw per rider, different riders differ
    calibration.use(f.source, randomise=True)
    try:
        riders = rider_profile.sample_population(jax.random.key(1), "abu", 50)
    finally:
        calibration.use()
    assert np.std(np.asarray(riders.anticipation)) > 0.02
    assert calibration.describe()["randomised"] is False


def test_randomise_needs_a_covariance(tmp_path):
    doc = _shipped_doc()
    doc.pop("fitted", None)
    doc.pop("covariance", None)
    path = _write(tmp_path, doc)
    with pytest.raises(InputError, match="needs a file with fitted constants"):
        calibration.use(path, randomise=True)


# ---------------------------------------------------------------- the study's cells
def test_population_cells_by_hand():
    """Two populations of two riders, one course layout: every cell worked out by hand."""
    n_pop, n_r, n_c, n_t, n_m = 2, 2, 4, 1, 2
    shape = (n_pop, n_r, n_c, n_t, n_m)
    ci = np.zeros(shape)
    ci[0, 0, :, 0, 0] = [1, 2, 3, 4]     # population 0, rider 0, no SC on each course
    ci[0, 1, :, 0, 0] = [3, 2, 1, 0]
    ci[0, :, :, 0, 1] = 1.0              # with SC, 1 everywhere
    ci[1] = 2 * ci[0]
    tc = np.full(shape, 30.0)
    tc[0, 0, 0, 0, 0] = 50.0             # one slow trial ...
    completed = np.ones(shape)
    completed[0, 1, 1, 0, 1] = 0         # ... and one unfinished trial, left out of Tc
    tc[0, 1, 1, 0, 1] = 60.0
    weave = np.full(shape, 0.05)
    weave[0, 0, :, 0, 1] = 0.25          # population 0, rider 0 weaves with shared control
    weave[0, 0, :, 0, 0] = 0.50          # (without it: not what the fact is about)
    res = {"Ci": ci.ravel(), "Ct": ci.ravel(), "Cm": np.zeros(ci.size), "Tc": tc.ravel(), "completed": completed.ravel(),
           "weave": weave.ravel()}
    cells = study.population_cells(res, n_r, groups=[0, 1], n_trials=n_t)
    np.testing.assert_allclose(cells[("weavers", "sc")], [1, 0])
    np.testing.assert_allclose(cells[("weave_excess", "sc")], [0.10, 0.0], atol=1e-12)
    # one of rider 1's four SC trials unfinished: rider means 1 and 0.75
    np.testing.assert_allclose(cells[("completed", "sc")], [0.875, 1.0])
    # no SC: rider means 2.5 and 1.5 -> 2.0; population 1 doubles
    np.testing.assert_allclose(cells[("Ci", "no_sc")], [2.0, 4.0])
    np.testing.assert_allclose(cells[("Ci", "sc")], [1.0, 2.0])
    # course STW pooled over modes: rider 0 (1 + 1) / 2, rider 1 (3 + 1) / 2 -> 1.5
    np.testing.assert_allclose(cells[("Ci", "STW")][0], 1.5)
    np.testing.assert_allclose(cells[("Ci", "STW", "no_sc")][0], 2.0)
    # Tc no SC, population 0: rider 0 (50 + 30 * 3) / 4 = 35, rider 1 30 -> 32.5
    np.testing.assert_allclose(cells[("Tc", "no_sc")][0], 32.5)
    # Tc SC: rider 1 has 3 completed trials at 30 -> 30
    np.testing.assert_allclose(cells[("Tc", "sc")][0], 30.0)
    # groups: rider 0 is abu, rider 1 mwcu
    np.testing.assert_allclose(cells[("Ci", "abu", "no_sc")][0], 2.5)
    np.testing.assert_allclose(cells[("Ci", "mwcu", "no_sc")][0], 1.5)
    f = study.population_findings(cells)
    # every course: no SC rider means average 2 (4), SC 1 (2): exactly half, which holds
    assert list(f["sc_halves_ci_every_course"]) == [True, True]
    assert list(f["no_sc_ci_in_study_range"]) == [True, True]      # 2.0 and 4.0 in [0.5, 4]
    assert list(f["narrow_scores_higher_ci"]) == [False, False]     # STN 2 vs STW 2: not higher
    ci[0, 0, 3, 0, 1] = 1.5                                         # ZZN, SC: (1.5 + 1) / 2 > 2 / 2
    res["Ci"] = ci.ravel()
    f = study.population_findings(study.population_cells(res, n_r, groups=[0, 1], n_trials=n_t))
    assert list(f["sc_halves_ci_every_course"]) == [False, True]


def test_parse_seeds():
    assert study.parse_seeds("0-3") == [0, 1, 2, 3]
    assert study.parse_seeds("5,1-2") == [5, 1, 2]
    for bad in ("3-1", "a", "1,1", "-2"):
        with pytest.raises(InputError, match="--seeds"):
            study.parse_seeds(bad)


# ---------------------------------------------------------------- the fit, known answers
def _meet_every_finding(cells):
    """Adds to ``cells`` the per-course, per-group, weave and finishing cells of a table that
    meets every text finding: shared control at 0.4 of none on every course, the groups
    equal, no weave, every trial finished."""
    for c in study.COURSE_CODES:
        cells[("Ci", c, "sc")] = np.array([0.4])
        cells[("Ci", c, "no_sc")] = np.array([1.0])
    for k in ("Tc", "Ci"):
        for g in rider_profile.GROUPS:
            for m in study.MODES:
                cells[(k, g, m)] = np.array([1.0])
    cells[("weave_excess", "sc")] = np.array([0.0])
    cells[("completed", "no_sc")] = cells[("completed", "sc")] = np.array([1.0])
    return cells


def test_residuals_vanish_on_the_papers_own_table():
    cells = {(k, c): np.array([m]) for k, cols in study.PAPER_TABLE_II.items() for c, (m, _) in cols.items()}
    _meet_every_finding(cells)
    r = calibrate.residuals(cells, study.PAPER_TABLE_II)
    np.testing.assert_allclose(r, 0.0, atol=1e-12)
    cells[("Ci", "STW", "sc")] = np.array([0.6])          # ratio 0.6: 0.1 over the halving
    cells[("Ci", "STN")] = np.array([3.0 + 0.8])          # two SEs (0.4) over the paper
    cells[("Cm", "STW")] = np.array([0.1 + 0.1])          # SE 0.0 floored at 0.05: two floors over
    cells[("weave_excess", "sc")] = np.array([0.02, 0.04])  # populations' riders 0.03 m/s over on average
    cells[("completed", "sc")] = np.array([0.95])           # 5 % unfinished
    cells[("Tc", "sc")] = np.array([25.9 * 1.13])           # 13 % slower: 3 % beyond the 10 %
    r = dict(zip(calibrate.residual_names(), calibrate.residuals(cells, study.PAPER_TABLE_II)))
    assert r["halving STW"] == pytest.approx(0.1 / calibrate.HALVING_SCALE)
    assert r["Ci STN"] == pytest.approx(2.0)
    assert r["Cm STW"] == pytest.approx(2.0)
    assert r["weave sc"] == pytest.approx(0.03 / calibrate.WEAVE_SCALE)
    assert r["unfinished sc"] == pytest.approx(5.0) and r["unfinished no_sc"] == 0.0
    assert r["tc change"] == pytest.approx(3.0)


class _LinearSim:
    """Cells linear in the constants, with a known truth: the fit must land on it."""

    def __init__(self, cfg, A, b):
        self.cfg, self.A, self.b, self.trials = cfg, A, b, 0

    def cells(self, thetas):
        out = []
        names = calibrate.residual_names()
        for th in np.atleast_2d(thetas):
            y = self.A @ th + self.b
            cells = {}
            for i, (k, c) in enumerate(study.CELLS):
                cells[(k, c)] = np.array([y[i]])
            _meet_every_finding(cells)
            out.append(cells)
        assert len(names) == len(study.CELLS) + 12
        self.last = out
        return out

    def bootstrap_cells(self, candidate=0, n_boot=3):
        return [self.last[candidate]] * n_boot   # no simulated riders: no draw to redo



def test_levenberg_marquardt_recovers_a_linear_truth_and_its_covariance():
    names = ("preferred_speed", "room_time", "anticipation")
    cfg = calibrate.CalibrateConfig(names=names, iterations=4, step=0.05)
    rng = np.random.default_rng(0)
    A = rng.normal(size=(len(study.CELLS), 3)) * 5.0
    truth = np.array([0.62, 0.11, 0.55])
    paper = {k: dict(v) for k, v in study.PAPER_TABLE_II.items()}
    y_true = A @ truth
    b = np.array([paper[k][c][0] for k, c in study.CELLS]) - y_true   # the paper's table at the truth
    sim = _LinearSim(cfg, A, b)
    f = calibrate.fit_many(sim, [calibrate.Problem(paper)], [np.array([0.7, 0.09, 0.7])], cfg.iterations,
                           progress=False)[0]
    theta, J, history = f.theta, f.J, f.history
    np.testing.assert_allclose(theta, truth, atol=1e-6)
    assert history[-1]["cost"] < 1e-10
    se = np.array([max(paper[k][c][1], calibrate.SE_FLOOR) for k, c in study.CELLS])
    J_true = A / se[:, None]
    np.testing.assert_allclose(J[:len(study.CELLS)], J_true, rtol=1e-6, atol=1e-6)
    cov = calibrate.covariance(J, names)
    lo = np.array([calibration.CONSTANTS[n].lo for n in names])
    hi = np.array([calibration.CONSTANTS[n].hi for n in names])
    expect = np.linalg.inv(J_true.T @ J_true + np.diag(12.0 / (hi - lo) ** 2))
    np.testing.assert_allclose(cov, expect, rtol=1e-5)


def test_residual_noise_is_the_stratified_variance_of_a_mean_over_riders():
    """One population, 10 + 10 riders, one trial: abu riders touch 0, 0.1, ..., 0.9 boxes in
    every trial, mwcu riders 0.5. The mean over riders of the Ct cells then varies, over draws
    of riders within each group, by (10/20)^2 var_abu / 10 with var_abu = 0.0825 (the
    population variance of 0, 0.1, ..., 0.9): 0.0020625, so the residual of 'Ct no_sc' (SE 0.1)
    has variance 0.20625 and the Tc residuals (every rider alike) none."""
    cfg = calibrate.CalibrateConfig(names=("room_time",), populations=1, riders=10, trials=1)
    sim = calibrate.Simulator.__new__(calibrate.Simulator)
    sim.cfg, sim.groups = cfg, [0] * 10 + [1] * 10
    per_rider = len(study.COURSE_CODES) * len(study.MODES)
    ct = np.repeat(np.r_[np.arange(10) * 0.1, np.full(10, 0.5)], per_rider)
    ones = np.ones_like(ct)
    sim.raw = {k: v[None] for k, v in
               {"Tc": 30 * ones, "Ct": ct, "Cm": 0 * ones, "Ci": ct, "completed": ones, "weave": 0 * ones}.items()}
    noise = calibrate.residual_noise(calibrate.Problem(study.PAPER_TABLE_II, None, False),
                                     sim.bootstrap_cells(0, n_boot=1000))
    names = calibrate.residual_names(findings=False)
    i = names.index("Ct no_sc")
    assert noise[i, i] == pytest.approx(0.20625, rel=0.15)   # 1,000 draws: the variance to about 4.5 %
    assert noise[names.index("Tc no_sc"), names.index("Tc no_sc")] == pytest.approx(0.0, abs=1e-12)


def test_sandwich_covariance_matches_the_spread_of_a_linear_fit():
    """Linear cells y = J theta observed with unit paper noise plus simulation noise of a
    known covariance S, the prior's centre drawn from the prior: the spread over 20,000 draws
    of the regularised least-squares estimate is covariance(J, names, S), and without S the Gauss-Newton form is narrower."""
    names = ("preferred_speed", "room_time", "anticipation")
    rng = np.random.default_rng(3)
    J = rng.normal(size=(12, 3)) * 4.0
    B = rng.normal(size=(12, 12)) * 0.5
    S = B @ B.T
    lam = calibrate.prior_precision(names)
    H_inv = np.linalg.inv(J.T @ J + lam)
    e = rng.normal(size=(20000, 12)) + rng.normal(size=(20000, 12)) @ np.linalg.cholesky(S).T
    u = rng.normal(size=(20000, 3)) / np.sqrt(np.diag(lam))   # the prior's centre, one draw of the prior
    est = (e @ J + u @ lam) @ H_inv          # theta_hat - theta for each draw
    emp = np.cov(est, rowvar=False)
    cov = calibrate.covariance(J, names, S)
    np.testing.assert_allclose(np.sqrt(np.diag(cov)), np.sqrt(np.diag(emp)), rtol=0.03)
    assert np.all(np.diag(calibrate.covariance(J, names)) < np.diag(cov))


def test_leave_one_course_out_fits_each_course_from_the_range_centres():
    """Four fits in lockstep, each on three courses' own cells of a linear truth, from the
    centre of every range: each lands on the truth, so each left-out course is predicted at
    the paper's value."""
    names = ("preferred_speed", "room_time", "anticipation")
    cfg = calibrate.CalibrateConfig(names=names, step=0.05)
    rng = np.random.default_rng(2)
    A = rng.normal(size=(len(study.CELLS), 3)) * 5.0
    truth = np.array([0.62, 0.11, 0.55])
    paper = {k: dict(v) for k, v in study.PAPER_TABLE_II.items()}
    b = np.array([paper[k][c][0] for k, c in study.CELLS]) - A @ truth
    out = calibrate.loco(_LinearSim(cfg, A, b), paper, names, iterations=4, progress=False)
    assert list(out) == list(study.COURSE_CODES)
    for code, e in out.items():
        np.testing.assert_allclose([e["theta"][n] for n in names], truth, atol=1e-6)
        for k in ("Ci", "Tc"):
            assert e[k]["predicted"] == pytest.approx(paper[k][code][0], abs=1e-4)
            assert e[k]["low"] < e[k]["predicted"] < e[k]["high"] and e[k]["within_2se"]
    assert out["STW"]["cost_on_three_courses"] < 1e-10


@pytest.mark.slow
def test_calibrate_quick_recovers_constants_from_a_table_it_produced(tmp_path):
    """From a table the simulator produced at known constants, with noise at the paper's SEs,
    ``calibrate --quick`` recovers the constants it reports as identified within their 95 %
    intervals. The intervals carry the draw of simulated riders as well as the table's noise;
    the fit sees the riders that made the table, so here they are if anything wide."""
    cfg = calibrate.CalibrateConfig.quick()
    calibration.use()
    start = calibration.active().values
    truth = calibration.as_vector(start, cfg.names) + np.array([0.04, 0.08, 0.01])   # preferred_speed, anticipation, room_time
    sim = calibrate.Simulator(cfg, start, __import__("pure_jax").params.defaults(), progress=False)
    cells = sim.cells(truth[None])[0]
    rng = np.random.default_rng(1)
    table = {}
    for k, cols in study.PAPER_TABLE_II.items():
        table[k] = {}
        for c, (_, se) in cols.items():
            m = float(np.mean(cells[(k, c)]))
            table[k][c] = [m + float(rng.normal()) * se, se]
    target = tmp_path / "target.yaml"
    target.write_text(yaml.safe_dump(table), encoding="utf-8")
    out = tmp_path / "fit.yaml"
    from pure_jax import cli   # in this process: the fit reuses the programs compiled above
    args = cli.build_parser().parse_args(["calibrate", "--quick", "--no-progress", "--target", str(target),
                                          "--out", str(out)])
    assert calibrate.main(args) == 0
    doc = yaml.safe_load(out.read_text(encoding="utf-8"))
    assert doc["identified"], "no constant identified"
    for name in doc["identified"]:
        c = doc["constants"][name]
        t = truth[list(cfg.names).index(name)]
        assert abs(c["value"] - t) <= 1.96 * c["sd"] + 1e-6, (name, c["value"], c["sd"], t)
    assert os.path.exists(tmp_path / "fit_cells.png")
    calibration.load(str(out))   # the fit's file is a calibration any command loads


# ---------------------------------------------------------------- the weave measure
def test_lateral_amplitude_of_known_signals():
    from optimise.weave import lateral_amplitude
    hz = 20.0
    t = np.arange(0, 30, 1 / hz)
    for f in (1.0, 2.0):
        v = np.stack([np.full_like(t, 0.5), 0.2 * np.sin(2 * np.pi * f * t)], 1)
        assert lateral_amplitude(v, len(t), hz) == pytest.approx(0.2, rel=0.05)
    # a slow steering correction (0.1 Hz) and a turn at constant speed are not a weave
    v = np.stack([np.full_like(t, 0.5), 0.2 * np.sin(2 * np.pi * 0.1 * t)], 1)
    assert lateral_amplitude(v, len(t), hz) < 0.02
    yaw = 0.3 * t
    v = 0.5 * np.stack([np.cos(yaw), np.sin(yaw)], 1)
    assert lateral_amplitude(v, len(t), hz) < 0.01
    # only the trial's own samples count
    v = np.stack([np.full_like(t, 0.5), np.where(t < 15, 0.0, 0.3 * np.sin(2 * np.pi * t))], 1)
    assert lateral_amplitude(v, int(15 * hz), hz) < 1e-6


def test_randomise_flag_reaches_the_calibration(tmp_path):
    """``--randomise-calibration`` on tune and evaluate asks the calibration for per-rider draws:
    a file without a covariance is refused before any work."""
    doc = _shipped_doc()
    doc.pop("fitted", None)
    doc.pop("covariance", None)
    path = _write(tmp_path, doc)
    for argv in (["evaluate", "--json", str(tmp_path / "e.json")], ["tune", "--out", str(tmp_path / "t")]):
        p = subprocess.run([sys.executable, "-m", "pure_jax.cli", *argv, "--calibration", path,
                            "--randomise-calibration"], capture_output=True, text=True, timeout=120)
        assert p.returncode == 2, p.stderr
        assert p.stderr.strip().splitlines() == [
            f"pure-jax: error: {path}: fitted: --randomise-calibration needs a file with fitted constants and their "
            "covariance"]
    assert calibration.load(calibration.SHIPPED).fitted, "the shipped file carries a covariance to draw from"


def test_calibration_sweep_reads_changes_and_refuses_unknown_constants():
    from pure_jax.bench.calibration_sweep import parse_change
    assert parse_change("room_time=0.1,jitter=0.4") == {"room_time": 0.1, "jitter": 0.4}
    with pytest.raises(InputError, match="room_tim"):
        parse_change("room_tim=0.1")
    with pytest.raises(InputError):
        parse_change("room_time")


def test_leave_one_course_out_goes_on_from_a_files_own_fits_of_the_same_problem():
    """A file's leave-one-out fits are resumed only when they fitted the same constants (or some
    of them: a new one from its range centre), from the range centres, to the same target; with
    no further iteration each stays where the file left it, and the iterations of both runs are
    counted."""
    names = ("preferred_speed", "room_time", "anticipation")
    label = "the paper's Table II and text findings"
    points = {c: {n: 0.5 + 0.01 * i + 0.1 * j for j, n in enumerate(names)}
              for i, c in enumerate(study.COURSE_CODES)}
    doc = {"target": label, "leave_one_course_out": {
        c: {"theta": points[c], "start": calibrate.LOCO_START, "iterations": 2} for c in study.COURSE_CODES}}
    resume = calibrate.loco_resume(doc, names, label)
    assert sorted(resume) == sorted(study.COURSE_CODES)
    assert calibrate.loco_resume(doc, names, "my table") == {}
    assert calibrate.loco_resume(doc, names[:2], label) == {}   # the file's fits held a constant not fitted now
    more = calibrate.loco_resume(doc, names + ("lateral_gain",), label)   # a constant new to the fits: its centre
    lo, hi = calibration.CONSTANTS["lateral_gain"].lo, calibration.CONSTANTS["lateral_gain"].hi
    for c in study.COURSE_CODES:
        np.testing.assert_allclose(more[c][0], [points[c][n] for n in names] + [0.5 * (lo + hi)])
    assert calibrate.loco_resume({"target": label}, names, label) == {}
    part = dict(doc, leave_one_course_out={c: doc["leave_one_course_out"][c] for c in study.COURSE_CODES[:3]})
    assert calibrate.loco_resume(part, names, label) == {}

    cfg = calibrate.CalibrateConfig(names=names, step=0.05)
    rng = np.random.default_rng(3)
    A = rng.normal(size=(len(study.CELLS), 3)) * 5.0
    paper = {k: dict(v) for k, v in study.PAPER_TABLE_II.items()}
    b = np.array([paper[k][c][0] for k, c in study.CELLS]) - A @ np.array([0.62, 0.11, 0.55])
    out = calibrate.loco(_LinearSim(cfg, A, b), paper, names, iterations=0, progress=False, resume=resume)
    for c, e in out.items():
        assert e["theta"] == pytest.approx(points[c], abs=1e-12)
        assert e["iterations"] == 2 and e["start"] == calibrate.LOCO_START
