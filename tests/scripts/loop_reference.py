"""The closed loop's reference figures for tests/test_regression.py.

usage: python tests/scripts/loop_reference.py [OUT.json] [eta_factor]

Runs the fixed batch of tests/shared_runs.py (3 riders x st_narrow, zz_wide x no shared control,
shared control: 12 trials, 6 s, seed 5) at the node's defaults (eta scaled by ``eta_factor``,
default 1) through :func:`loop_run`, and writes every trial's figures and its trajectory
(position and velocity once per scan period) as JSON (default tests/data/loop_reference.json).
There is no independent source for the closed loop's numbers (the rider, the physics and the
collision accounting are this package's models), so the committed file is this script's
output on the code it was generated with; tests/test_regression.py holds the loop to it
within stated bounds.
"""
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

#: The figures the regression test compares (TrialResult's fields), and the trajectory's.
FIGURES = ("Ci", "Ct", "Cm", "failures", "completed", "fell", "diverged", "intrusiveness", "oscillation",
           "lean_effort", "lean_reversals_per_s", "alarm_fraction", "soft_penetration", "progress",
           "min_clearance", "peak_speed", "lag", "sim_time")
PATH = os.path.join(os.path.dirname(HERE), "data", "loop_reference.json")


def loop_run(eta_factor: float = 1.0) -> dict:
    """The fixed batch's figures and trajectories (numpy; one row per trial), eta scaled."""
    import jax
    import jax.numpy as jnp

    import shared_runs
    from optimise import trials
    from pure_jax import params as P
    from pure_jax import sim

    profiles, courses, table = shared_runs.two_course_inputs()
    params = P.controller_params()
    params = params._replace(eta=jnp.float32(float(params.eta) * eta_factor))
    keys = trials.trial_keys(shared_runs.TRIAL_SEED, table)
    inputs = (jnp.asarray(table.mode, jnp.int32), trials.take(profiles, table.rider),
              trials.take(courses, table.course), keys)
    res, traj = jax.device_get(sim.batched_rollout(shared_runs.LOOP, params, *inputs, record=True))
    out = {k: np.asarray(getattr(res, k), np.float64) for k in FIGURES}
    out["pos"] = np.asarray(traj.pos, np.float64)
    out["vel"] = np.asarray(traj.vel, np.float64)
    out["mode"] = np.asarray(table.mode)
    return out


def main(argv):
    path = argv[1] if len(argv) > 1 else PATH
    factor = float(argv[2]) if len(argv) > 2 else 1.0
    out = loop_run(factor)
    text = {k: np.round(v, 7).tolist() for k, v in out.items()}
    text["about"] = ("tests/scripts/loop_reference.py: shared_runs' 12 trials, 6 s, seed 5, the node's defaults"
                     + ("" if factor == 1.0 else f", eta x {factor}"))
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        json.dump(text, f, indent=None, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv)
