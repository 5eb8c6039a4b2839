"""The jump diagnostic names the field that parts first by a 30-fold growth (synthetic records)."""
import numpy as np

from pure_jax.bench import gradient_jumps as gj


def _diffs(n=12, **fields):
    out = {k: np.zeros(n) for k in (".phys.qd", ".ctrl.old", ".ranges", ".rider.seen_dist", ".rider.target_speed",
                                    ".progress", ".rider.progress", ".acc.lag")}
    for name, (start, value) in fields.items():
        key = "." + name.replace("__", ".")
        out[key] = np.where(np.arange(n) >= start, value, 0.0)
    return out


def test_a_jump_of_the_box_ahead_is_named_at_its_period():
    d = _diffs(ctrl__old=(2, 1e-8), rider__seen_dist=(5, 1.0), rider__target_speed=(5, 0.3))
    period, label, top = gj.cause(d)
    assert period == 5 and label.startswith("the rider's box ahead") and top[0] == (".rider.seen_dist", 1.0)


def test_a_small_first_difference_is_not_blamed_for_the_growth_after_it():
    # a float32 rounding at period 1 (3e-7), the rider's speed switching at period 7 (0.2)
    d = _diffs(ctrl__old=(1, 3e-7), phys__qd=(1, 2e-7), rider__target_speed=(7, 0.2))
    period, label, _ = gj.cause(d)
    assert period == 7 and label.startswith("the rider's speed decision")


def test_a_scan_edge_counts_only_above_its_threshold_and_the_objective_alone_is_none():
    d = _diffs(ranges=(3, 0.08), ctrl__old=(3, 1e-4))
    assert gj.cause(d)[:2] == (3, "a scan beam across a box's edge")
    d = _diffs(ranges=(3, 2e-7), ctrl__old=(3, 1e-4))       # a range rounding: the command's field is named
    assert gj.cause(d)[:2] == (3, "other: .ctrl.old")
    assert gj.cause(_diffs(acc__lag=(4, 3e-5)))[:2] == (-1, "none (the objective's own accumulator)")
