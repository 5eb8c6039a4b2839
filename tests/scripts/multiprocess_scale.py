"""A small trial table and the tuner's objective and gradient on a tiny job, optionally as one
of several jax.distributed processes (tests/test_scale.py runs it as one process of one device
beside two processes of two devices each, all at once).

usage: multiprocess_scale.py OUT.npz [COORDINATOR NUM_PROCESSES PROCESS_ID]
Writes every TrialResult field of the table (as ``trial_<field>``; each process gathers all
slices), what one CMA-ES step and one gradient step read (every process gets the whole result)
and pure_jax.shard.COMPILE_COUNTS (as ``compile_<count>``).
"""
import dataclasses
import sys

import numpy as np

if len(sys.argv) > 2:
    from pure_jax import shard
    shard.initialize(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]))

import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402

from optimise import objective, trials, tune  # noqa: E402
from pure_jax import params as P, shard, sim  # noqa: E402
from pure_jax.rider import profile as rider_profile  # noqa: E402
from pure_jax.world import course as world_course  # noqa: E402

# 12 trials (3 riders x 2 courses x 2 modes): 6 a process, 3 a device. They run the very
# program of the tuner's no-shared-control reference below (its config, courses and batch
# shape: a device's share of 2, a lone trial's two copies, or one device's 3), compiled once
# for both: the script is mostly compiling.
sim_cfg = sim.SimConfig(max_seconds=1.0)
specs = [world_course.load_course("st_narrow"), world_course.load_course("zz_wide")]
courses = world_course.stack_courses(specs)
profiles = rider_profile.sample_population(jax.random.key(3), "all", 3)
table = trials.trial_table(3, 2, 1, (sim.MODE_NO_SC, sim.MODE_SC))
res = trials.run_trials(sim_cfg, P.controller_params(), profiles, courses, table, seed=5,
                        chunk=3 if jax.local_device_count() == 1 else 1, progress=False)

# the tuner: 3 riders x 1 course, 3 trials a batch, split 2 + 1 between two processes, the 2
# again 1 + 1 between the first one's devices
cfg = dataclasses.replace(tune.TuneConfig.quick(), riders=3, train_courses=("st_narrow", "zz_wide"),
                          courses_per_step=1, max_seconds=sim_cfg.max_seconds)
names = ("eta", "zeta", "epsilon", "FB_coef", "LR_coef")
profiles = rider_profile.sample_population(jax.random.key(1), "all", 3)
problem = tune.Problem(cfg, profiles, names, P.defaults(), objective.GROUP_WEIGHTS["all"], seed=3)
z0 = tune.from_values(P.defaults(), names)
pop = jnp.stack([jnp.asarray(z0), jnp.asarray(z0) + 0.5])
fit, ci = problem.exact_population(pop, 0)
value, grad, exact, ci_g = problem.smooth_value_and_grad(jnp.asarray(z0), 0, 0.05)
np.savez(sys.argv[1], processes=jax.process_count(), devices=jax.local_device_count(),
         **{f"compile_{k}": shard.COMPILE_COUNTS[k] for k in ("compiled", "received", "loaded", "fallback")},
         **{f"trial_{k}": v for k, v in res.items()},
         fit=fit, ci=ci, value=value, grad=grad, exact=exact, ci_g=ci_g)
