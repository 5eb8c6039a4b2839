"""The closed loop against its reference figures, within stated bounds.

A fixed small batch (tests/shared_runs.py: 3 riders x st_narrow, zz_wide x no shared control,
shared control; 12 trials of 6 s, seed 5, the node's defaults) runs the exact loop with its
trajectory recorded once per scan period. The reference is tests/data/loop_reference.json,
written by ``python tests/scripts/loop_reference.py``: there is no independent source for
the closed loop's numbers (the rider, the physics and the collision accounting are this
package's models), so the file is that script's output on the code it was generated with.
A deliberate change of a model changes them: rerun the script and commit the file with it.

The bounds below sit between two measured effects on this batch: a change of eta by 1e-6
(relative) moved positions by at most 1e-6 m and velocities by 7e-6 m/s, and each metric by
at most 1.2e-6; a change of eta by 1 % moved positions by 5.6e-4 m, velocities by 8.1e-4 m/s,
intrusiveness by 1.9e-4, progress by 4.6e-4 m. So float rounding (a reordered sum, another
kernel) stays within them and a 1 % change of a tuned parameter does not:
:func:`test_a_one_percent_change_of_eta_breaks_the_bounds` runs eta x 1.01 and asserts it.
"""
import importlib.util
import json
import os

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location("loop_reference", os.path.join(HERE, "scripts", "loop_reference.py"))
loop_reference = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(loop_reference)

#: Largest absolute difference allowed from the reference, per figure (units of the figure).
BOUNDS = {
    "pos": 1e-4,                  # m, every trial at every scan period
    "vel": 2e-4,                  # m/s
    # counts: equal
    "Ci": 0.0, "Ct": 0.0, "Cm": 0.0, "failures": 0.0, "completed": 0.0, "fell": 0.0, "diverged": 0.0,
    "alarm_fraction": 1e-6,       # the same ticks (one tick is 1/1200 of a 6 s trial)
    "lean_reversals_per_s": 1e-6,  # the same reversals
    "intrusiveness": 3e-5,
    "oscillation": 3e-5,          # 1/s
    "lean_effort": 5e-6,
    "soft_penetration": 1e-5,     # m s
    "progress": 1e-4,             # m
    "min_clearance": 3e-5,        # m
    "peak_speed": 3e-5,           # m/s
    "lag": 1e-5,                  # s
    "sim_time": 1e-4,             # s
}


def load_reference():
    with open(loop_reference.PATH) as f:
        ref = json.load(f)
    return {k: np.asarray(v, np.float64) for k, v in ref.items() if k != "about"}


def violations(run, ref):
    """{figure: largest difference} of the figures beyond their bound (NaN and inf must match)."""
    out = {}
    for k, bound in BOUNDS.items():
        a, b = np.asarray(run[k], np.float64), ref[k]
        same = (a == b) | (np.isnan(a) & np.isnan(b))
        err = np.where(same, 0.0, np.abs(a - b))
        err = np.where(np.isnan(err), np.inf, err)
        if np.max(err) > bound:
            out[k] = float(np.max(err))
    return out


@pytest.fixture(scope="module")
def reference():
    ref = load_reference()
    assert set(BOUNDS) <= set(ref) and ref["pos"].shape[0] == 12
    return ref


@pytest.fixture(scope="module")
def run():
    return loop_reference.loop_run()


def test_the_loop_is_within_the_bounds_of_its_reference(run, reference):
    assert violations(run, reference) == {}
    # the batch exercises the loop: everyone moves, shared control changes the command and
    # sounds the alarm, and some trial passes within 3 cm of a box (the shipped riders touch
    # none in these 6 s; the collision classes have their own tests, test_world_collisions.py)
    sc = reference["mode"] == 3
    assert np.all(run["progress"] > 0.3)
    assert np.all(run["intrusiveness"][sc] > 1e-4) and np.any(run["alarm_fraction"][sc] > 0)
    assert np.min(run["min_clearance"]) < 0.03


def test_a_one_percent_change_of_eta_breaks_the_bounds(run, reference):
    bumped = loop_reference.loop_run(1.01)
    broken = violations(bumped, reference)
    for k in ("pos", "vel", "intrusiveness", "progress", "peak_speed", "lean_effort"):
        assert k in broken, (k, broken)
    # onboard.md: without shared control (mode 0) the output is usr, whatever eta
    no_sc = reference["mode"] == 0
    for k in BOUNDS:
        np.testing.assert_array_equal(bumped[k][no_sc], run[k][no_sc], err_msg=k)
