"""Training, validation and test sets of a tuning job: disjoint riders, courses and noise.

Three uses, three sets, each drawn from its own stream so that no two can share
anything by construction:

- **training**: what the optimisers' steps see;
- **validation**: every choice (which method's result, whether to export at all,
  the Pareto front);
- **test**: reported only, never used to choose.

Riders are sampled from ``fold_in(key(seed), RIDER_TAG + stream)``; a trial's noise key
is ``fold_in`` of the job's seed, the stream, the set's rider, course and trial index
(:func:`trial_keys`), never of the parameters, so two parameter sets scored on one set
meet the same noise (common random numbers). Courses: training and validation are
generated from :data:`TRAIN_FAMILIES` with disjoint seed ranges; the test set holds the
study's four courses (as their own block) and generated courses of
:data:`TEST_FAMILIES`, which training never uses.

With a rider file the file's riders are split into three folds, one per set
(:func:`split_riders`); a single rider (``--per-rider``) rides every set, on the
sets' own courses and noise, and its test trials are labelled as such.
"""
from __future__ import annotations

import dataclasses
from typing import Sequence

import jax
import jax.numpy as jnp
import numpy as np

from optimise import trials
from pure_jax.errors import InputError
from pure_jax.rider import profile as rider_profile
from pure_jax.world import course as world_course

TRAIN, VALIDATION, TEST = "train", "validation", "test"
STREAMS = {TRAIN: 1, VALIDATION: 2, TEST: 3}
#: Offsets of the key folds: riders and trial noise come from different folds of the seed.
RIDER_TAG, NOISE_TAG = 100, 200
#: Course families the optimiser trains on (and validation is drawn from) ...
TRAIN_FAMILIES = ("st", "zz", "narrowing", "turns")
#: ... and the generated families only the test set holds: free-standing obstacles and
#: doorways in a hall, shapes the tuned file has never been fitted to.
TEST_FAMILIES = ("obstacle", "doorway")
#: Generated course seeds: set s of job seed S uses seeds S * SEED_STRIDE + s * SET_STRIDE + i.
SEED_STRIDE, SET_STRIDE = 100_000, 10_000
STUDY_BLOCK = "study"


@dataclasses.dataclass(frozen=True)
class TrialSet:
    """One set: riders, courses (with the block each belongs to), trials per rider and
    course, and the stream its noise is drawn from."""

    name: str
    ids: tuple            # rider ids
    profiles: object      # RiderProfile, leading axis = riders
    specs: tuple          # CourseSpec per course
    blocks: tuple         # block name per course
    n_trials: int
    stream: str
    seed: int
    cluster_by: str = "rider"   # "rider" (bootstrap over riders) or "trial" (one rider's trials)

    @property
    def n_riders(self) -> int:
        return len(self.ids)

    @property
    def size(self) -> int:
        return self.n_riders * len(self.specs) * self.n_trials

    def courses(self):
        return world_course.stack_courses(list(self.specs))

    def table(self, mode: int) -> trials.TrialTable:
        return trials.trial_table(self.n_riders, len(self.specs), self.n_trials, (mode,))

    def keys(self, table: trials.TrialTable) -> jax.Array:
        return trial_keys(self.seed, self.stream, table)

    def clusters(self, table: trials.TrialTable) -> np.ndarray:
        """The bootstrap's resampling unit per trial: the rider, or (with one rider) the
        course and trial, so a lone rider's interval is over its trials."""
        if self.cluster_by == "rider":
            return np.asarray(table.rider)
        return np.asarray(table.course) * 100_003 + np.asarray(table.trial)


def trial_keys(seed: int, stream: str, table: trials.TrialTable) -> jax.Array:
    """One noise key per trial from (seed, stream, rider, course, trial) only."""
    return trials.trial_keys(0, table, base=stream_key(seed, NOISE_TAG + STREAMS[stream]))


def stream_key(seed: int, tag: int) -> jax.Array:
    return jax.random.fold_in(jax.random.key(int(seed)), int(tag))


def sample_riders(seed: int, stream: str, group: str, n: int):
    """(ids, profiles) of ``n`` riders of ``group`` sampled from the stream's own key."""
    profiles = rider_profile.sample_population(stream_key(seed, RIDER_TAG + STREAMS[stream]), group, n)
    groups = np.asarray(profiles.group)
    ids = tuple(f"{stream[:3]}-{rider_profile.GROUPS[int(g)]}{i:03d}" for i, g in enumerate(groups))
    return ids, profiles


def generated_courses(seed: int, stream: str, families: Sequence[str], n: int) -> list:
    """``n`` generated courses cycling through ``families``, from the set's own seed range."""
    base = int(seed) * SEED_STRIDE + STREAMS[stream] * SET_STRIDE
    return [world_course.generate_course(base + i, families[i % len(families)]) for i in range(n)]


def study_courses() -> list:
    return [world_course.load_course(world_course.STUDY_COURSES[c]) for c in world_course.STUDY_COURSES]


def course_block(spec) -> str:
    """A generated course's family (its name is FAMILY_SEED)."""
    return spec.name.rsplit("_", 1)[0]


def courses_for(stream: str, seed: int, n_generated: int) -> tuple[list, list]:
    """(specs, blocks) of a set's courses: generated training families for training and
    validation; the study's four plus generated test families for the test set."""
    if stream == TEST:
        gen = generated_courses(seed, TEST, TEST_FAMILIES, n_generated)
        specs = study_courses() + gen
        return specs, [STUDY_BLOCK] * 4 + [course_block(s) for s in gen]
    gen = generated_courses(seed, stream, TRAIN_FAMILIES, n_generated)
    return gen, [course_block(s) for s in gen]


def take_riders(ids, profiles, idx):
    idx = np.asarray(idx, int)
    return tuple(ids[i] for i in idx), jax.tree_util.tree_map(lambda x: jnp.asarray(x)[idx], profiles)


def split_riders(ids, profiles, seed: int, source: str, k: int = 3):
    """A rider file's riders in ``k`` = 3 disjoint folds (training, validation, test),
    assigned by a seeded permutation. Refuses a file with fewer than two riders per fold
    (an interval needs two riders to resample)."""
    n = len(ids)
    if n < 2 * k:
        raise InputError(source, "", f"{n} riders cannot be split into {k} folds (training, validation, test) of "
                                     f"at least 2 riders each: give at least {2 * k}, or tune one rider with --per-rider")
    perm = np.random.default_rng([int(seed), 7]).permutation(n)
    folds = np.array_split(perm, k)
    return [take_riders(ids, profiles, np.sort(f)) for f in folds]


def trials_per_rider(target: int, n_riders: int, n_courses: int) -> int:
    """Trials per rider and course so that the set holds at least ``target`` trials."""
    return max(1, -(-int(target) // max(1, n_riders * n_courses)))
