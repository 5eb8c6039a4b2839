"""The cluster bootstrap (optimise/stats.py) and the claims built on it (optimise/compare.py),
checked on synthetic data with known answers and against scipy.stats.bootstrap."""
import numpy as np
import pytest
from scipy import stats as sps

from optimise import compare, stats


def _clustered(rng, n_riders=30, per_rider=4, mu=2.0, rider_sd=1.0, noise_sd=1.0):
    """Trials whose riders differ (a rider effect shared by all their trials)."""
    effect = rng.normal(0.0, rider_sd, n_riders)
    rider = np.repeat(np.arange(n_riders), per_rider)
    x = mu + effect[rider] + rng.normal(0.0, noise_sd, len(rider))
    return x, rider


def test_interval_covers_the_known_mean_about_95_percent_of_the_time():
    rng = np.random.default_rng(1)
    hits = 0
    for rep in range(200):
        x, rider = _clustered(rng)
        iv = stats.mean(x, rider, seed=rep, n_boot=1000)
        hits += iv.low <= 2.0 <= iv.high
    assert 0.90 <= hits / 200 <= 0.99


def test_resampling_single_trials_ignores_the_clusters_and_undercovers():
    """Treating clustered trials as independent (each trial its own cluster) gives intervals
    too narrow: the coverage falls well below 95 %, which is why riders are the unit."""
    rng = np.random.default_rng(2)
    hits = 0
    for rep in range(200):
        x, rider = _clustered(rng, rider_sd=1.5, noise_sd=0.5)
        iv = stats.mean(x, np.arange(len(x)), seed=rep, n_boot=500)
        hits += iv.low <= 2.0 <= iv.high
    assert hits / 200 < 0.85


def test_agrees_with_scipy_bootstrap_over_riders():
    rng = np.random.default_rng(3)
    x, rider = _clustered(rng, n_riders=40, per_rider=3)
    sums = np.bincount(rider, weights=x)
    counts = np.bincount(rider).astype(float)
    ref = sps.bootstrap((sums, counts), lambda s, c, axis=-1: s.sum(axis) / c.sum(axis), paired=True,
                        vectorized=True, method="percentile", n_resamples=20000, random_state=0,
                        confidence_level=0.95).confidence_interval
    iv = stats.mean(x, rider, n_boot=20000)
    width = ref.high - ref.low
    assert iv.mean == pytest.approx(x.mean(), rel=1e-12)
    assert abs(iv.low - ref.low) < 0.03 * width
    assert abs(iv.high - ref.high) < 0.03 * width


def test_agrees_with_scipy_bootstrap_on_independent_trials():
    rng = np.random.default_rng(4)
    x = rng.exponential(1.5, 300)
    ref = sps.bootstrap((x,), np.mean, method="percentile", n_resamples=20000, random_state=0).confidence_interval
    iv = stats.mean(x, np.arange(len(x)), n_boot=20000)
    width = ref.high - ref.low
    assert abs(iv.low - ref.low) < 0.03 * width and abs(iv.high - ref.high) < 0.03 * width


def test_paired_difference_is_tighter_than_unpaired_on_the_same_trials():
    """Two parameter sets on the same riders and noise: what they share cancels in the pair."""
    rng = np.random.default_rng(5)
    x, rider = _clustered(rng, n_riders=40, per_rider=4, rider_sd=1.0, noise_sd=1.0)
    a = x
    b = x - 0.3 + rng.normal(0.0, 0.2, len(x))    # the same trial, a small effect and a little own noise
    d, rel = stats.paired_difference(a, b, rider)
    assert d.mean == pytest.approx(np.mean(b - a))
    assert rel.mean == pytest.approx(b.mean() / a.mean() - 1.0)
    ia, ib = stats.mean(a, rider, seed=1), stats.mean(b, rider, seed=2)
    unpaired_half = np.hypot((ia.high - ia.low) / 2, (ib.high - ib.low) / 2)
    assert (d.high - d.low) / 2 < 0.5 * unpaired_half
    assert d.below_zero() and rel.below_zero()


def test_mask_and_nonfinite_values_are_left_out():
    x = np.array([1.0, 2.0, np.nan, 4.0, 100.0])
    rider = np.array([0, 0, 1, 1, 2])
    iv = stats.mean(x, rider, mask=np.array([True, True, True, True, False]))
    assert iv.mean == pytest.approx(7.0 / 3.0)
    assert (iv.n_trials, iv.n_riders) == (3, 2)


def test_one_rider_has_no_interval():
    iv = stats.mean(np.array([1.0, 2.0, 3.0]), np.zeros(3, int))
    assert iv.mean == pytest.approx(2.0) and np.isnan(iv.low) and np.isnan(iv.high)


def test_cvar_is_the_mean_of_the_worst_fifth():
    assert stats.cvar(np.arange(10.0)) == pytest.approx(8.5)       # worst 2 of 10: 9 and 8
    assert stats.cvar(np.array([3.0, 1.0])) == pytest.approx(3.0)   # at least one rider


def _res(ci, tc, completed=None, diverged=None):
    n = len(ci)
    return {"Ci": np.asarray(ci, float), "Ct": np.asarray(ci, float), "Cm": np.zeros(n), "failures": np.zeros(n),
            "Tc": np.asarray(tc, float), "completed": np.ones(n) if completed is None else np.asarray(completed, float),
            "intrusiveness": np.zeros(n), "fell": np.zeros(n),
            "diverged": np.zeros(n) if diverged is None else np.asarray(diverged, float)}


def _comparison(rng, effect_a, effect_b):
    """Two blocks of 40 riders x 3 trials; block b's change is ``effect_b``."""
    n = 240
    rider = np.repeat(np.arange(80), 3)
    block = np.where(rider < 40, 0, 1)
    base = rng.poisson(2.0, n).astype(float)
    eff = np.where(block == 0, effect_a, effect_b)
    tuned = np.maximum(base + eff + rng.normal(0, 0.3, n), 0.0)
    tc = 30 + rng.normal(0, 1, n)
    no_sc = base + 3.0
    results = {"no_sc": _res(no_sc, tc), "defaults": _res(base, tc), "tuned": _res(tuned, tc + 0.01 * rng.normal(size=n))}
    masks = compare.block_masks(block, ["wide", "narrow"])
    return compare.compare_sets(results, rider, masks, "defaults", ["tuned"], no_sc="no_sc")


def test_claims_name_a_block_worse_beyond_its_interval():
    comp = _comparison(np.random.default_rng(6), effect_a=-1.5, effect_b=+1.0)
    lines = compare.claims(comp, "defaults", "tuned")
    assert any(l.startswith("WORSE on narrow: Ci") for l in lines)
    assert not any(l.startswith("WORSE on wide") for l in lines)


def test_no_improvement_is_claimed_when_the_interval_spans_zero():
    comp = _comparison(np.random.default_rng(7), effect_a=0.0, effect_b=0.0)
    ch = comp["pooled"]["vs_defaults"]["tuned"]["Ci"]["change"]
    assert ch["low"] < 0 < ch["high"]
    pooled = [l for l in compare.claims(comp, "defaults", "tuned") if l.startswith("pooled: Ci")]
    assert pooled and pooled[0].endswith("no clear change")


def test_shared_control_that_collides_more_than_none_is_named():
    rng = np.random.default_rng(8)
    rider = np.repeat(np.arange(30), 2)
    tc = np.full(60, 30.0)
    ci_sc = rng.poisson(3.0, 60).astype(float) + 2.0
    results = {"no_sc": _res(ci_sc - 2.0 - rng.uniform(0, 0.5, 60), tc), "defaults": _res(ci_sc, tc),
               "tuned": _res(ci_sc, tc)}
    comp = compare.compare_sets(results, rider, compare.block_masks(np.zeros(60, int), ["hall"]), "defaults",
                                ["tuned"], no_sc="no_sc")
    lines = compare.claims(comp, "defaults", "tuned")
    assert any("COLLIDES MORE THAN NO SHARED CONTROL on hall: defaults" in l for l in lines)


def test_paired_tc_uses_trials_both_finished_and_drops_diverged():
    a = _res([1, 1, 1, 1], [10, 20, 30, 40], completed=[1, 1, 0, 1], diverged=[0, 0, 0, 1])
    b = _res([0, 0, 0, 0], [11, 22, 33, 44])
    p = compare.paired(a, b, np.array([0, 0, 1, 1]))
    assert p["Tc"]["change"]["mean"] == pytest.approx(1.5)       # trials 0 and 1 only
    assert p["Tc"]["change"]["n_trials"] == 2
    assert p["Ci"]["change"]["mean"] == pytest.approx(-1.0) and p["Ci"]["change"]["n_trials"] == 3


def test_paired_cvar_is_the_worst_fifths_mean_and_its_change():
    rng = np.random.default_rng(9)
    rider = np.repeat(np.arange(50), 2)
    a = rng.gamma(2.0, 1.0, 100)
    b = a * 0.5
    per_a = np.array([a[rider == r].mean() for r in range(50)])
    value, change = stats.paired_cvar(a, b, rider)
    assert value.mean == pytest.approx(np.sort(per_a)[-10:].mean() * 0.5)
    assert change.mean == pytest.approx(-0.5 * np.sort(per_a)[-10:].mean())
    assert change.below_zero() and value.n_riders == 50
    w = stats.cvar_weights(per_a)
    assert w.sum() == pytest.approx(1.0) and np.count_nonzero(w) == 10
