"""What tuning minimises: collisions first, without slowing the rider, gently.

Per trial (shared control on), against the same trial without shared control
(same rider, course and noise key; mode 0 does not depend on the tuned
parameters, so its figures are computed once):

``J = w_ci * Ci + w_time * slowdown + w_intrusion * intrusiveness
      + w_oscillation * oscillation + w_effort * lean_effort``

- ``slowdown = max(Tc / Tc_ref - 1, 0)`` for a completed trial (the study's
  promise: no slower), 1 for a trial that did not finish.
- ``intrusiveness``: mean |vel_cmd - usr| / M, how much the controller changed
  the rider's command (the paper's case for a passive field).
- ``oscillation``: mean rate of change of the command (1/s), a jittery feel.
- ``lean_effort``: mean torso torque over the rider's strength (corrective work).

The smooth objective used for gradients replaces the piecewise-constant terms:
``Ci -> ci_per_penetration * soft_penetration`` (the integral of a soft
penetration penalty) and ``slowdown -> lag / lag_ref - 1`` where ``lag`` is the
integral over time of the route fraction still to go, extended to the horizon
for a trial that ended early without finishing.
"""
from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp
import numpy as np


class Weights(NamedTuple):
    ci: float = 1.0
    time: float = 15.0
    intrusion: float = 0.5
    oscillation: float = 0.02
    effort: float = 0.5
    ci_per_penetration: float = 20.0  # Ci-equivalents per metre-second of soft penetration


#: Per-group defaults. Manual wheelchair users asked for responsiveness (half chose no
#: shared control on the easier course): a slightly larger oscillation weight. Able-bodied
#: riders preferred safety (haptic plus alarm): collisions dominate.
#: The time weight prices a 5 % slowdown (against the same trial without shared control)
#: at 0.15 to 0.25 Ci, and a trial that never finishes at 3 to 5 touches: a rider who
#: cannot finish is not safe, but a field that trades a touch for a few percent of time
#: is what riders accepted in the study (shared control cut Ci by more than half at
#: equal Tc). The weights are a statement of what each group asked for, not a fit: every
#: run records them in its provenance, ``--weights`` changes them, and the validation set
#: (never the test set) decides between the files they produce.
GROUP_WEIGHTS = {
    "abu": Weights(ci=1.0, time=5.0, intrusion=0.3, oscillation=0.02, effort=0.3),
    "mwcu": Weights(ci=1.0, time=5.0, intrusion=0.3, oscillation=0.03, effort=0.3),
    "all": Weights(ci=1.0, time=3.0, intrusion=0.3, oscillation=0.02, effort=0.3),
}


def parse_weights(text: str, base: Weights, source: str = "--weights") -> Weights:
    """``"time=3,ci=2"`` over ``base``; names and values checked (InputError names the bad one)."""
    from pure_jax.errors import InputError
    out = base._asdict()
    for item in filter(None, (s.strip() for s in text.split(","))):
        name, eq, value = item.partition("=")
        name = name.strip()
        if not eq or name not in out:
            raise InputError(source, name or item, f"expected NAME=VALUE with NAME one of {', '.join(out)}")
        try:
            v = float(value)
        except ValueError:
            raise InputError(source, name, f"not a number: {value.strip()!r}") from None
        if not np.isfinite(v) or v < 0:
            raise InputError(source, name, f"must be a finite number >= 0, got {value.strip()}")
        out[name] = v
    return Weights(**out)


class Reference(NamedTuple):
    """Per-trial figures without shared control (the comparison point)."""

    Tc: object   # s, NaN where the trial did not finish (then the course's median is used)
    lag: object  # s


def make_reference(no_sc: dict, course_index: np.ndarray) -> Reference:
    tc = np.asarray(no_sc["Tc"], np.float64).copy()
    for c in np.unique(course_index):
        m = course_index == c
        fill = np.nanmedian(tc[m]) if np.isfinite(tc[m]).any() else 60.0
        tc[m & ~np.isfinite(tc)] = fill
    return Reference(Tc=jnp.asarray(tc, jnp.float32), lag=jnp.asarray(full_lag(no_sc), jnp.float32))


def full_lag(res, max_seconds: float = 60.0):
    """lag extended to the horizon for trials that ended without finishing (a crash is not fast)."""
    frac_left = 1.0 - res["progress"] / jnp.maximum(res["route_length"], 1e-3)
    not_done = 1.0 - res["completed"]
    return res["lag"] + not_done * frac_left * (max_seconds - res["sim_time"])


def exact_terms(res, ref: Reference) -> dict:
    completed = res["completed"] > 0
    tc = jnp.where(completed, res["Tc"], ref.Tc)
    slowdown = jnp.where(completed, jnp.maximum(tc / ref.Tc - 1.0, 0.0), 1.0)
    return {"ci": res["Ci"], "time": slowdown, "intrusion": res["intrusiveness"],
            "oscillation": res["oscillation"], "effort": res["lean_effort"]}


def smooth_terms(res, ref: Reference, w: Weights, max_seconds: float = 60.0) -> dict:
    lag = full_lag(res, max_seconds)
    return {"ci": w.ci_per_penetration * res["soft_penetration"], "time": jnp.maximum(lag / ref.lag - 1.0, -0.2),
            "intrusion": res["intrusiveness"], "oscillation": res["oscillation"], "effort": res["lean_effort"]}


def per_trial(terms: dict, w: Weights, valid):
    """(each trial's weighted sum, 0 where it diverged; each trial's validity as 1.0 or 0.0):
    the terms of :func:`combine`'s mean, which the tuner adds up on the host in trial order, so
    the sum is the same however the trials were split between devices and processes."""
    total = (w.ci * terms["ci"] + w.time * terms["time"] + w.intrusion * terms["intrusion"]
             + w.oscillation * terms["oscillation"] + w.effort * terms["effort"])
    valid = jnp.asarray(valid, jnp.float32)
    return jnp.where(valid > 0, total, 0.0), valid


def combine_sums(terms: dict, w: Weights, valid):
    """(sum of the weighted sum over the valid (non-diverged) trials, their count)."""
    total, valid = per_trial(terms, w, valid)
    return jnp.sum(total), jnp.sum(valid)


def combine(terms: dict, w: Weights, valid) -> jnp.ndarray:
    """The weighted sum, averaged over the valid (non-diverged) trials."""
    num, den = combine_sums(terms, w, valid)
    return num / jnp.maximum(den, 1.0)
