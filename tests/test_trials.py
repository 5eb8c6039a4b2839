"""Summaries of trials (formats.md): means per trial, Tc over completed trials only,
diverged trials counted and left out of every mean, falls counted as failures."""
import numpy as np

from optimise import trials


def _results(**over):
    base = dict(Ci=[1.0, 3.0, 9.0, 100.0], Ct=[1, 0, 0, 50], Cm=[0, 1, 0, 0], failures=[0, 0, 1, 0],
                completed=[1, 1, 0, 1], Tc=[20.0, 30.0, np.nan, 1.0], fell=[0, 0, 1, 0], diverged=[0, 0, 0, 1],
                intrusiveness=[0.1, 0.2, 0.3, 9.0], oscillation=[0, 0, 0, 0], lean_effort=[0, 0, 0, 0],
                lean_reversals_per_s=[0, 0, 0, 0], alarm_fraction=[0, 0, 0, 0])
    base.update(over)
    return {k: np.asarray(v, float) for k, v in base.items()}


def test_summary_by_hand():
    s = trials.summarise(_results())
    # trial 4 diverged: out of every mean, counted once.
    assert s["diverged"] == 1 and s["trials"] == 4 and s["fell"] == 1
    assert s["Ci"] == (1 + 3 + 9) / 3
    assert s["Ct"] == 1 / 3 and s["Cm"] == 1 / 3 and s["failures"] == 1 / 3
    assert s["completed"] == 2 / 3
    assert s["Tc"] == 25.0  # over the two completed trials only
    assert np.isclose(s["intrusiveness"], 0.2)


def test_mask_and_by_rider():
    r = _results()
    m = np.array([True, True, False, False])
    assert trials.summarise(r, m)["Ci"] == 2.0
    rider = np.array([0, 0, 1, 1])
    s = trials.summarise_by_rider(r, rider, np.ones(4, bool))
    # rider 0: Ci mean 2; rider 1: only trial 3 (9). Mean 5.5, SE = std([2, 9], ddof=1)/sqrt(2) = 3.5.
    assert s["riders"] == 2 and s["Ci"] == 5.5 and np.isclose(s["Ci_se"], 3.5)
    # Tc: rider 0 mean 25, rider 1 none completed -> left out.
    assert s["Tc"] == 25.0


def test_trial_table_and_keys_pair_modes():
    t = trials.trial_table(2, 3, 2, (0, 3))
    assert len(t.rider) == 24
    keys = trials.trial_keys(0, t)
    import jax
    data = np.asarray(jax.random.key_data(keys))
    # The two modes of one (rider, course, trial) share a key: common random numbers.
    for i in range(0, 24, 2):
        assert t.mode[i] == 0 and t.mode[i + 1] == 3
        np.testing.assert_array_equal(data[i], data[i + 1])
    assert not np.array_equal(data[0], data[2])
