"""Whether a trial's figures depend on the size of the batch it runs in.

``python -m pure_jax.bench.batch_dependence [--sizes 24,96,512,840] [--seconds 6]``

Runs 12 trials (3 riders x st_narrow and zz_wide x no shared control and shared control, the
node's defaults) in a batch of their own, then as the first 12 of batches of each size (more
trials of the same riders and courses, other noise keys), one device, and prints for each size
how many of the 12 differ in each TrialResult field (bit for bit; nothing printed: none).
"""
from __future__ import annotations

import argparse

import jax
import numpy as np


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="24,96,512,840")
    ap.add_argument("--seconds", type=float, default=6.0)
    a = ap.parse_args()
    from optimise import trials
    from pure_jax import params as P, sim
    from pure_jax.rider import profile as rider_profile
    from pure_jax.world import course as world_course
    cfg = sim.SimConfig(max_seconds=a.seconds)
    courses = world_course.stack_courses([world_course.load_course(n) for n in ("st_narrow", "zz_wide")])
    profiles = rider_profile.sample_population(jax.random.key(2), "all", 3)
    table = trials.trial_table(3, 2, 1, (sim.MODE_NO_SC, sim.MODE_SC))
    run = lambda t: trials.run_trials(cfg, P.controller_params(), profiles, courses, t, seed=5, chunk=len(t.rider),
                                      progress=False)
    alone = run(table)
    for n in (int(x) for x in a.sizes.split(",")):
        i = np.arange(n - 12)   # trial index 1 + i // 6: every (rider, course, trial) once, other keys
        big = trials.TrialTable(np.concatenate([table.rider, i % 3]), np.concatenate([table.course, (i // 3) % 2]),
                                np.concatenate([table.trial, 1 + i // 6]), np.concatenate([table.mode, table.mode[i % 2]]))
        got = run(big)
        same = lambda k: (got[k][:12] == alone[k]) | (np.isnan(got[k][:12]) & np.isnan(alone[k]))
        print(f"batch {n}: trials of 12 differing, by field: "
              f"{ {k: int(np.sum(~same(k))) for k in alone if not np.all(same(k))} }", flush=True)


if __name__ == "__main__":
    main()
