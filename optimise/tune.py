"""`pure-jax tune`: shared-controller parameters per user group or per rider.

Two optimisers over the same bounded parametrisation ``value = lo + (hi - lo) *
sigmoid(z)`` (so no step, and no exported value, can leave the node's range, or the
narrower ``--bounds``):

- ``grad``: forward-mode sensitivities (``jax.jacfwd`` through the unrolled closed
  loop, as DiffTune) of the *smooth* objective, steps of fixed length along its
  direction (:func:`gradient_optimizer`, optax), and a temperature schedule that takes
  the relaxed controller toward the exact one.
- ``es``: CMA-ES from evosax (ask / tell) on the *exact* objective.

Three disjoint sets (:mod:`optimise.sets`): the optimisers step on the training set
(at least 128 trials behind every objective value: a gradient step's, a CMA-ES
candidate's); the validation set scores at most three candidates (the node's defaults
and each method's final iterate, at least 1,000 trials each, paired) and decides what
is exported: the candidate with the lowest validation objective, if it beats the
defaults beyond its interval, else the defaults; the test set (the study's four
courses and course families training never saw, at least 2,000 trials per parameter
set) is only reported: the defaults, the exported file and no shared control on the
same trials, every change a paired difference with its 95 % interval
(:mod:`optimise.compare`).

Each step draws fresh training trials (riders and courses rotate, the trial index is
the step), so a run is a pure function of its seed; the optimiser state is checkpointed
after every step (atomically), and ``--resume`` continues from it to the same end result.
Nothing is silently replaced: a gradient with a non-finite entry is not stepped on (the
step is recorded as skipped), a CMA-ES candidate whose fitness is not finite is ranked
last; both are counted per step, in the progress bar and the provenance.

Scale-out: every batch of trials is sharded over the local devices, and under
``jax.distributed`` (``--coordinator``, ``--num-processes``, ``--process-id``) split
between processes: each runs its share of every batch and the objective's sums
(and the gradient's) are added over processes, so every process takes the same
steps; process 0 writes the checkpoints and the outputs (``--resume`` over several hosts
therefore needs ``--out`` on a filesystem they share).
"""
from __future__ import annotations

import dataclasses
import datetime
import hashlib
import math
import os
import pickle
import sys
import time
from typing import Any, NamedTuple, Sequence

import jax
import jax.numpy as jnp
import numpy as np
from tqdm.auto import tqdm

from optimise import compare, objective, sets, stats, trials
from pure_jax import __version__
from pure_jax import params as P
from pure_jax import shard, sim
from pure_jax.errors import InputError
from pure_jax.rider import calibration, profile as rider_profile

#: The default job's wall-time budget on 2 CPU cores (minutes); ``--budget`` scales the sizes.
DEFAULT_BUDGET_MIN = 10.0
#: A gradient rollout's cost in rider-seconds, as a multiple of its simulated seconds: the
#: forward-mode step over the smooth loop against one exact rollout of the same horizon
#: (``pure-jax bench``, ``tuner_step``: 2.7x to 3.4x on 2 CPU cores), for the convergence figure.
GRADIENT_COST = 3.0


@dataclasses.dataclass(frozen=True)
class TuneConfig:
    """Sizes of a tuning job, in one place. The defaults fit one group's job in 10 minutes
    on 2 CPU cores (``pure-jax bench``, ``tune_job``)."""

    steps: int = 10
    train_riders: int = 64          # training riders (a group job); steps rotate through them ...
    train_courses: int = 8          # ... and through generated courses of sets.TRAIN_FAMILIES
    riders_per_step: int = 32
    courses_per_step: int = 4
    min_step_trials: int = 128      # trials behind every objective value the optimiser sees
    validation_riders: int = 125
    validation_courses: int = 8
    validation_trials: int = 1000   # at least, per candidate (at most three candidates)
    test_riders: int = 125
    test_generated: int = 4         # generated test-family courses, beside the study's four
    test_trials: int = 2000         # at least, per parameter set
    monitor_riders: int = 32        # the convergence figure's fixed validation subset
    max_seconds: float = 50.0       # training horizon; validation and test trials run 60 s
    popsize: int = 6                # CMA-ES
    es_sigma: float = 0.6           # in z units
    lr: float = 0.1                 # the gradient method's step length, in z units
    temperature0: float = 0.05      # temperature of the smooth controller at step 0 (1 = 1 m, 1 M, ...) ...
    temperature1: float = 0.005     # ... and at the last step (geometric schedule toward the exact form)
    eval_every: int = 5             # exact objective on the monitor subset, every so many steps

    @classmethod
    def quick(cls) -> "TuneConfig":
        """A smoke-test job (a minute or two): every stage, tiny sizes."""
        return cls(steps=2, train_riders=4, train_courses=2, riders_per_step=2, courses_per_step=2,
                   min_step_trials=4, validation_riders=4, validation_courses=2, validation_trials=8,
                   test_riders=4, test_generated=2, test_trials=24, monitor_riders=2, max_seconds=20.0,
                   popsize=4, eval_every=2)

    def scaled(self, minutes: float) -> "TuneConfig":
        """The sizes for a wall-time budget of ``minutes``: steps and the validation and test
        trials scale with it (the per-step batch stays, so every objective value keeps its
        128 trials)."""
        f = float(minutes) / DEFAULT_BUDGET_MIN
        grow = lambda n, lo=1: max(lo, int(round(n * f)))
        return dataclasses.replace(self, steps=grow(self.steps, 2), validation_trials=grow(self.validation_trials, 64),
                                   test_trials=grow(self.test_trials, 128), eval_every=max(1, grow(self.eval_every)))


# -- the tuned parameters' space --------------------------------------------------------
class Space(NamedTuple):
    """The tuned names and each one's bounds (the node's range, or narrower by ``--bounds``):
    hashable, so compiled programs take it as a static argument."""

    names: tuple
    lo: tuple
    hi: tuple


def space(names: Sequence[str], bounds: dict | None = None) -> Space:
    bounds = bounds or {}
    lo = tuple(float(bounds.get(n, (P.LIVE_PARAMS[n].lo, P.LIVE_PARAMS[n].hi))[0]) for n in names)
    hi = tuple(float(bounds.get(n, (P.LIVE_PARAMS[n].lo, P.LIVE_PARAMS[n].hi))[1]) for n in names)
    return Space(tuple(names), lo, hi)


def _as_space(names_or_space) -> Space:
    return names_or_space if isinstance(names_or_space, Space) else space(names_or_space)


def to_values(z, names_or_space):
    sp = _as_space(names_or_space)
    return jnp.array(sp.lo) + (jnp.array(sp.hi) - jnp.array(sp.lo)) * jax.nn.sigmoid(z)


def from_values(values: dict, names_or_space) -> np.ndarray:
    sp = _as_space(names_or_space)
    out = []
    for n, lo, hi in zip(sp.names, sp.lo, sp.hi):
        u = (values[n] - lo) / (hi - lo)
        u = float(np.clip(u, 1e-3, 1 - 1e-3))
        out.append(np.log(u / (1 - u)))
    return np.asarray(out, np.float32)


def dvalues_dz(z, names_or_space) -> np.ndarray:
    """d value / d z of each tuned parameter at ``z`` (to turn a gradient in z into node units)."""
    sp = _as_space(names_or_space)
    s = np.asarray(jax.nn.sigmoid(jnp.asarray(z, jnp.float32)), np.float64)
    return (np.asarray(sp.hi) - np.asarray(sp.lo)) * s * (1.0 - s)


def export_values(z, names_or_space, base: dict) -> dict:
    """Finite, in range, rounded to 4 decimals (still in range: the bounds have fewer)."""
    sp = _as_space(names_or_space)
    v = np.asarray(to_values(jnp.asarray(z), sp), np.float64)
    out = dict(base)
    for n, x, lo, hi in zip(sp.names, v, sp.lo, sp.hi):
        out[n] = float(np.clip(round(float(x), 4), lo, hi))
    return P.validate(out)


def params_from_z(z, names_or_space, base: dict) -> P.ControllerParams:
    vals = to_values(z, names_or_space)
    full = dict(P.complete(base))
    for i, n in enumerate(_as_space(names_or_space).names):
        full[n] = vals[..., i]
    return P.ControllerParams(**full)


def _live_items(items: Sequence[str], flag: str, form: str):
    """(name, text after "=") of each ``NAME=...`` item of ``flag``, NAME a live parameter."""
    for item in items or ():
        name, eq, rest = item.partition("=")
        name = name.strip()
        if not eq or name not in P.LIVE_PARAMS:
            raise InputError(flag, name or item, f"expected {form} with NAME a live parameter ({', '.join(P.LIVE_PARAMS)})")
        yield name, rest


def parse_fix(items: Sequence[str]) -> dict:
    """``--fix NAME=VALUE ...``: values checked against the node's ranges."""
    out = {}
    for name, value in _live_items(items, "--fix", "NAME=VALUE"):
        try:
            out[name] = float(value)
        except ValueError:
            raise InputError("--fix", name, f"not a number: {value.strip()!r}") from None
    return P.validate(out, "--fix") if out else {}


def parse_bounds(items: Sequence[str]) -> dict:
    """``--bounds NAME=LO:HI ...``: a narrower range for a tuned parameter, inside the node's."""
    out = {}
    for name, rng in _live_items(items, "--bounds", "NAME=LO:HI"):
        lo_s, colon, hi_s = rng.partition(":")
        try:
            lo, hi = float(lo_s), float(hi_s)
        except ValueError:
            raise InputError("--bounds", name, f"expected LO:HI as two numbers, got {rng.strip()!r}") from None
        spec = P.LIVE_PARAMS[name]
        if not colon or not (np.isfinite(lo) and np.isfinite(hi)) or not lo < hi:
            raise InputError("--bounds", name, f"expected LO < HI, got {rng.strip()!r}")
        if lo < spec.lo or hi > spec.hi:
            raise InputError("--bounds", name, f"[{lo:g}, {hi:g}] leaves the node's range [{spec.lo:g}, {spec.hi:g}]")
        out[name] = (lo, hi)
    return out


# -- the job's sets ------------------------------------------------------------------------
def _fill(set_: sets.TrialSet, target: int) -> sets.TrialSet:
    return dataclasses.replace(set_, n_trials=sets.trials_per_rider(target, set_.n_riders, len(set_.specs)))


def group_sets(cfg: TuneConfig, group: str, seed: int) -> dict[str, sets.TrialSet]:
    """Sampled riders of ``group``: each set its own riders, courses and noise stream."""
    out = {}
    for name, n_riders, n_courses, target in ((sets.TRAIN, cfg.train_riders, cfg.train_courses, 0),
                                              (sets.VALIDATION, cfg.validation_riders, cfg.validation_courses,
                                               cfg.validation_trials),
                                              (sets.TEST, cfg.test_riders, cfg.test_generated, cfg.test_trials)):
        ids, profiles = sets.sample_riders(seed, name, group, n_riders)
        specs, blocks = sets.courses_for(name, seed, n_courses)
        out[name] = _fill(sets.TrialSet(name, ids, profiles, tuple(specs), tuple(blocks), 1, name, seed), target)
    return out


def file_sets(cfg: TuneConfig, ids, profiles, seed: int, source: str) -> dict[str, sets.TrialSet]:
    """A rider file's riders in three folds (training, validation, test), so that no rider
    is scored on a set it was trained on; each fold's trials fill the set's sizes."""
    folds = sets.split_riders(ids, profiles, seed, source)
    out = {}
    for (name, n_courses, target), (f_ids, f_prof) in zip(
            ((sets.TRAIN, cfg.train_courses, 0), (sets.VALIDATION, cfg.validation_courses, cfg.validation_trials),
             (sets.TEST, cfg.test_generated, cfg.test_trials)), folds):
        specs, blocks = sets.courses_for(name, seed, n_courses)
        out[name] = _fill(sets.TrialSet(name, f_ids, f_prof, tuple(specs), tuple(blocks), 1, name, seed), target)
    return out


def rider_sets(cfg: TuneConfig, rid: str, profile, seed: int) -> dict[str, sets.TrialSet]:
    """One rider in every set: training and validation on the training families' courses of
    their own seed ranges, the test on the test courses, each set with its own noise stream;
    the intervals are over that rider's trials (resampled by course and trial)."""
    out = {}
    for name, n_courses, target in ((sets.TRAIN, cfg.train_courses, 0),
                                    (sets.VALIDATION, cfg.validation_courses, cfg.validation_trials),
                                    (sets.TEST, cfg.test_generated, cfg.test_trials)):
        specs, blocks = sets.courses_for(name, seed, n_courses)
        out[name] = _fill(sets.TrialSet(name, (rid,), profile, tuple(specs), tuple(blocks), 1, name, seed,
                                        cluster_by="trial"), target)
    return out


def describe_sets(job_sets: dict[str, sets.TrialSet], cfg: TuneConfig) -> dict:
    """What each set holds (for the provenance and the report)."""
    out = {}
    for name, s in job_sets.items():
        out[name] = {"riders": s.n_riders, "courses": [c.name for c in s.specs], "blocks": list(dict.fromkeys(s.blocks)),
                     "trials_per_rider_and_course": s.n_trials, "trials": s.size, "noise_stream": s.stream,
                     "intervals_over": "riders" if s.cluster_by == "rider" else "the rider's trials (one rider)",
                     "rider_ids": list(s.ids) if s.n_riders <= 40 else list(s.ids[:20]) + ["..."]}
    return out


#: What the optimisers minimise over riders: the mean objective per trial, or (risk-averse)
#: the mean over the worst fifth of riders of each rider's mean objective (CVaR, stats.cvar).
RISKS = ("mean", "cvar")


class Problem:
    """The trials of one tuning job and their compiled objectives.

    ``step_table(k)`` is step k's training batch: ``riders_per_step`` riders and
    ``courses_per_step`` courses (rotating through the training set with k) and as many
    trials each as make ``min_step_trials``, trial indices fresh with k."""

    def __init__(self, cfg: TuneConfig, job_sets: dict[str, sets.TrialSet], names, base, weights: objective.Weights,
                 seed: int, bounds: dict | None = None, risk: str = "mean"):
        if risk not in RISKS:
            raise ValueError(f"risk must be one of {RISKS}, got {risk!r}")
        self.cfg, self.w, self.seed, self.risk = cfg, weights, seed, risk
        self.space = space(names, bounds)
        self.names = self.space.names
        self.base = dict(base)
        self.sets = job_sets
        self.train = job_sets[sets.TRAIN]
        self.sim_cfg = sim.SimConfig(max_seconds=cfg.max_seconds)
        # the gradient steps run the smooth controller alone: the schedule never reaches T = 0
        self.smooth_cfg = dataclasses.replace(self.sim_cfg, smooth_only=True)
        self.profiles = self.train.profiles
        self.n_riders = self.train.n_riders
        self.train_specs = list(self.train.specs)
        self.train_courses = self.train.courses()
        self.riders_per_step = min(cfg.riders_per_step, self.n_riders)
        self.courses_per_step = min(cfg.courses_per_step, len(self.train_specs))
        self.trials_per_step = sets.trials_per_rider(cfg.min_step_trials, self.riders_per_step, self.courses_per_step)
        self._refs: dict[int, Any] = {}

    @property
    def step_size(self) -> int:
        return self.riders_per_step * self.courses_per_step * self.trials_per_step

    # -- trial batches ---------------------------------------------------------------
    def step_table(self, step: int) -> trials.TrialTable:
        """Step ``step``'s training trials, shared control on, rider-major: each device's share
        holds every course of the step (the forward gradient ran 1.15x the time course-major,
        where one device holds the longer courses)."""
        rs = [(step * self.riders_per_step + j) % self.n_riders for j in range(self.riders_per_step)]
        cs = [(step * self.courses_per_step + j) % len(self.train_specs) for j in range(self.courses_per_step)]
        ks = [step * self.trials_per_step + j for j in range(self.trials_per_step)]
        r, c, k = np.meshgrid(np.asarray(rs), np.asarray(cs), np.asarray(ks), indexing="ij")
        r, c, k = r.ravel(), c.ravel(), k.ravel()
        return trials.TrialTable(r, c, k, np.full_like(r, sim.MODE_SC))

    def keys(self, table):
        return self.train.keys(table)

    def local(self, table: trials.TrialTable) -> trials.TrialTable:
        """This process's share of ``table`` (all of it without ``jax.distributed``): each process
        runs its own trials of every batch, and the objective's sums are added up over processes."""
        mine = shard.process_slice(len(table.rider))
        return trials.TrialTable(*(np.asarray(x)[mine] for x in table))

    def reference(self, step: int, table) -> objective.Reference:
        """No-shared-control figures of the same trials (independent of the tuned parameters)."""
        if step not in self._refs:
            res = sim.batched_rollout(self.sim_cfg, P.controller_params(self.base),
                                      jnp.full(len(table.rider), sim.MODE_NO_SC, jnp.int32),
                                      trials.take(self.profiles, table.rider),
                                      trials.take(self.train_courses, table.course), self.keys(table))
            res = jax.device_get(res)._asdict()
            self._refs[step] = objective.make_reference(res, table.course)
        return self._refs[step]

    # -- objectives --------------------------------------------------------------------
    def smooth_value_and_grad(self, z, step: int, temperature: float, reverse: bool = False):
        """(smooth objective, its gradient in z, exact objective of the same rollouts, mean Ci)
        on the step's trials. Each process runs its share of them, each local device its share
        of that (:func:`pure_jax.shard.over_devices`); every trial's terms are gathered and
        added up in trial order, so the figures do not depend on the device or process count.
        ``reverse``: the gradient by reverse mode (``jax.grad`` through the fixed-length loop,
        each scan period rematerialised) instead of forward mode: the same derivative."""
        total, valid, jac, total_exact, ci = self._smooth_parts(z, step, temperature, reverse)
        if self.risk == "cvar":
            if reverse:
                raise ValueError("the risk-averse objective needs every trial's gradient row: forward mode")
            riders = self.step_table(step).rider
            ok = valid > 0
            _, m = stats.per_rider_means(np.where(ok, total, np.nan), riders)
            _, mj = stats.per_rider_means(np.where(ok[:, None], jac, np.nan), riders)
            _, me = stats.per_rider_means(np.where(ok, total_exact, np.nan), riders)
            wts = stats.cvar_weights(np.nan_to_num(m, nan=-np.inf))
            return float(wts @ np.nan_to_num(m)), wts @ np.nan_to_num(mj), stats.cvar(np.nan_to_num(me, nan=-np.inf)), \
                float(ci.mean())
        den = max(float(valid.sum()), 1.0)
        return float(total.sum()) / den, jac.sum(0) / den, float(total_exact.sum()) / den, float(ci.mean())

    def smooth_value(self, z, step: int, temperature: float) -> float:
        """The smooth objective of :meth:`smooth_value_and_grad` alone (no gradient), split
        over devices and processes the same way."""
        total, valid = self.smooth_trials(z, step, temperature)
        return float(total.sum()) / max(float(valid.sum()), 1.0)

    def smooth_trials(self, z, step: int, temperature: float, grad: bool = False):
        """Every trial's part of the smooth objective: (weighted smooth sum (n,), valid (n,)),
        and with ``grad`` its forward-mode gradient row in z (n, d) too, in the order of
        :meth:`step_table`: the objective is ``total.sum() / max(valid.sum(), 1)``, its
        gradient ``jac.sum(0)`` over the same. For a spread of the gradient over trials
        (``pure_jax.bench.gradient_check``)."""
        if grad:
            return self._smooth_parts(z, step, temperature)[:3]
        table = self._smooth_table(step, temperature)
        run = lambda zz, t, *a: _smooth_value(self.smooth_cfg, self.space, _freeze(self.base), self.w, zz, *a, t)
        return self._trial_parts(run, (jnp.asarray(z), jnp.float32(temperature)), step, table, (0, 0))

    def _smooth_parts(self, z, step: int, temperature: float, reverse: bool = False):
        """Every trial's (weighted smooth sum, valid, gradient row in z, weighted exact sum, Ci);
        by reverse mode one row, the gradient of the trials' sum (:func:`_smooth_vg_reverse_impl`)."""
        table = self._smooth_table(step, temperature)
        fn = _smooth_vg_reverse if reverse else _smooth_vg
        run = lambda zz, t, *a: fn(self.smooth_cfg, self.space, _freeze(self.base), self.w, zz, *a, t)
        return self._trial_parts(run, (jnp.asarray(z), jnp.float32(temperature)), step, table,
                                 (0, 0, (0, len(self.names)), 0, 0))

    def _smooth_table(self, step: int, temperature: float) -> trials.TrialTable:
        """This process's share of the step's trials, for the smooth objective (temperature > 0)."""
        if not temperature > 0:
            raise ValueError(f"the smooth objective needs a temperature > 0, got {temperature}")
        return self.local(self.step_table(step))

    def exact_population(self, zs, step: int):
        """Exact objective (P,) of each candidate in ``zs`` (P, d) on the step's trials, and
        each one's mean Ci (P,), split and added up as :meth:`smooth_value_and_grad` does."""
        table = self.local(self.step_table(step))
        n_pop = int(np.shape(zs)[0])
        run = lambda zz, *a: _exact_population(self.sim_cfg, self.space, _freeze(self.base), self.w, zz, *a)
        total, valid, ci = self._trial_parts(run, (jnp.asarray(zs),), step, table, ((0, n_pop),) * 3)
        if self.risk == "cvar":
            _, m = stats.per_rider_means(np.where(valid > 0, total, np.nan), self.step_table(step).rider)
            return np.array([stats.cvar(np.nan_to_num(m[:, p], nan=-np.inf)) for p in range(n_pop)]), ci.mean(0)
        return total.sum(0) / np.maximum(valid.sum(0), 1.0), ci.mean(0)

    def _trial_parts(self, run, shared, step: int, table, empty_shapes):
        """Every trial's terms, ``run(*shared, profiles, courses, keys, reference)`` over
        ``table`` (this process's trials, each local device running its share), gathered from
        every process in trial order, as float64. A process with no trials (more processes than
        trials) adds empty float32 arrays of ``empty_shapes``."""
        if len(table.rider):
            parts = shard.concat(shard.over_devices(run, shared, self._inputs(step, table)))
        else:
            parts = tuple(np.zeros(shape, np.float32) for shape in empty_shapes)
        return tuple(np.asarray(x, np.float64) for x in shard.gather(tuple(parts)))

    def _inputs(self, step: int, table):
        """(profiles, courses, keys, no-shared-control reference) of ``table``'s trials."""
        return (trials.take(self.profiles, table.rider), trials.take(self.train_courses, table.course),
                self.keys(table), self.reference(step, table))


def _writer() -> bool:
    """Whether this process writes files (the only one, or process 0 of a jax.distributed job)."""
    return jax.process_index() == 0


def _freeze(d: dict):
    return tuple(sorted(d.items()))


def _sc_results(sim_cfg, names, base, z, prof, courses, keys, temperature):
    params = params_from_z(z, names, dict(base))
    n = keys.shape[0]
    res = sim.batched_rollout(sim_cfg, params, jnp.full(n, sim.MODE_SC, jnp.int32), prof, courses, keys, temperature)
    return res._asdict()


def _smooth_vg_impl(sim_cfg, names, base, w, z, prof, courses, keys, ref, temperature):
    """Each trial's part of the smooth objective's mean and its gradient in z: (weighted smooth
    sum (n,), valid (n,), its Jacobian (n, d), weighted exact sum (n,), Ci (n,)). The host adds
    them up in trial order (:meth:`Problem.smooth_value_and_grad`); forward mode yields every
    trial's gradient row at the cost of their sum's (the count of valid trials is piecewise
    constant in z)."""
    def f(zz):
        res = _sc_results(sim_cfg, names, base, zz, prof, courses, keys, temperature)
        valid = 1.0 - res["diverged"]
        total, valid = objective.per_trial(objective.smooth_terms(res, ref, w, sim_cfg.max_seconds), w, valid)
        total_exact, _ = objective.per_trial(objective.exact_terms(res, ref), w, valid)
        return total, (total, valid, total_exact, res["Ci"])
    jac, (total, valid, total_exact, ci) = jax.jacfwd(f, has_aux=True)(z)
    return total, valid, jac, total_exact, ci


def _smooth_vg_reverse_impl(sim_cfg, names, base, w, z, prof, courses, keys, ref, temperature):
    """:func:`_smooth_vg_impl` by reverse mode: the gradient of the trials' sum (1, d) in place
    of every trial's row (the host adds the rows up either way). The loop runs its full length
    (a while loop has no reverse derivative), each scan period rematerialised."""
    cfg = dataclasses.replace(sim_cfg, early_exit=False, remat=True)

    def f(zz):
        res = _sc_results(cfg, names, base, zz, prof, courses, keys, temperature)
        valid = 1.0 - res["diverged"]
        total, valid = objective.per_trial(objective.smooth_terms(res, ref, w, cfg.max_seconds), w, valid)
        total_exact, _ = objective.per_trial(objective.exact_terms(res, ref), w, valid)
        return jnp.sum(total), (total, valid, total_exact, res["Ci"])
    g, (total, valid, total_exact, ci) = jax.grad(f, has_aux=True)(z)
    return total, valid, g[None], total_exact, ci


def _smooth_value_impl(sim_cfg, names, base, w, z, prof, courses, keys, ref, temperature):
    """:func:`_smooth_vg_impl`'s smooth objective alone, without its gradient: (weighted smooth
    sum (n,), valid (n,)). What one evaluation of the gradient steps' objective costs
    (``pure-jax bench``'s tuner-step ratio)."""
    res = _sc_results(sim_cfg, names, base, z, prof, courses, keys, temperature)
    return objective.per_trial(objective.smooth_terms(res, ref, w, sim_cfg.max_seconds), w, 1.0 - res["diverged"])


_smooth_value = shard.jit(_smooth_value_impl, static_argnums=(0, 1, 2, 3))


# (the compile options depend on the backend: shard.jit asks for them at the first call)
_smooth_vg = shard.jit(_smooth_vg_impl, static_argnums=(0, 1, 2, 3), compiler_options=sim.gradient_compiler_options)
_smooth_vg_reverse = shard.jit(_smooth_vg_reverse_impl, static_argnums=(0, 1, 2, 3))


def _exact_population_impl(sim_cfg, names, base, w, zs, prof, courses, keys, ref):
    """Each trial's part of each candidate's exact objective: (weighted sum (n, P), valid
    (n, P), Ci (n, P)), trial-major, for the host to add up in trial order."""
    n_pop, n = zs.shape[0], keys.shape[0]
    z_all = jnp.repeat(zs, n, axis=0)
    tile = lambda t: jax.tree_util.tree_map(lambda x: jnp.tile(x, (n_pop,) + (1,) * (x.ndim - 1)), t)
    res = _sc_results(sim_cfg, names, base, z_all, tile(prof), tile(courses), tile(keys), jnp.float32(0.0))
    ref_all = objective.Reference(jnp.tile(ref.Tc, n_pop), jnp.tile(ref.lag, n_pop))
    total, valid = objective.per_trial(objective.exact_terms(res, ref_all), w, 1.0 - res["diverged"])
    return tuple(x.reshape(n_pop, n).T for x in (total, valid, res["Ci"]))


_exact_population = shard.jit(_exact_population_impl, static_argnums=(0, 1, 2, 3),
                              compiler_options=sim.loop_compiler_options)


# -- scoring on the validation and test sets ----------------------------------------------
EVAL_CFG = sim.SimConfig()   # validation and test trials: the evaluation horizon (60 s), exact controller


def run_set(tset: sets.TrialSet, labelled: dict[str, dict], desc: str, progress: bool = True,
            cfg: sim.SimConfig = EVAL_CFG, table: trials.TrialTable | None = None,
            no_sc_values: dict | None = None) -> tuple[dict, trials.TrialTable]:
    """Every trial of ``tset`` without shared control (label ``no_sc``, with ``no_sc_values``:
    the node's other settings, e.g. a fixed ``max_speed``) and with each of ``labelled``'s
    parameter values, all on the same trials and noise keys; identical values run once.
    Returns ({label: per-trial results}, the shared-control table)."""
    table = tset.table(sim.MODE_SC) if table is None else table
    # course-major: a chunk's trials end at similar times (its early exit waits for the slowest)
    table = trials.TrialTable(*(np.asarray(x)[np.lexsort((table.trial, table.rider, table.course))] for x in table))
    keys = tset.keys(table)
    courses = tset.courses()
    no_sc_table = table._replace(mode=np.full_like(table.mode, sim.MODE_NO_SC))
    out = {"no_sc": trials.run_trials(cfg, P.controller_params(no_sc_values), tset.profiles, courses, no_sc_table, 0,
                                      desc=f"{desc} [no shared control]", progress=progress, keys=keys)}
    seen: dict = {}
    for label, values in labelled.items():
        frozen = _freeze(P.complete(values))
        if frozen in seen:
            out[label] = out[seen[frozen]]
            continue
        out[label] = trials.run_trials(cfg, P.controller_params(values), tset.profiles, courses, table, 0,
                                       desc=f"{desc} [{label}]", progress=progress, keys=keys)
        seen[frozen] = label
    return out, table


def per_trial_objective(res: dict, no_sc: dict, table: trials.TrialTable, w: objective.Weights,
                        max_seconds: float = EVAL_CFG.max_seconds) -> np.ndarray:
    """The exact objective of every trial against the same trial without shared control
    (NaN where the trial diverged: left out of every mean)."""
    ref = objective.make_reference(no_sc, table.course)
    total, valid = objective.per_trial(objective.exact_terms(res, ref), w, 1.0 - np.asarray(res["diverged"]))
    total = np.asarray(total, np.float64)
    return np.where(np.asarray(valid) > 0, total, np.nan)


def validate_candidates(problem: Problem, candidates: dict[str, dict], progress: bool = True) -> dict:
    """Each candidate's exact objective on the validation set, paired against the defaults'
    on the same trials, with intervals. ``candidates`` holds "defaults" and at most two more."""
    vset = problem.sets[sets.VALIDATION]
    results, table = run_set(vset, candidates, "validation", progress and _writer(), no_sc_values=problem.base)
    clusters = vset.clusters(table)
    j = {lab: per_trial_objective(results[lab], results["no_sc"], table, problem.w) for lab in candidates}
    out = {}
    for lab in candidates:
        entry = {"Ci": stats.mean(results[lab]["Ci"], clusters, np.asarray(results[lab]["diverged"]) <= 0).to_json()}
        if problem.risk == "cvar":   # the worst fifth of riders' mean objective, paired by rider
            value, change = stats.paired_cvar(j["defaults"], j[lab], clusters)
            entry["objective"] = value.to_json()
            if lab != "defaults":
                entry["objective_change"] = {"change": change.to_json()}
        else:
            entry["objective"] = stats.mean(j[lab], clusters).to_json()
            if lab != "defaults":
                d, r = stats.paired_difference(j["defaults"], j[lab], clusters)
                entry["objective_change"] = {"change": d.to_json(), "relative": r.to_json()}
        out[lab] = entry
    out["objective"] = "CVaR (worst 20 % of riders)" if problem.risk == "cvar" else "mean per trial"
    if "grad" in candidates and "es" in candidates:   # the two methods, paired on the same trials
        if problem.risk == "cvar":
            _, d = stats.paired_cvar(j["grad"], j["es"], clusters)
            out["es_vs_grad"] = {"change": d.to_json()}
        else:
            d, r = stats.paired_difference(j["grad"], j["es"], clusters)
            out["es_vs_grad"] = {"change": d.to_json(), "relative": r.to_json()}
    out["no_sc_Ci"] = stats.mean(results["no_sc"]["Ci"], clusters, np.asarray(results["no_sc"]["diverged"]) <= 0).to_json()
    out["trials_per_candidate"] = int(len(table.rider))
    return out


def choose(validation: dict, candidates: Sequence[str]) -> tuple[str, str]:
    """(label to export, why): the candidate with the lowest validation objective if its
    paired change against the defaults lies wholly below zero, else the defaults."""
    tuned = [c for c in candidates if c != "defaults"]
    if not tuned:
        return "defaults", "no method ran"
    best = min(tuned, key=lambda c: validation[c]["objective"]["mean"] if validation[c]["objective"]["mean"] is not None
               else np.inf)
    ch = validation[best]["objective_change"]["change"]
    if ch["high"] is not None and ch["high"] < 0:
        return best, (f"{best} lowers the validation objective by {-ch['mean']:.3f} "
                      f"[{-ch['high']:.3f}, {-ch['low']:.3f}] against the defaults ({ch['n_trials']} paired trials)")
    lo = "n/a" if ch["low"] is None else f"{ch['low']:+.3f}"
    hi = "n/a" if ch["high"] is None else f"{ch['high']:+.3f}"
    return "defaults", (f"no candidate beats the defaults beyond its interval on validation (best: {best}, change "
                        f"{ch['mean']:+.3f} [{lo}, {hi}]); the defaults are exported")


def test_report(problem: Problem, values: dict, exported: str, progress: bool = True) -> dict:
    """The defaults, the exported values and no shared control on the test set, paired, per
    block and pooled, with the claims it supports."""
    tset = problem.sets[sets.TEST]
    results, table = run_set(tset, {"defaults": problem.base, "tuned": values}, "test", progress and _writer(),
                             no_sc_values=problem.base)
    clusters = tset.clusters(table)
    masks = compare.block_masks(table.course, tset.blocks)
    comparison = compare.compare_sets(results, clusters, masks, "defaults", ["tuned"], no_sc="no_sc")
    per_course = compare.compare_sets(results, clusters, compare.block_masks(table.course, [s.name for s in tset.specs]),
                                      "defaults", ["tuned"], no_sc="no_sc")
    per_course.pop(compare.POOLED)
    lines = compare.claims(comparison, "defaults", "tuned")
    if exported == "defaults":
        lines.insert(0, "the exported file is the node's defaults (validation showed no gain): the test figures of "
                        "'tuned' are the defaults'")
    return {"blocks": comparison, "courses": per_course, "claims": lines, "trials_per_set": int(len(table.rider)),
            "intervals_over": "riders" if tset.cluster_by == "rider" else "the rider's trials (one rider)"}


def check_mjx(problem: Problem, values: dict, n: int, progress: bool = True) -> dict:
    """``n`` test trials of the defaults and the exported values again on the MJX backend,
    paired, beside the reduced model's figures on the same trials."""
    tset = problem.sets[sets.TEST]
    full = tset.table(sim.MODE_SC)
    pick = np.linspace(0, len(full.rider) - 1, min(n, len(full.rider))).round().astype(int)
    table = trials.TrialTable(*(np.asarray(x)[pick] for x in full))
    out = {}
    for backend in ("reduced", "mjx"):
        cfg = dataclasses.replace(EVAL_CFG, backend=backend)
        res, _ = run_set(tset, {"defaults": problem.base, "tuned": values}, f"check-mjx [{backend}]",
                         progress and _writer(), cfg=cfg, table=table, no_sc_values=problem.base)
        clusters = tset.clusters(table)
        out[backend] = compare.compare_sets(res, clusters, {compare.POOLED: np.ones(len(pick), bool)}, "defaults",
                                            ["tuned"], no_sc="no_sc")[compare.POOLED]
    out["trials"] = int(len(pick))
    return out


# -- checkpoints -----------------------------------------------------------------------
def _ckpt_path(out_dir, stem):
    return os.path.join(out_dir, f".{stem}.checkpoint.pkl")


def save_checkpoint(path, state: dict) -> None:
    from pure_jax.fileio import atomic_path
    leaves, _ = jax.tree_util.tree_flatten(state["opt"])
    blob = dict(state, opt=[np.asarray(x) for x in leaves])
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            pickle.dump(blob, f)


def load_checkpoint(path, opt_template) -> dict | None:
    if not os.path.exists(path):
        return None
    try:
        with open(path, "rb") as f:
            blob = pickle.load(f)
    except Exception as e:  # noqa: BLE001 - a corrupt checkpoint is an input error
        raise InputError(path, "", f"unreadable checkpoint ({type(e).__name__}); delete it to start afresh") from None
    treedef = jax.tree_util.tree_structure(opt_template)
    blob["opt"] = jax.tree_util.tree_unflatten(treedef, [jnp.asarray(x) for x in blob["opt"]])
    return blob


def rank_last(fit: np.ndarray) -> tuple[np.ndarray, int]:
    """CMA-ES fitness with every non-finite value ranked last (above every finite one), and
    their count: the candidate is kept in the population but can never be chosen."""
    fit = np.asarray(fit, np.float64)
    bad = ~np.isfinite(fit)
    if not bad.any():
        return fit, 0
    worst = np.max(fit[~bad]) if (~bad).any() else 0.0
    return np.where(bad, worst + 1.0 + np.abs(worst), fit), int(bad.sum())


GRADIENT_STEPS = "normalised"   # in the checkpoints' fingerprint: a checkpoint of other steps is not resumed


def gradient_optimizer(lr: float):
    """The gradient method's steps: normalised gradient descent, ``z -= lr * g / |g|`` (optax).

    The gradient's direction is followed, its size is not: over the tuner's 50 s horizon the
    gradient changes by 4 to 200 % when the parameters move by a millionth of their range
    (:mod:`pure_jax.bench.mode_agreement`), so its size is no guide to a step, and its small
    entries not even to their sign (epsilon's at the node's defaults: -0.27 in float32, +0.26 in
    float64). Adam scales every coordinate by its own running size, so such an entry gets as
    long a step as a large steady one (epsilon 0.96 -> 0.944 in ten Adam steps at seed 0);
    here each coordinate moves in proportion to its share of the gradient. On validation
    (``pure-jax tune --group all --method grad``, seeds 0, 1, 2; 1,000 paired trials each) the
    objective's change against the defaults was -0.31, -0.05, -0.41 with these steps against
    -0.14, -0.01, -0.43 with Adam (lr 0.1; :mod:`pure_jax.bench.gradient_steps`, with the riders
    of ``docs/calibration_runs/4_sixteen_loco.yaml``)."""
    import optax
    return optax.normalize_by_update_norm(scale_factor=-float(lr))


def run_method(problem: Problem, method: str, out_dir: str, stem: str, resume: bool, progress: bool = True,
               monitor=None) -> dict:
    """Runs one optimiser to completion (resuming from its checkpoint if asked).

    ``monitor(z)``, when given, scores an iterate on a fixed batch every ``eval_every``
    steps and after the last (the convergence figure)."""
    import optax
    from evosax.algorithms import CMA_ES

    cfg, names = problem.cfg, problem.names
    z0 = jnp.asarray(from_values(P.complete(problem.base), problem.space))
    fingerprint = hashlib.sha256(repr((dataclasses.asdict(cfg), problem.space, method, GRADIENT_STEPS, problem.seed,
                                       stem, sorted(problem.base.items()), tuple(problem.w),
                                       [(s.ids, [c.name for c in s.specs], s.n_trials) for s in problem.sets.values()])
                                      ).encode()).hexdigest()[:16]
    if method == "grad":
        opt = gradient_optimizer(cfg.lr)
        opt_state = opt.init(z0)
    else:
        es = CMA_ES(population_size=cfg.popsize, solution=z0)
        es_params = es.default_params.replace(std_init=cfg.es_sigma)
        opt_state = es.init(jax.random.key(problem.seed), z0, es_params)
    state = {"step": 0, "z": np.asarray(z0), "opt": opt_state, "history": [], "rollouts": 0, "rider_seconds": 0.0,
             "nonfinite": 0, "skipped": 0, "fingerprint": fingerprint, "monitor0": None}
    path = _ckpt_path(out_dir, f"{stem}.{method}")
    if resume:
        loaded = load_checkpoint(path, opt_state)
        if loaded is not None and loaded.get("fingerprint") == fingerprint:
            state = loaded
            print(f"resuming {method} from step {state['step']} ({path})", file=sys.stderr)
        elif loaded is not None:
            print(f"checkpoint {path} is for another job; starting afresh", file=sys.stderr)
    if monitor is not None and state["monitor0"] is None:
        state["monitor0"] = monitor(z0)  # the node's defaults on the monitor batch
    bar = tqdm(total=cfg.steps, initial=state["step"], desc=f"tune {stem} [{method}]", unit="step",
               disable=not (progress and _writer()))
    n_per_step = problem.step_size
    while state["step"] < cfg.steps:
        k = state["step"]
        t0 = time.perf_counter()
        z_old = jnp.asarray(state["z"])
        if method == "grad":
            frac = k / max(cfg.steps - 1, 1)
            temp = cfg.temperature0 * (cfg.temperature1 / cfg.temperature0) ** frac
            value, grad, exactish, ci = problem.smooth_value_and_grad(z_old, k, temp)
            grad = np.asarray(grad)
            bad = int((~np.isfinite(grad)).sum()) + int(not np.isfinite(value))
            entry = {"step": k, "smooth": float(value), "objective": float(exactish), "Ci": float(ci),
                     "temperature": float(temp), "gradient": [float(g) for g in grad], "nonfinite": bad}
            if bad:   # a gradient with a non-finite entry is not stepped on
                z_new, new_opt = z_old, state["opt"]
                entry["skipped"] = True
            else:
                updates, new_opt = opt.update(jnp.asarray(grad, z_old.dtype), state["opt"], z_old)
                z_new = optax.apply_updates(z_old, updates)
            rollouts = n_per_step
            rider_s = n_per_step * cfg.max_seconds * GRADIENT_COST
        else:
            key = jax.random.fold_in(jax.random.key(problem.seed), k)
            pop, ask_state = es.ask(key, state["opt"], es_params)
            fit_raw, ci = problem.exact_population(pop, k)
            fit, bad = rank_last(fit_raw)
            new_opt, _ = es.tell(key, pop, jnp.asarray(fit, jnp.float32), ask_state, es_params)
            z_new = new_opt.mean
            best = int(np.argmin(fit))
            entry = {"step": k, "objective": float(fit[best]), "mean_objective": float(np.mean(fit)),
                     "Ci": float(ci[best]), "nonfinite": bad}
            rollouts = n_per_step * cfg.popsize
            rider_s = rollouts * cfg.max_seconds
        entry["rollouts"] = state["rollouts"] + rollouts
        entry["rider_seconds"] = state["rider_seconds"] + rider_s
        if monitor is not None and ((k + 1) % cfg.eval_every == 0 or k + 1 == cfg.steps):
            entry["monitor"] = monitor(z_new)  # exact objective of the new iterate, fixed batch
        entry["seconds"] = time.perf_counter() - t0
        entry["values"] = {n: float(v) for n, v in zip(names, np.asarray(to_values(jnp.asarray(z_new), problem.space)))}
        state = dict(state, step=k + 1, z=np.asarray(z_new), opt=new_opt, rollouts=state["rollouts"] + rollouts,
                     rider_seconds=state["rider_seconds"] + rider_s, history=state["history"] + [entry],
                     nonfinite=state["nonfinite"] + entry["nonfinite"],
                     skipped=state["skipped"] + int(entry.get("skipped", False)))
        if _writer():
            save_checkpoint(path, state)
        bar.set_postfix(objective=f"{entry['objective']:.3f}", Ci=f"{entry['Ci']:.2f}", nonfinite=state["nonfinite"])
        bar.update(1)
    bar.close()
    if state["nonfinite"]:
        print(f"tune {stem} [{method}]: {state['nonfinite']} non-finite "
              f"{'gradient entries' if method == 'grad' else 'fitness values'}"
              + (f", {state['skipped']} steps skipped" if method == "grad" else ", ranked last"), file=sys.stderr)
    return state


def monitor_scorer(problem: Problem, progress: bool = False):
    """The convergence figure's yardstick: the exact objective (60 s, exact controller) of an
    iterate on a fixed subset of the validation set (its first ``monitor_riders`` riders on
    every validation course, the first trial), against the same trials without shared control."""
    vset = problem.sets[sets.VALIDATION]
    full = vset.table(sim.MODE_SC)
    keep = (full.rider < problem.cfg.monitor_riders) & (full.trial == 0)
    table = trials.TrialTable(*(np.asarray(x)[keep] for x in full))
    table = trials.TrialTable(*(np.asarray(x)[np.lexsort((table.rider, table.course))] for x in table))
    keys = vset.keys(table)
    courses = vset.courses()
    no_sc = trials.run_trials(EVAL_CFG, P.controller_params(problem.base), vset.profiles, courses,
                              table._replace(mode=np.full_like(table.mode, sim.MODE_NO_SC)), 0, progress=False, keys=keys)

    def score(z) -> float:
        values = export_values(np.asarray(z), problem.space, problem.base)
        res = trials.run_trials(EVAL_CFG, P.controller_params(values), vset.profiles, courses, table, 0,
                                progress=progress, keys=keys)
        return float(np.nanmean(per_trial_objective(res, no_sc, table, problem.w)))
    score.trials = int(len(table.rider))
    return score


def _save_figure(fig, path: str) -> None:
    """Lays out ``fig`` and writes it as a PNG atomically (whole or not at all)."""
    import matplotlib.pyplot as plt
    from pure_jax.fileio import atomic_path
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


def convergence_figure(histories: dict, path: str, n_monitor: int) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for method, (start, hist) in histories.items():
        pts = [(0, start)] + [(h["rider_seconds"] / 1e3, h["monitor"]) for h in hist if "monitor" in h]
        ax.plot(*zip(*pts), "o-", label={"grad": "gradient (smooth loop, normalised steps)",
                                         "es": "CMA-ES (evosax, exact loop)"}[method])
    ax.set_xlabel(f"simulation spent (thousand rider-seconds; a gradient rollout counted {GRADIENT_COST:g}x)")
    ax.set_ylabel(f"exact objective, {n_monitor} validation trials")
    ax.grid(alpha=0.3)
    ax.legend()
    _save_figure(fig, path)


def test_figure(test: dict, path: str, title: str) -> None:
    """Per block, the paired change of Ci (absolute) and Tc (relative) of the exported file
    against the defaults, with 95 % intervals."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    blocks = list(test["blocks"])
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    for ax, (metric, kind, label) in zip(axes, (("Ci", "change", "Ci change per trial"),
                                                 ("Tc", "relative", "Tc change (%)"))):
        k = 100.0 if kind == "relative" else 1.0
        for i, b in enumerate(blocks):
            ch = test["blocks"][b]["vs_defaults"]["tuned"][metric][kind]
            if ch["mean"] is None:
                continue
            lo = ch["low"] if ch["low"] is not None else ch["mean"]
            hi = ch["high"] if ch["high"] is not None else ch["mean"]
            ax.errorbar([k * ch["mean"]], [i], xerr=[[k * (ch["mean"] - lo)], [k * (hi - ch["mean"])]], fmt="o",
                        color="black" if b == compare.POOLED else "tab:blue", capsize=3)
        ax.axvline(0.0, color="grey", lw=0.8)
        ax.set_yticks(range(len(blocks)), blocks)
        ax.set_xlabel(label + ", tuned - defaults")
        ax.grid(alpha=0.3, axis="x")
    fig.suptitle(title, fontsize=10)
    _save_figure(fig, path)


def _pooled(test: dict, metric: str, kind: str = "change") -> stats.Interval | None:
    ch = test["blocks"][compare.POOLED]["vs_defaults"]["tuned"][metric][kind]
    if ch["mean"] is None:
        return None
    return stats.Interval(ch["mean"], np.nan if ch["low"] is None else ch["low"],
                          np.nan if ch["high"] is None else ch["high"], ch["n_trials"], ch["n_riders"])


def summary_lines(stem: str, test: dict) -> list[str]:
    """The pooled test-set change of Ci, Tc and intrusiveness, with intervals and counts."""
    fig = test["blocks"][compare.POOLED]["figures"]
    out = []
    for metric, fmt in (("Ci", ".2f"), ("Tc", ".1f"), ("intrusiveness", ".3f")):
        d, r = _pooled(test, metric), _pooled(test, metric, "relative")
        if d is None:
            continue
        a, b = fig["defaults"][metric], fig["tuned"][metric]
        out.append(f"test {metric} {a['mean']:{fmt}} -> {b['mean']:{fmt}}: change {d.text('+' + fmt)}, "
                   f"{r.text('+.1f', pct=True)} ({_behind(test, d)}; 95 % intervals)")
    nf = test["blocks"][compare.POOLED]["figures"]
    out.append(f"test falls {nf['defaults']['fell']} -> {nf['tuned']['fell']}, unfinished {nf['defaults']['unfinished']} "
               f"-> {nf['tuned']['unfinished']}; no shared control Ci {nf['no_sc']['Ci']['mean']:.2f}")
    return [f"{stem}: {line}" for line in out]


def _behind(test: dict, iv: stats.Interval) -> str:
    """What stands behind an interval: trials and riders, or one rider's trials."""
    if test["intervals_over"] == "riders":
        return f"{iv.n_trials} trials, {iv.n_riders} riders"
    return f"{iv.n_trials} trials of one rider, resampled by course and trial"


def write_report(path: str, stem: str, prov: dict, figures: Sequence[str]) -> None:
    """A one-page Markdown report: what was exported and why, the test figures per block with
    intervals, where the file is worse, and the sets behind it."""
    from pure_jax.fileio import write_text
    test = prov["test"]
    L = [f"# pure-jax tuning report: {stem}", "",
         f"Exported: **{prov['method']}** ({prov['why']}).", "",
         "Parameters: " + ", ".join(f"`{n}` {prov['exported'][n]:.4g} (defaults {prov['defaults'][n]:.4g})"
                                    for n in prov["tuned_names"]), "",
         f"## Test set ({test['trials_per_set']} trials per parameter set; never used to choose)", "",
         f"Paired differences (exported - defaults) on the same riders, courses and noise; 95 % intervals "
         f"by a cluster bootstrap over {test['intervals_over']}.", "",
         "| block | no S-C Ci | defaults Ci | tuned Ci | Ci change | Tc change | intrusiveness change | falls d/t | unfinished d/t |",
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for b, e in test["blocks"].items():
        f, v = e["figures"], e["vs_defaults"]["tuned"]
        iv = lambda m, kind="change", k=1.0, fmt="+.2f": _cell(v[m][kind], k, fmt)
        L.append(f"| {b} | {_cell(f['no_sc']['Ci'], fmt='.2f')} | {_cell(f['defaults']['Ci'], fmt='.2f')} | "
                 f"{_cell(f['tuned']['Ci'], fmt='.2f')} | {iv('Ci')} | {iv('Tc', 'relative', 100, '+.1f')} % | "
                 f"{iv('intrusiveness', fmt='+.3f')} | {f['defaults']['fell']}/{f['tuned']['fell']} | "
                 f"{f['defaults']['unfinished']}/{f['tuned']['unfinished']} |")
    L += ["", "Findings:", ""] + [f"- {c}" for c in test["claims"]] + [""]
    for fig_path in figures:
        L += [f"![{os.path.basename(fig_path)}]({os.path.basename(fig_path)})", ""]
    L += ["## Validation (chooses what is exported)", "",
          "| candidate | objective | change vs defaults | Ci |", "| --- | --- | --- | --- |"]
    for c in prov["candidates"]:
        v = prov["validation"][c]
        ch = v.get("objective_change", {}).get("change")
        L.append(f"| {c} | {_cell(v['objective'], fmt='.3f')} | {_cell(ch, fmt='+.3f') if ch else '-'} | "
                 f"{_cell(v['Ci'], fmt='.2f')} |")
    L += ["", f"{prov['validation']['trials_per_candidate']} trials per candidate."]
    if "es_vs_grad" in prov["validation"]:
        rs = prov["rider_seconds"]
        L += ["", f"CMA-ES against the gradient method, paired on validation: objective change "
                  f"{_cell(prov['validation']['es_vs_grad']['change'], fmt='+.3f')}; simulation spent: gradient "
                  f"{rs['grad'] / 1e3:.0f}k rider-seconds (a gradient rollout counted {GRADIENT_COST:g}x), CMA-ES "
                  f"{rs['es'] / 1e3:.0f}k."]
    L += ["", "## Sets", "",
          "| set | riders | courses | trials | noise stream |", "| --- | --- | --- | --- | --- |"]
    for name, s in prov["sets"].items():
        L.append(f"| {name} | {s['riders']} | {', '.join(s['courses'])} | {s['trials']} | {s['noise_stream']} |")
    if prov.get("folds"):
        L += ["", prov["folds"]]
    if prov.get("pareto"):
        L += ["", f"## Ci / Tc front ({len(prov['pareto']['front'])} files, chosen on validation)", "",
              "| file | time weight | validation Ci | validation Tc change | test Ci change | test Tc change |",
              "| --- | --- | --- | --- | --- | --- |"]
        for j, e in enumerate(prov["pareto"]["front"]):
            L.append(f"| {stem}_pareto_{j}.yaml | {e['time_weight']:.3g} | {_cell(e['validation']['Ci'])} | "
                     f"{_cell(e['validation']['Tc_relative'], 100, '+.1f')} % | "
                     f"{_cell(e['test']['Ci_change']['change'], fmt='+.2f')} | "
                     f"{_cell(e['test']['Tc_change']['relative'], 100, '+.1f')} % |")
        L += ["", f"![{stem}_pareto.png]({stem}_pareto.png)"]
    if prov.get("check_mjx"):
        m = prov["check_mjx"]
        L += ["", f"## MJX check ({m['trials']} test trials, both backends)", ""]
        for backend in ("reduced", "mjx"):
            v = m[backend]["vs_defaults"]["tuned"]
            L.append(f"- {backend}: Ci change {_cell(v['Ci']['change'], fmt='+.2f')}, "
                     f"Tc change {_cell(v['Tc']['relative'], 100, '+.1f')} %")
    cal = prov.get("calibration") or {}
    L += ["", f"Riders drawn with the rider calibration {cal.get('file', '?')} (sha256 {cal.get('sha256', '?')})"
              + (", each rider's constants drawn from its fitted uncertainty." if cal.get("randomised") else ".")]
    L += ["", f"{prov['software']}, {prov['date']}, seed {prov['seed']}, "
              f"{prov['wall_seconds']:.0f} s wall. Full provenance: {stem}.json.", ""]
    write_text(path, "\n".join(L))


def _cell(iv, k: float = 1.0, fmt: str = ".2f") -> str:
    if not iv or iv.get("mean") is None:
        return "n/a"
    lo = "n/a" if iv["low"] is None else f"{k * iv['low']:{fmt}}"
    hi = "n/a" if iv["high"] is None else f"{k * iv['high']:{fmt}}"
    return f"{k * iv['mean']:{fmt}} [{lo}, {hi}]"


def pareto_weights(w: objective.Weights, k: int) -> list[objective.Weights]:
    """``k`` objective weightings along the Ci / Tc trade-off: the time weight from a quarter
    to four times the group's (geometric), everything else as the group's."""
    if k == 1:
        return [w]
    return [w._replace(time=float(w.time * 4.0 ** (2 * i / (k - 1) - 1))) for i in range(k)]


def nondominated(points: Sequence[tuple[float, float]]) -> list[int]:
    """Indices of the points (both coordinates lower is better) that no other point beats in
    both, in order of the first coordinate."""
    keep = []
    for i, (a, b) in enumerate(points):
        if not any((c <= a and d <= b) and (c < a or d < b) for j, (c, d) in enumerate(points) if j != i):
            keep.append(i)
    return sorted(keep, key=lambda i: points[i][0])


def pareto_front(problem: Problem, k: int, out_dir: str, stem: str, args, progress: bool = True) -> dict:
    """``k`` CMA-ES runs along :func:`pareto_weights`, their results scored on the validation
    set (mean Ci and the paired relative change of Tc against the defaults), the front drawn
    from those validation figures, each front file's test figures beside it; writes
    ``STEM_pareto_I.yaml`` for each front file and ``STEM_pareto.png``."""
    runs = []
    for i, w in enumerate(pareto_weights(problem.w, k)):
        p = Problem(problem.cfg, problem.sets, problem.names, problem.base, w, problem.seed,
                    dict(zip(problem.space.names, zip(problem.space.lo, problem.space.hi))), problem.risk)
        st = run_method(p, "es", out_dir, f"{stem}.pareto{i}", args.resume, progress)
        runs.append((w, export_values(st["z"], p.space, p.base)))
    vset = problem.sets[sets.VALIDATION]
    labelled = {"defaults": problem.base, **{f"w{i}": v for i, (_, v) in enumerate(runs)}}
    vres, vtable = run_set(vset, labelled, "pareto validation", progress and _writer(), no_sc_values=problem.base)
    vcl = vset.clusters(vtable)
    figs = {}
    for lab in labelled:
        f = compare.figures(vres[lab], vcl)
        tc = compare.paired(vres["defaults"], vres[lab], vcl)["Tc"]["relative"]
        figs[lab] = {"Ci": f["Ci"], "Tc_relative": tc}
    pts = [(figs[f"w{i}"]["Ci"]["mean"], figs[f"w{i}"]["Tc_relative"]["mean"] or 0.0) for i in range(len(runs))]
    distinct = {}   # runs that ended at the same values are one file
    for i, (_, v) in enumerate(runs):
        distinct.setdefault(_freeze({n: v[n] for n in problem.names}), i)
    keep = sorted(distinct.values())
    front = [keep[j] for j in nondominated([pts[i] for i in keep])]
    tset = problem.sets[sets.TEST]
    front_files = {f"front{j}": runs[i][1] for j, i in enumerate(front)}
    tres, ttable = run_set(tset, {"defaults": problem.base, **front_files}, "pareto test", progress and _writer(),
                           no_sc_values=problem.base)
    tcl = tset.clusters(ttable)
    out = {"weights": [w._asdict() for w, _ in runs], "validation": figs, "front": []}
    for j, i in enumerate(front):
        lab = f"front{j}"
        pair = compare.paired(tres["defaults"], tres[lab], tcl)
        entry = {"run": i, "time_weight": runs[i][0].time, "values": {n: runs[i][1][n] for n in problem.names},
                 "validation": figs[f"w{i}"], "test": {"Ci": compare.figures(tres[lab], tcl)["Ci"],
                                                       "Ci_change": pair["Ci"], "Tc_change": pair["Tc"]}}
        out["front"].append(entry)
        if _writer():
            r = pair["Ci"]["relative"]
            t = pair["Tc"]["relative"]
            header = [f"pure-jax Pareto file {j} of {len(front)} · {stem} · time weight {runs[i][0].time:.3g}",
                      f"test set vs defaults: Ci {_pct(r)}, Tc {_pct(t)} (95 % intervals)"]
            P.write_params(os.path.join(out_dir, f"{stem}_pareto_{j}.yaml"),
                           {**getattr(args, "_fixed", {}), **entry["values"]}, None, header)
    if _writer():
        pareto_figure(out, figs, os.path.join(out_dir, f"{stem}_pareto.png"), stem)
    return out


def _pct(iv: dict) -> str:
    if iv["mean"] is None:
        return "n/a"
    e = lambda x: "n/a" if x is None else f"{100 * x:+.1f}"
    return f"{100 * iv['mean']:+.1f} [{e(iv['low'])}, {e(iv['high'])}] %"


def pareto_figure(front: dict, figs: dict, path: str, stem: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    def dot(f, **kw):
        ci, tc = f["Ci"], f["Tc_relative"]
        x, y = 100 * (tc["mean"] or 0.0), ci["mean"]
        xe = [[100 * ((tc["mean"] or 0) - (tc["low"] if tc["low"] is not None else tc["mean"] or 0))],
              [100 * ((tc["high"] if tc["high"] is not None else tc["mean"] or 0) - (tc["mean"] or 0))]]
        ye = [[y - (ci["low"] if ci["low"] is not None else y)], [(ci["high"] if ci["high"] is not None else y) - y]]
        ax.errorbar([x], [y], xerr=xe, yerr=ye, capsize=3, **kw)
    for lab, f in figs.items():
        if lab != "defaults":
            dot(f, fmt="o", color="lightgray")
    for e in front["front"]:
        dot(e["validation"], fmt="o", color="tab:blue")
        ax.annotate(f"time {e['time_weight']:.2g}", (100 * (e["validation"]["Tc_relative"]["mean"] or 0),
                                                     e["validation"]["Ci"]["mean"]), fontsize=8,
                    xytext=(4, 4), textcoords="offset points")
    dot(figs["defaults"], fmt="s", color="black", label="node's defaults")
    ax.set_xlabel("Tc change against the defaults (%), validation")
    ax.set_ylabel("mean Ci per trial, validation")
    ax.set_title(f"{stem}: Ci / Tc front (blue), 95 % intervals", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend()
    _save_figure(fig, path)


def tune_one(stem: str, group: str, job_sets: dict, args, cfg: TuneConfig, names, out_dir, base: dict,
             bounds: dict, progress=True, folds_note: str | None = None) -> dict:
    weights = objective.parse_weights(getattr(args, "weights", None) or "", objective.GROUP_WEIGHTS[group])
    problem = Problem(cfg, job_sets, names, base, weights, args.seed, bounds, getattr(args, "risk", "mean"))
    methods = ("grad", "es") if args.method == "both" else (args.method,)
    t0 = time.perf_counter()
    monitor = monitor_scorer(problem)
    states = {m: run_method(problem, m, out_dir, stem, args.resume, progress, monitor) for m in methods}
    candidates = {"defaults": dict(problem.base)}
    for m in methods:
        candidates[m] = export_values(states[m]["z"], problem.space, problem.base)
    print(f"{stem}: validation: {', '.join(candidates)} on the same trials...", file=sys.stderr)
    validation = validate_candidates(problem, candidates, progress)
    chosen, why = choose(validation, list(candidates))
    print(f"{stem}: {why}", file=sys.stderr)
    tuned = candidates[chosen]
    print(f"{stem}: test set: defaults, exported file and no shared control on the same trials...", file=sys.stderr)
    test = test_report(problem, tuned, chosen, progress)
    mjx = check_mjx(problem, tuned, args.check_mjx, progress) if getattr(args, "check_mjx", 0) else None
    pareto = pareto_front(problem, args.pareto, out_dir, stem, args, progress) if getattr(args, "pareto", 0) else None
    elapsed = time.perf_counter() - t0
    desc = describe_sets(job_sets, cfg)
    desc[sets.TRAIN]["trials_per_step"] = problem.step_size
    provenance = {
        "group": group, "rider": stem if stem != group else None, "method": chosen, "why": why,
        "methods_run": list(methods), "tuned_names": list(names), "fixed": getattr(args, "_fixed", {}),
        "bounds": {n: [lo, hi] for n, lo, hi in zip(problem.space.names, problem.space.lo, problem.space.hi)},
        "seed": args.seed, "objective": objective.__doc__.strip().splitlines()[0], "risk": problem.risk,
        "weights": weights._asdict(), "config": dataclasses.asdict(cfg), "software": f"pure-jax {__version__}",
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "defaults": {n: P.complete(problem.base)[n] for n in names}, "exported": {n: tuned[n] for n in names},
        "sets": desc, "folds": folds_note, "candidates": list(candidates), "validation": validation, "test": test,
        "check_mjx": mjx, "pareto": pareto, "history": {m: s["history"] for m, s in states.items()},
        "monitor": {"trials": monitor.trials, "defaults": states[methods[0]]["monitor0"],
                    **{m: states[m]["history"][-1].get("monitor") for m in methods}},
        "rollouts": {m: s["rollouts"] for m, s in states.items()},
        "rider_seconds": {m: s["rider_seconds"] for m, s in states.items()},
        "nonfinite": {m: {"count": s["nonfinite"], "skipped_steps": s["skipped"]} for m, s in states.items()},
        "calibration": calibration.describe(),
        "wall_seconds": elapsed,
    }
    lines = summary_lines(stem, test)
    d_ci, r_ci = _pooled(test, "Ci"), _pooled(test, "Ci", "relative")
    r_tc = _pooled(test, "Tc", "relative")
    header = [f"pure-jax tuned parameters · {'rider ' + stem if stem != group else 'group ' + group} · "
              f"{chosen} · seed {args.seed}",
              (f"test set, against the node's defaults on the same trials ({_behind(test, d_ci)}): "
               f"Ci {r_ci.text('+.1f', pct=True)}, Tc {r_tc.text('+.1f', pct=True)} (95 % intervals)")
              if d_ci is not None and r_ci is not None and r_tc is not None else "test set: no figures",
              f"pure-jax {__version__}, {provenance['date']}; report {stem}_report.md, provenance {stem}.json"]
    if not _writer():   # with jax.distributed every process has the same result; process 0 writes it
        return provenance
    conv = os.path.join(out_dir, f"{stem}_convergence.png")
    testfig = os.path.join(out_dir, f"{stem}_test.png")
    convergence_figure({m: (s["monitor0"], s["history"]) for m, s in states.items()}, conv, monitor.trials)
    test_figure(test, testfig, f"{stem}: exported ({chosen}) vs defaults, test set, 95 % intervals")
    write_report(os.path.join(out_dir, f"{stem}_report.md"), stem, provenance, [testfig, conv])
    # Only the tuned names (others are the node's defaults or fixed) go into the node's file.
    fixed = getattr(args, "_fixed", {})
    P.write_params(os.path.join(out_dir, f"{stem}.yaml"), {**fixed, **{n: tuned[n] for n in names}}, provenance,
                   header)
    for m in list(methods) + [f"pareto{i}.es" for i in range(getattr(args, "pareto", 0) or 0)]:
        try:
            os.remove(_ckpt_path(out_dir, f"{stem}.{m}"))
        except FileNotFoundError:
            pass
    print(f"{stem}: exported {chosen}: " + ", ".join(f"{n} {tuned[n]:.4g}" for n in names))
    for line in lines:
        print(line)
    for c in test["claims"]:
        if not c.startswith("pooled"):
            print(f"{stem}: {c}")
    return provenance


def main(args) -> int:
    fixed = parse_fix(getattr(args, "fix", None))
    bounds = parse_bounds(getattr(args, "bounds", None))
    names = tuple(args.params or [n for n in P.DEFAULT_TUNED if n not in fixed])
    for n in names:
        if n not in P.LIVE_PARAMS:
            raise InputError("--params", n, f"unknown parameter (choose from {', '.join(P.LIVE_PARAMS)})")
    if len(set(names)) != len(names):
        raise InputError("--params", "", "a parameter is named twice")
    for n in fixed:
        if n in names:
            raise InputError("--fix", n, "is also tuned (--params): fix it or tune it")
    for n in bounds:
        if n not in names:
            raise InputError("--bounds", n, "is not a tuned parameter")
    if not names:
        raise InputError("--fix", "", "every parameter is fixed: nothing to tune")
    objective.parse_weights(args.weights or "", objective.GROUP_WEIGHTS[args.group])  # refuse a bad flag early
    cfg = TuneConfig.quick() if args.quick else TuneConfig()
    if getattr(args, "budget", None) is not None:
        if not (math.isfinite(args.budget) and args.budget > 0):
            raise InputError("--budget", "", f"must be a positive number of minutes, got {args.budget}")
        cfg = cfg.scaled(args.budget)
    if args.steps is not None:
        if args.steps < 1:
            raise InputError("--steps", "", f"must be at least 1, got {args.steps}")
        cfg = dataclasses.replace(cfg, steps=args.steps)
    if getattr(args, "pareto", 0) and args.pareto < 0:
        raise InputError("--pareto", "", f"must be at least 0, got {args.pareto}")
    if getattr(args, "check_mjx", 0) and args.check_mjx < 0:
        raise InputError("--check-mjx", "", f"must be at least 0, got {args.check_mjx}")
    if args.per_rider and not args.riders_file:
        raise InputError("--per-rider", "", "needs --riders-file")
    base = {**P.defaults(), **fixed}
    args._fixed = fixed
    if args.riders_file:
        ids, profiles = rider_profile.load_riders_csv(args.riders_file)
        if args.per_rider:
            os.makedirs(args.out, exist_ok=True)
            for i, rid in enumerate(ids):
                one = jax.tree_util.tree_map(lambda x: jnp.asarray(x)[i:i + 1], profiles)
                grp = rider_profile.GROUPS[int(profiles.group[i])]
                tune_one(rid, grp, rider_sets(cfg, rid, one, args.seed), args, cfg, names, args.out, base, bounds)
            return 0
        job = file_sets(cfg, ids, profiles, args.seed, args.riders_file)
        note = ("rider file split into 3 folds by a seeded permutation: training "
                f"{', '.join(job[sets.TRAIN].ids)}; validation {', '.join(job[sets.VALIDATION].ids)}; "
                f"test {', '.join(job[sets.TEST].ids)}")
        os.makedirs(args.out, exist_ok=True)
        tune_one(args.group, args.group, job, args, cfg, names, args.out, base, bounds, folds_note=note)
        return 0
    os.makedirs(args.out, exist_ok=True)
    tune_one(args.group, args.group, group_sets(cfg, args.group, args.seed), args, cfg, names, args.out, base, bounds)
    if _writer():
        print(f"wrote {os.path.join(args.out, args.group + '.yaml')}, .json, _report.md and figures")
    return 0


# -- `pure-jax objective`: the tuner's own objective, for a user to inspect -----------------
def objective_main(args) -> int:
    """The tuner's objective (its trials, horizon, precision and weights) at each parameter
    file; with ``--grad`` its gradient in the node's units."""
    from pure_jax.fileio import write_json

    files = list(args.params)
    values = [P.complete(P.load_params(f)) for f in files]
    cfg = TuneConfig.quick() if args.quick else TuneConfig()
    temperature = float(args.temperature)
    if not (math.isfinite(temperature) and temperature >= 0):
        raise InputError("--temperature", "", f"must be a finite number >= 0, got {args.temperature}")
    if args.grad and temperature <= 0:
        raise InputError("--grad", "", "the gradient is the smooth objective's: give --temperature T > 0 "
                                      "(the tuner's schedule runs 0.05 -> 0.005)")
    if args.reverse and not args.grad:
        raise InputError("--reverse", "", "needs --grad")
    if args.batch == sets.VALIDATION and (args.grad or temperature > 0):
        raise InputError("--batch", "validation", "the tuner scores validation with the exact objective alone: "
                                                  "use --temperature 0 without --grad")
    weights = objective.parse_weights(args.weights or "", objective.GROUP_WEIGHTS[args.group])
    names = P.DEFAULT_TUNED
    problem = Problem(cfg, group_sets(cfg, args.group, args.seed), names, P.defaults(), weights, args.seed)
    zs = np.stack([from_values(v, problem.space) for v in values])
    out = {"group": args.group, "batch": args.batch, "params_files": files, "temperature": temperature,
           "weights": weights._asdict(), "seed": args.seed}
    if args.batch == sets.VALIDATION:
        vset = problem.sets[sets.VALIDATION]
        labelled = {f"file{i}": v for i, v in enumerate(values)}
        results, table = run_set(vset, labelled, "validation", progress=True, no_sc_values=problem.base)
        js = [per_trial_objective(results[k], results["no_sc"], table, weights) for k in labelled]
        clusters = vset.clusters(table)
        out.update(values=[float(np.nanmean(j)) for j in js],
                   intervals=[stats.mean(j, clusters).to_json() for j in js], trials=int(len(table.rider)),
                   horizon_s=EVAL_CFG.max_seconds, nonfinite=int(sum((~np.isfinite(j)).sum() for j in js)))
    elif temperature == 0:
        fit, ci = problem.exact_population(jnp.asarray(zs), 0)
        out.update(values=[float(f) for f in fit], Ci=[float(c) for c in ci], trials=problem.step_size,
                   horizon_s=cfg.max_seconds, nonfinite=int((~np.isfinite(fit)).sum()))
    else:
        vals, grads, exact, bad = [], [], [], 0
        for z in zs:
            if args.grad:
                v, g, e, _ = problem.smooth_value_and_grad(z, 0, temperature, reverse=args.reverse)
                g_node = np.asarray(g, np.float64) / dvalues_dz(z, problem.space)
                bad += int((~np.isfinite(g_node)).sum()) + int(not np.isfinite(v))
                grads.append({n: float(x) for n, x in zip(names, g_node)})
                exact.append(float(e))
            else:
                v = problem.smooth_value(z, 0, temperature)
                bad += int(not np.isfinite(v))
            vals.append(float(v))
        out.update(values=vals, trials=problem.step_size, horizon_s=cfg.max_seconds, nonfinite=bad)
        if args.grad:
            out.update(grad=grads, exact_values=exact, mode="reverse" if args.reverse else "forward")
    out["calibration"] = calibration.describe()
    write_json(args.json, out)
    for i, f in enumerate(files):
        line = f"{f}: objective {out['values'][i]:.5g}"
        if "grad" in out:
            line += "  d/d: " + ", ".join(f"{n} {out['grad'][i][n]:+.4g}" for n in names)
        print(line)
    print(f"{out['trials']} trials ({args.batch}, {out['horizon_s']:g} s, temperature {temperature:g}); "
          f"non-finite: {out['nonfinite']}; wrote {args.json}")
    return 0
