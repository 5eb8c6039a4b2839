"""The inputs and one-device runs that several test files share.

The suite is mostly tracing and compiling, and a program compiles once per process for all
the tests that run it with the same config and shapes. So the closed loop's tests
(tests/test_cull.py, test_sim.py, test_scale.py) read one 12-trial run, and the tuner's
(tests/test_tune.py, test_scale.py) one tiny problem; tests/scripts/multiprocess_scale.py runs
the same inputs split over devices and processes, and tests/test_scale.py compares its
figures with this process's.
"""
import dataclasses
import functools

import jax
import jax.numpy as jnp

from optimise import objective, sets, trials, tune
from pure_jax import params as P
from pure_jax import sim
from pure_jax.rider import profile as rider_profile
from pure_jax.world import course as world_course

TWO_COURSES = ("st_narrow", "zz_wide")
#: 6 s: long enough for the riders to pass close to boxes (test_cull), short enough to run fast
LOOP = sim.SimConfig(max_seconds=6.0)
TRIAL_SEED = 5
NAMES = P.DEFAULT_TUNED


def two_course_inputs():
    """(profiles, courses, table): 3 riders x st_narrow and zz_wide x (no shared control,
    shared control), 12 trials."""
    courses = world_course.stack_courses([world_course.load_course(n) for n in TWO_COURSES])
    profiles = rider_profile.sample_population(jax.random.key(2), "all", 3)
    return profiles, courses, trials.trial_table(3, 2, 1, (sim.MODE_NO_SC, sim.MODE_SC))


@functools.cache
def two_course_results() -> dict:
    """The 12 trials of :func:`two_course_inputs` under :data:`LOOP` at the node's defaults,
    one batch on one device (run_trials' figures: numpy, one entry per trial)."""
    profiles, courses, table = two_course_inputs()
    return trials.run_trials(LOOP, P.controller_params(), profiles, courses, table, seed=TRIAL_SEED, progress=False)


def tiny_problem() -> tune.Problem:
    """A tuning job small enough for a test: 3 manual wheelchair users, one of the two courses a
    step (3 trials), :data:`LOOP`'s horizon, 2 steps of 4 candidates."""
    cfg = dataclasses.replace(tune.TuneConfig.quick(), steps=2, riders_per_step=3, courses_per_step=1,
                              min_step_trials=3, max_seconds=LOOP.max_seconds, popsize=4, eval_every=1)
    profiles = rider_profile.sample_population(jax.random.key(1), "mwcu", 3)
    specs = tuple(world_course.load_course(n) for n in TWO_COURSES)
    train = sets.TrialSet(sets.TRAIN, ("m0", "m1", "m2"), profiles, specs, TWO_COURSES, 1, sets.TRAIN, seed=3)
    return tune.Problem(cfg, {sets.TRAIN: train}, NAMES, P.defaults(), objective.GROUP_WEIGHTS["mwcu"], seed=3)


def tiny_population():
    """4 candidates (the ES's population size, so its program): the defaults and three moves."""
    z0 = jnp.asarray(tune.from_values(P.defaults(), NAMES))
    return jnp.stack([z0, z0 + 0.5, z0 - 0.5, z0 + 0.25])


def tuner_figures(problem: tune.Problem) -> dict:
    """What one CMA-ES step and one gradient step read at step 0: the exact objective and mean
    Ci of :func:`tiny_population`, and the smooth objective, its gradient, the exact objective
    and mean Ci of the defaults' rollouts at temperature 0.05."""
    fit, ci = problem.exact_population(tiny_population(), 0)
    value, grad, exact, ci_g = problem.smooth_value_and_grad(tiny_population()[0], 0, 0.05)
    return dict(fit=fit, ci=ci, value=value, grad=grad, exact=exact, ci_g=ci_g)
