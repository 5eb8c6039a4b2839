"""Batches of simulated trials: build them, run them in fixed-size chunks, summarise them.

A trial is (rider, course, trial index, mode). Paired modes share one noise key,
so "with" and "without shared control" meet the same rider noise (common random
numbers: differences between modes are the controller's, not the dice's).
Chunks have one fixed size so the rollout compiles once; the last chunk is padded
by repeating trials, and the padding is dropped before summarising.
"""
from __future__ import annotations

import math
import sys
from typing import Any, NamedTuple, Sequence

import jax
import jax.numpy as jnp
import numpy as np
from tqdm.auto import tqdm

from pure_jax import shard, sim
from pure_jax.params import ControllerParams
from pure_jax.world import course as world_course

#: The figures `evaluate` and `study` report for every group of trials (formats.md), plus ours.
SUMMARY_KEYS = ("Ci", "Tc", "Ct", "Cm", "failures", "completed")
EXTRA_KEYS = ("intrusiveness", "oscillation", "lean_effort", "lean_reversals_per_s", "alarm_fraction")


class TrialTable(NamedTuple):
    """Index arrays (one entry per trial) into riders, courses, trial numbers and modes."""

    rider: np.ndarray
    course: np.ndarray
    trial: np.ndarray
    mode: np.ndarray


def trial_table(n_riders: int, n_courses: int, n_trials: int, modes: Sequence[int]) -> TrialTable:
    r, c, k, m = np.meshgrid(np.arange(n_riders), np.arange(n_courses), np.arange(n_trials), np.asarray(modes),
                             indexing="ij")
    return TrialTable(r.ravel(), c.ravel(), k.ravel(), m.ravel())


def take(tree, idx):
    return jax.tree_util.tree_map(lambda x: jnp.asarray(x)[idx], tree)


def trial_keys(seed: int, table: TrialTable, base: jax.Array | None = None) -> jax.Array:
    """One key per trial, ``fold_in`` of (rider, course, trial) into ``base`` (default
    ``key(seed)``): never of the mode or the parameters, so every mode and parameter set
    meets the same noise on the same trial (common random numbers)."""
    base = jax.random.key(seed) if base is None else base
    fold = jax.vmap(lambda r, c, k: jax.random.fold_in(jax.random.fold_in(jax.random.fold_in(base, r), c), k))
    return fold(jnp.asarray(table.rider), jnp.asarray(table.course), jnp.asarray(table.trial))


def run_trials(cfg: sim.SimConfig, params: ControllerParams, profiles, courses, table: TrialTable, seed: int,
               chunk: int = 256, desc: str = "trials", progress: bool = True,
               keys: jax.Array | None = None, weave: bool = False) -> dict[str, np.ndarray]:
    """Runs every trial of ``table``; returns TrialResult fields as numpy arrays (one entry per trial).

    The batch is split over all local devices (:func:`pure_jax.sim.batched_rollout`), and
    between processes when ``jax.distributed`` is running; every process returns the whole
    result, bit-identical on 1 or N devices and processes. ``chunk`` is the number of trials
    *per device* in one call, so each device's program has the same shape whatever the
    device count. ``keys`` (one per trial) replaces the keys of ``trial_keys(seed, table)``.
    ``weave``: also each trial's sideways oscillation amplitude (m/s, :mod:`optimise.weave`),
    from the robot's velocity recorded once per scan period, as ``"weave"``.
    """
    n_all = len(table.rider)
    keys_all = trial_keys(seed, table) if keys is None else keys
    mine = shard.process_slice(n_all)
    idx_mine = np.arange(n_all)[mine]
    n = len(idx_mine)
    n_dev = shard.n_local()
    chunk = max(1, min(chunk, n)) * n_dev  # per-device shape independent of the device count
    n_chunks = math.ceil(n / chunk) if n else 0
    out: list[Any] = []
    bar = tqdm(total=n, desc=desc, unit="trial", disable=not progress, leave=False)
    for i in range(n_chunks):
        idx = idx_mine[np.arange(i * chunk, (i + 1) * chunk) % n]  # pad the last chunk by wrapping around
        inputs = (jnp.asarray(table.mode[idx], jnp.int32), take(profiles, table.rider[idx]),
                  take(courses, table.course[idx]), keys_all[idx])
        valid = min(chunk, n - i * chunk)
        if weave:
            res, traj = jax.device_get(sim.batched_rollout(cfg, params, *inputs, record=True))
            res = res._asdict()
            res["weave"] = _weave_amplitudes(cfg, traj, valid)
        else:
            res = jax.device_get(sim.batched_rollout(cfg, params, *inputs))._asdict()  # over the local devices
        out.append({k: np.asarray(x)[:valid] for k, x in res.items()})
        bar.update(valid)
    bar.close()
    merged = shard.gather({k: np.concatenate([o[k] for o in out]) for k in out[0]})
    _report_cull_misses(cfg, merged, desc)
    return merged


def _weave_amplitudes(cfg: sim.SimConfig, traj, valid: int) -> np.ndarray:
    from optimise.weave import lateral_amplitude
    vel, done = np.asarray(traj.vel), np.asarray(traj.done)
    hz = cfg.control_hz / cfg.scan_every
    return np.array([lateral_amplitude(vel[j], int(np.argmax(done[j])) + 1 if done[j].any() else len(done[j]), hz)
                     for j in range(valid)] + [np.nan] * (len(vel) - valid))


def _report_cull_misses(cfg: sim.SimConfig, results: dict[str, np.ndarray], desc: str) -> None:
    """One line on stderr when some trial had scan periods the cull could not keep exact (the
    course packs more boxes near the robot than ``cull_boxes`` / ``contact_boxes`` keep): their
    results may differ from the full scan's; a larger cull (or 0, every box) removes it."""
    misses = np.asarray(results["cull_misses"])
    hit = misses > 0
    if hit.any():
        print(f"pure-jax: warning: {desc}: {int(hit.sum())} of {len(misses)} trials had {int(misses.sum())} scan "
              f"periods with more boxes near the robot than the cull keeps (cull_boxes={cfg.cull_boxes}, "
              f"contact_boxes={cfg.contact_boxes}); those periods may differ from a full scan", file=sys.stderr)


def summarise(results: dict[str, np.ndarray], mask: np.ndarray | None = None) -> dict[str, float]:
    """Means per trial (formats.md): Tc over completed trials, the rest over all trials that
    did not diverge; diverged trials are counted and left out of every mean."""
    n_all = len(results["Ci"])
    mask = np.ones(n_all, bool) if mask is None else np.asarray(mask, bool)
    diverged = mask & (results["diverged"] > 0)
    ok = mask & ~diverged
    out: dict[str, float] = {"trials": int(mask.sum()), "diverged": int(diverged.sum()),
                             "fell": int((ok & (results["fell"] > 0)).sum())}
    if "cull_misses" in results:   # trials with periods the cull could not keep exact (sim.py)
        out["cull_misses"] = int((mask & (np.asarray(results["cull_misses"]) > 0)).sum())
    def mean(x, m):
        return float(np.mean(x[m])) if m.any() else float("nan")
    for k in ("Ci", "Ct", "Cm", "failures", "completed") + EXTRA_KEYS:
        out[k] = mean(results[k], ok)
    done = ok & (results["completed"] > 0)
    out["Tc"] = mean(results["Tc"], done)
    return out


def summarise_by_rider(results: dict[str, np.ndarray], rider: np.ndarray, mask: np.ndarray) -> dict[str, float]:
    """The paper's statistics: per-rider means over their trials, then mean and standard error over riders."""
    per_rider = []
    for r in np.unique(rider[mask]):
        per_rider.append(summarise(results, mask & (rider == r)))
    out: dict[str, float] = {"riders": len(per_rider)}
    for k in SUMMARY_KEYS + EXTRA_KEYS:
        vals = np.array([p[k] for p in per_rider], float)
        vals = vals[np.isfinite(vals)]
        out[k] = float(vals.mean()) if len(vals) else float("nan")
        out[k + "_se"] = float(vals.std(ddof=1) / math.sqrt(len(vals))) if len(vals) > 1 else float("nan")
    out["diverged"] = int(sum(p["diverged"] for p in per_rider))
    out["fell"] = int(sum(p["fell"] for p in per_rider))
    out["trials"] = int(sum(p["trials"] for p in per_rider))
    return out


def load_courses(names_or_paths: Sequence[str]):
    """Course specs from paths or built-in names, and the stacked, padded batch."""
    specs = [world_course.load_course(c) for c in names_or_paths]
    return specs, world_course.stack_courses(specs)
