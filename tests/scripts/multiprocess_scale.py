"""The shared 12-trial table and the tiny tuning job's figures (tests/shared_runs.py), as one of
several jax.distributed processes (tests/test_scale.py runs two processes of two devices each
and compares what they write with its own one-device figures).

usage: multiprocess_scale.py OUT.npz [COORDINATOR NUM_PROCESSES PROCESS_ID]
Writes every TrialResult field of the table (as ``trial_<field>``; each process gathers all
slices) and what one CMA-ES step and one gradient step read (every process gets the whole
result).
"""
import os
import sys

import numpy as np

if len(sys.argv) > 2:
    from pure_jax import shard
    shard.initialize(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]))

import jax  # noqa: E402

from optimise import trials  # noqa: E402
from pure_jax import params as P  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import shared_runs  # noqa: E402

# 12 trials: 6 a process, 1 + 1 a call between the devices (each device a lone trial's two
# copies). They run the very program of the tuner's no-shared-control reference below (the
# same config, courses and batch shape: a device's share of 2, or a lone trial's two copies):
# the script is mostly compiling.
profiles, courses, table = shared_runs.two_course_inputs()
res = trials.run_trials(shared_runs.LOOP, P.controller_params(), profiles, courses, table, seed=shared_runs.TRIAL_SEED,
                        chunk=1, progress=False)
# the tuner: 3 trials a step, split 2 + 1 between two processes, the 2 again 1 + 1 between the
# first one's devices
figures = shared_runs.tuner_figures(shared_runs.tiny_problem())
np.savez(sys.argv[1], processes=jax.process_count(), devices=jax.local_device_count(),
         **{f"trial_{k}": v for k, v in res.items()}, **figures)
