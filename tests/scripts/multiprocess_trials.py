"""Runs a small trial table, optionally as one of several jax.distributed processes.

usage: multiprocess_trials.py OUT.npz [COORDINATOR NUM_PROCESSES PROCESS_ID]
Writes every TrialResult field (the whole table: each process gathers all slices).
"""
import sys

import numpy as np

if len(sys.argv) > 2:
    from pure_jax import shard
    shard.initialize(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]))

import jax  # noqa: E402

from optimise import trials  # noqa: E402
from pure_jax import params as P, sim  # noqa: E402
from pure_jax.rider import profile as rider_profile  # noqa: E402
from pure_jax.world import course as world_course  # noqa: E402

specs = [world_course.load_course("st_narrow"), world_course.load_course("zz_wide")]
courses = world_course.stack_courses(specs)
profiles = rider_profile.sample_population(jax.random.key(3), "all", 3)
table = trials.trial_table(3, 2, 1, (sim.MODE_NO_SC, sim.MODE_SC))  # 12 trials
cfg = sim.SimConfig(max_seconds=0.5)
res = trials.run_trials(cfg, P.controller_params(), profiles, courses, table, seed=5, chunk=4, progress=False)
np.savez(sys.argv[1], devices=jax.device_count(), processes=jax.process_count(), **res)
