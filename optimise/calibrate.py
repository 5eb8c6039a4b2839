"""`pure-jax calibrate`: the rider model's population constants fitted to the published study.

What is fitted: the constants named in ``--fit`` (:data:`FIT_DEFAULT`), each within its
declared range (:data:`pure_jax.rider.calibration.CONSTANTS`); the others stay at the
starting calibration's values.

To what: the cells of the paper's Table II (:data:`optimise.study.PAPER_TABLE_II`: Tc,
Ct, Cm and Ci for each mode pooled over courses and for each course pooled over modes),
each residual ``(simulated - paper) / max(SE, 0.05)``, plus the paper's text findings as
residuals of the same scale: shared control halves Ci on every course (``relu(ratio -
0.5) / 0.05`` per course, the ratio of shared control's Ci to no shared control's) and no
significant difference between the groups (``(abu - mwcu) / (2 SE)`` for Tc and Ci in each
mode: a group holds half the riders, so the SE of a difference of group means is about
twice the pooled cell's); and no rider weaves at the node's defaults (riders found it
natural): the amount by which each rider's mean sideways oscillation with shared control
exceeds :data:`optimise.weave.WEAVE_AMPLITUDE`, summed over a population's riders, per
0.05 m/s; shared control does not change Tc (each 1 % of change beyond 10 % one unit); and
riders finish (the study's finished 478 of 480 trials: each 1 % of unfinished trials in a mode
one unit; Tc is a mean over finished trials, so without this a fit could trade finishing for
time).

The simulated side: the study's protocol (:func:`optimise.study.run_protocol`) on
``populations`` populations of 20 riders drawn at study seeds ``POPULATION_SEED + p``
(seeds no other command uses by default), one trial per rider, course and mode (a cell is
a mean over riders, so more riders serve it better than more trials of the same rider).
Every candidate constant vector meets the same riders' anthropometrics, trait noise and
trial noise (common random numbers), so differences between candidates are the
constants', and finite differences are smooth enough to take.

How: Levenberg-Marquardt on the weighted residuals, its Jacobian by forward differences
(a step of ``step`` of each constant's range) in one batch with every trial step
(several damping values, also one batch). A least-squares fit of 36 residuals in 17
unknowns gains most in a handful of iterations of k + 1 + 4 batched evaluations, where
CMA-ES would need hundreds of evaluations of an objective this noisy; the Jacobian gives
the uncertainty too.

Uncertainty: two kinds of noise make the fitted constants uncertain: the paper's cells
(each weighted residual of unit variance) and the fit's own simulated riders, one draw of
many (the covariance of the residuals over a bootstrap of those riders,
:func:`residual_noise`). The covariance is the sandwich ``H^-1 (J^T (I + S) J +
Lambda) H^-1`` at the fit, ``H = J^T J + Lambda``, ``S`` the simulated residuals' covariance
and ``Lambda`` the precision of a uniform prior over each declared range (SD = range /
sqrt(12)), so a constant the study does not inform keeps about its prior SD. A constant is
*identified* when the study shrinks its SD to at most half the prior's.

Validation the fit did not see: leave one course out. For each course a fit of its own,
from the centre of every declared range (a start no course informed), to the other three
courses' own cells only (not the per-mode cells, which pool all four), the four fits in
lockstep (:func:`fit_many`); the left-out course's pooled Ci and Tc simulated at each,
with an interval (that fit's covariance through the Jacobian, and the draw of simulated
riders). When the starting calibration holds such fits (the same constants or some of them,
from the centres, to the same target), each goes on from its own point, a constant it did not
hold from the centre of its range (:func:`loco_resume`): none of them saw
its course, so neither does the continuation, and the file counts the iterations of both.
"""
from __future__ import annotations

import dataclasses
import datetime
import os
import platform
import subprocess
import sys
import time
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from scipy import stats as sps
from tqdm.auto import tqdm

from optimise import study
from pure_jax import params as P
from pure_jax.errors import InputError
from pure_jax.rider import calibration, profile as rider_profile

#: The constants fitted by default, and by ``--quick``. Not by default: torso_wn and torso_wn_min,
#: which act through the clip of each rider's bandwidth to [torso_wn_min, torso_wn_max] (with the
#: shipped file every rider's bandwidth sits at torso_wn_max), and yaw_gain.
FIT_DEFAULT = ("preferred_speed", "lat_accel", "room_time", "anticipation", "reaction_delay", "heading_lead",
               "lateral_gain", "jitter", "brake_judgement", "feedback_gain", "compliance", "steering_gain",
               "torso_wn_max", "decel", "preview", "yaw_damping", "sc_room_fraction")
FIT_QUICK = ("preferred_speed", "anticipation", "room_time")
POPULATION_SEED = 7_000_000
SE_FLOOR = 0.05
HALVING_SCALE = 0.05
DAMPING = (0.01, 0.1, 1.0, 10.0)
COURSE_STATS = ("Tc", "Ct", "Cm", "Ci")
WEAVE_SCALE = 0.05   # m/s over the weave threshold, summed over a population's riders, per unit of residual
TC_CHANGE, TC_CHANGE_SCALE = 0.10, 0.01   # "without changing Tc": each 1 % beyond 10 % is one unit
UNFINISHED_SCALE = 0.01   # the study's riders finished 478 of 480 trials: each 1 % unfinished is one unit
BOOTSTRAP = 400   # bootstrap replicates of the residuals' simulation noise
MIN_TRIALS = 512   # one chunk of trials_run's batches on two devices


@dataclasses.dataclass(frozen=True)
class CalibrateConfig:
    names: tuple = FIT_DEFAULT
    populations: int = 4          # populations of 2 x riders the simulated cells average over
    riders: int = 10              # per group and population
    trials: int = 1               # per rider, course and mode
    iterations: int = 3           # Levenberg-Marquardt iterations
    step: float = 0.08            # finite-difference step, share of each constant's range
    loco_iterations: int = 2      # iterations of each leave-one-course-out fit (0: none)

    @classmethod
    def quick(cls, names=FIT_QUICK):
        return cls(names=tuple(names), populations=1, riders=10, trials=1, iterations=1, step=0.1,
                   loco_iterations=0)


# ---------------------------------------------------------------- the simulated cells
class Simulator:
    """Scores batches of constant vectors on the fit's fixed populations (common random numbers)."""

    def __init__(self, cfg: CalibrateConfig, start: calibration.Calibration, values, backend="reduced",
                 progress=True):
        self.cfg, self.start, self.values, self.backend, self.progress = cfg, start, values, backend, progress
        self.groups = [rider_profile.GROUPS.index(g) for g in study.study_population(0, cfg.riders)[1]]
        self.evaluations = 0
        self.trials = 0

    def cells(self, thetas: np.ndarray) -> list[dict]:
        """Per candidate (rows of ``thetas``, constants ``cfg.names``): Table II cells, each an
        array over the fit's populations."""
        cfg = self.cfg
        thetas = np.atleast_2d(thetas)
        k = len(thetas)
        per_candidate = cfg.populations * 2 * cfg.riders * len(study.COURSE_CODES) * len(study.MODES) * cfg.trials
        # at least one full chunk of trials a call, so every call runs the one compiled shape
        pad = max(k, -(-MIN_TRIALS // per_candidate))
        rows = np.vstack([thetas, np.repeat(thetas[-1:], pad - k, axis=0)])
        pops = []
        for theta in rows:
            calib = calibration.with_values(self.start, cfg.names, jnp.asarray(theta, jnp.float32))
            for p in range(cfg.populations):
                seed = POPULATION_SEED + p
                pops.append((seed, study.study_population(seed, cfg.riders, calib)[2]))
        res, _, n = study.run_protocol(self.values, pops, self.backend, self.progress, "calibrate",
                                       n_trials=cfg.trials, weave=True)
        # every candidate's trials (a candidate's populations are consecutive), for bootstrap_cells
        self.raw = {key: np.asarray(v)[: k * per_candidate].reshape((k, per_candidate) + np.shape(v)[1:])
                    for key, v in res.items()}
        self.evaluations += k
        self.trials += k * per_candidate
        c = study.population_cells(res, n, self.groups, cfg.trials)
        return [{key: v.reshape(pad, cfg.populations)[i] for key, v in c.items()} for i in range(k)]

    def bootstrap_cells(self, candidate=0, n_boot=BOOTSTRAP, seed=0) -> list[dict]:
        """Table II cells of the last call's ``candidate`` (as :meth:`cells`) for ``n_boot``
        redraws of its riders: the fit's populations are one draw of riders, and another draw
        would give other cells. A bootstrap over riders, stratified by group (each population
        keeps its ten riders of each group), a rider's trials resampled together."""
        cfg = self.cfg
        n = 2 * cfg.riders
        g = np.asarray(self.groups)
        rng = np.random.default_rng(seed)
        x = {k: v[candidate].reshape((cfg.populations, n, -1) + v.shape[2:]) for k, v in self.raw.items()}
        strata = [np.flatnonzero(g == gi) for gi in np.unique(g)]
        out = []
        pick = np.arange(cfg.populations)[:, None]
        for _ in range(n_boot):
            idx = np.empty((cfg.populations, n), np.int64)
            for members in strata:
                idx[:, members] = rng.choice(members, size=(cfg.populations, len(members)))
            res = {k: v[pick, idx].reshape((-1,) + v.shape[3:]) for k, v in x.items()}
            out.append(study.population_cells(res, n, self.groups, cfg.trials))
        return out


def residual_names(cells_used=None, findings=True) -> list[str]:
    cells = study.CELLS if cells_used is None else cells_used
    names = [f"{k} {c}" for k, c in cells]
    if cells_used is None and findings:
        names += [f"halving {c}" for c in study.COURSE_CODES]
        names += [f"groups {k} {m}" for k in ("Tc", "Ci") for m in study.MODES]
        names += ["weave sc", "tc change"] + [f"unfinished {m}" for m in study.MODES]
    return names


def residuals(cells: dict, target: dict, cells_used=None, findings=True) -> np.ndarray:
    """The weighted residuals (module docstring); ``cells_used``: only these Table II cells
    and no findings (leave-one-course-out); ``findings``: with the paper's text findings
    (not for a table of one's own, ``--target``)."""
    mean = {k: float(np.nanmean(v)) for k, v in cells.items()}
    use = study.CELLS if cells_used is None else cells_used
    r = [(mean[(k, c)] - target[k][c][0]) / max(target[k][c][1], SE_FLOOR) for k, c in use]
    if cells_used is None and findings:
        for c in study.COURSE_CODES:
            ratio = mean[("Ci", c, "sc")] / max(mean[("Ci", c, "no_sc")], 1e-6)
            r.append(max(ratio - 0.5, 0.0) / HALVING_SCALE)
        for k in ("Tc", "Ci"):
            for m in study.MODES:
                r.append((mean[(k, "abu", m)] - mean[(k, "mwcu", m)]) / (2.0 * max(target[k][m][1], SE_FLOOR)))
        r.append(mean[("weave_excess", "sc")] / WEAVE_SCALE)
        change = abs(mean[("Tc", "sc")] / mean[("Tc", "no_sc")] - 1.0)
        r.append(max(change - TC_CHANGE, 0.0) / TC_CHANGE_SCALE)
        for m in study.MODES:
            r.append((1.0 - mean[("completed", m)]) / UNFINISHED_SCALE)
    r = np.asarray(r, np.float64)
    return np.where(np.isfinite(r), r, 1e3)   # a cell with no completed trial: far from any fit


# ---------------------------------------------------------------- the fit
def _bounds(names):
    lo = np.array([calibration.CONSTANTS[n].lo for n in names])
    hi = np.array([calibration.CONSTANTS[n].hi for n in names])
    return lo, hi


def jacobian_points(theta, names, step):
    """theta and theta + h e_i (h = step x range, reversed where it would leave the range)."""
    lo, hi = _bounds(names)
    h = step * (hi - lo)
    h = np.where(theta + h > hi, -h, h)
    return np.vstack([theta] + [theta + np.eye(len(theta))[i] * h[i] for i in range(len(theta))]), h


def lm_steps(theta, r, J, names, damping=DAMPING):
    """Levenberg-Marquardt trial points (one per damping value), clipped to the ranges."""
    lo, hi = _bounds(names)
    A, g = J.T @ J, J.T @ r
    out = []
    for lam in damping:
        d = np.linalg.solve(A + lam * np.diag(np.diag(A) + 1e-9), -g)
        out.append(np.clip(theta + d, lo, hi))
    return np.array(out)


def prior_precision(names):
    lo, hi = _bounds(names)
    return np.diag(12.0 / (hi - lo) ** 2)


def residual_noise(problem: "Problem", boot_cells: list[dict]) -> np.ndarray:
    """Covariance of ``problem``'s weighted residuals over cells of redrawn riders
    (:meth:`Simulator.bootstrap_cells`): the noise the draw of simulated riders adds to them."""
    return np.cov(np.array([problem.residuals(c) for c in boot_cells]), rowvar=False)


def covariance(J, names, noise=None):
    """Covariance of the fitted constants. Without ``noise``: the Gauss-Newton ``(J^T J +
    Lambda)^-1``, the paper's cells the only noise (each weighted residual of unit variance).
    With ``noise``, the covariance of the residuals that the simulated side adds
    (:func:`residual_noise`): the sandwich ``H^-1 (J^T (I + noise) J + Lambda) H^-1``,
    ``H = J^T J + Lambda``, the spread of the estimate when both the paper's riders and the
    fit's simulated riders are one draw of many."""
    lam = prior_precision(names)
    h_inv = np.linalg.inv(J.T @ J + lam)
    if noise is None:
        return h_inv
    meat = J.T @ (np.eye(len(J)) + noise) @ J + lam
    cov = h_inv @ meat @ h_inv
    return 0.5 * (cov + cov.T)


class Problem(NamedTuple):
    """One least-squares fit: its residuals (:func:`residuals`)."""

    target: dict
    cells_used: tuple | None = None   # None: every Table II cell and the findings
    findings: bool = True

    def residuals(self, cells: dict) -> np.ndarray:
        return residuals(cells, self.target, self.cells_used, self.findings)


class FitResult(NamedTuple):
    theta: np.ndarray       # the fitted constants
    r: np.ndarray           # residuals there
    J: np.ndarray           # their Jacobian there (forward differences)
    cells: dict             # the cells there
    jac_cells: list         # the cells at the Jacobian's points (theta first)
    h: np.ndarray           # the Jacobian's steps
    candidate: int          # theta's row in the simulator's last call (Simulator.bootstrap_cells)
    history: list


def fit_many(sim, problems, theta0s, iterations, progress=True, log=None, desc="calibrate") -> list[FitResult]:
    """Levenberg-Marquardt on several problems in lockstep: each iteration's Jacobian points
    of every problem in one batch, then every problem's damping trials in another."""
    names = sim.cfg.names
    k = len(names)
    bar = tqdm(total=iterations, desc=desc, unit="iteration", disable=not progress)
    thetas = [np.asarray(t, np.float64) for t in theta0s]
    histories = [[] for _ in problems]
    for it in range(iterations + 1):
        pts, hs = zip(*(jacobian_points(t, names, sim.cfg.step) for t in thetas))
        cells = sim.cells(np.vstack(pts))
        state = []
        for j, (prob, h) in enumerate(zip(problems, hs)):
            here = cells[j * (k + 1):(j + 1) * (k + 1)]
            rs = np.array([prob.residuals(c) for c in here])
            J = (rs[1:] - rs[0]).T / h
            histories[j].append({"iteration": it, "theta": thetas[j].tolist(), "cost": float(rs[0] @ rs[0])})
            state.append((rs[0], J, here, h))
        if it == iterations:
            break
        trials = [lm_steps(t, r, J, names) for t, (r, J, _, _) in zip(thetas, state)]
        trial_cells = sim.cells(np.vstack(trials))
        n = len(DAMPING)
        for j, prob in enumerate(problems):
            r = state[j][0]
            costs = [float(np.sum(prob.residuals(c) ** 2)) for c in trial_cells[j * n:(j + 1) * n]]
            best = int(np.argmin(costs))
            accepted = costs[best] < r @ r
            if accepted:
                thetas[j] = trials[j][best]
            histories[j][-1].update(trial_costs=costs, accepted=bool(accepted))
        bar.update(1)
        total = sum(min(h[-1]["cost"], min(h[-1]["trial_costs"])) for h in histories)
        bar.set_postfix(cost=f"{total:.1f}")
        if log:
            log(f"iteration {it}: cost {sum(h[-1]['cost'] for h in histories):.2f} -> {total:.2f}")
    bar.close()
    return [FitResult(thetas[j], r, J, here[0], here, h, j * (k + 1), histories[j])
            for j, (r, J, here, h) in enumerate(state)]


def loco_cells(code):
    """The cells a fit leaving ``code`` out sees: the other three courses' own cells."""
    return tuple((k, c) for k in COURSE_STATS for c in study.COURSE_CODES if c != code)


LOCO_START = "centre of each declared range"


def loco_resume(document: dict, names, target_label: str) -> dict:
    """The leave-one-course-out fits of a calibration file, to go on from: ``{code: (theta,
    iterations done)}`` when the file holds one for every course, over ``names`` or some of
    them, from the range centres, to the same target; else ``{}`` (start from the centres).
    A constant of ``names`` those fits did not hold starts from the centre of its range, as
    they did. Each of those points was fitted without its course, so going on from it keeps
    the course unseen."""
    prev = document.get("leave_one_course_out") or {}
    if document.get("target") != target_label or set(prev) != set(study.COURSE_CODES):
        return {}
    lo, hi = _bounds(names)
    centre = dict(zip(names, 0.5 * (lo + hi)))
    out = {}
    for code, e in prev.items():
        theta = e.get("theta") or {}
        if not theta or not set(theta) <= set(names) or e.get("start") != LOCO_START:
            return {}
        out[code] = (np.array([theta.get(n, centre[n]) for n in names], np.float64), int(e["iterations"]))
    return out


def loco(sim: Simulator, target: dict, names, iterations, progress=True, log=None, resume=None):
    """Leave one course out (module docstring): per course, a fit from the centre of every
    declared range (a start no course informed) to the other three courses' own cells,
    the four fits in lockstep; the left-out course's Ci and Tc simulated at each, with an
    interval from the fit's covariance through the Jacobian and the draw of simulated riders.
    ``resume`` (:func:`loco_resume`, every course or none): go on from those fits instead of the centres."""
    lo, hi = _bounds(names)
    problems = [Problem(target, loco_cells(code), False) for code in study.COURSE_CODES]
    starts = [resume[c][0] if resume else 0.5 * (lo + hi) for c in study.COURSE_CODES]
    fits = fit_many(sim, problems, starts, iterations, progress, log, "leave one out")
    out = {}
    for code, prob, f in zip(study.COURSE_CODES, problems, fits):
        boot = sim.bootstrap_cells(f.candidate)
        cov = covariance(f.J, names, residual_noise(prob, boot))
        entry = {"theta": dict(zip(names, map(float, f.theta))), "cost_on_three_courses": float(f.r @ f.r),
                 "start": LOCO_START, "iterations": iterations + (resume[code][1] if resume else 0)}
        for k in ("Ci", "Tc"):
            m = float(np.nanmean(f.cells[(k, code)]))
            j = np.array([np.nanmean(c[(k, code)]) - m for c in f.jac_cells[1:]]) / f.h   # d cell / d theta
            sim_var = float(np.var([np.nanmean(c[(k, code)]) for c in boot], ddof=1))
            sd = float(np.sqrt(j @ cov @ j + sim_var))
            paper, se = target[k][code]
            entry[k] = {"predicted": m, "low": m - 1.96 * sd, "high": m + 1.96 * sd, "paper": paper, "paper_se": se,
                        "within_2se": bool(abs(m - paper) <= 2 * se)}
        out[code] = entry
    return out


# ---------------------------------------------------------------- the file
def cell_table(cells: dict, target: dict) -> list[dict]:
    rows = []
    for k, c in study.CELLS:
        v = np.asarray(cells[(k, c)], np.float64)
        m = float(np.nanmean(v))
        if len(v) > 1:
            half = float(sps.t.ppf(0.975, len(v) - 1) * np.nanstd(v, ddof=1) / np.sqrt(len(v)))
        else:
            half = float("nan")
        paper, se = target[k][c]
        rows.append({"cell": f"{k} {c}", "simulated": m, "low": m - half, "high": m + half, "paper": paper,
                     "paper_se": se, "within_2se": bool(abs(m - paper) <= 2 * se)})
    return rows


def _machine() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            name = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        name = platform.processor() or platform.machine()
    return f"{name}; {os.cpu_count()} cores; JAX {jax.__version__}"


def _git_commit() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              cwd=os.path.dirname(__file__), timeout=5).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def document(start: calibration.CalibrationFile, names, theta, cov, cells, target, findings, loco_out, history,
             cfg, seconds, trials, command, commit) -> dict:
    sd = np.sqrt(np.diag(cov))
    lo, hi = _bounds(names)
    prior_sd = (hi - lo) / np.sqrt(12.0)
    consts = {}
    for n in calibration.NAMES:
        c = calibration.CONSTANTS[n]
        entry = {"value": round(float(theta[names.index(n)]) if n in names else float(getattr(start.values, n)), 6),
                 "lo": c.lo, "hi": c.hi, "unit": c.unit, "reason": c.reason}
        if n in names:
            i = names.index(n)
            entry.update(sd=float(sd[i]), prior_sd=float(prior_sd[i]), identified=bool(sd[i] <= 0.5 * prior_sd[i]))
        else:
            entry["fitted"] = False
        consts[n] = entry
    return {
        "format": calibration.FORMAT,
        "constants": consts,
        "fitted": list(names),
        "covariance": [[float(x) for x in row] for row in cov],
        "identified": [n for n in names if consts[n]["identified"]],
        "loose": [n for n in names if not consts[n]["identified"]],
        "cells": cell_table(cells, target),
        "findings": findings,
        "leave_one_course_out": loco_out,
        "provenance": {
            "command": command, "commit": commit, "started_from": calibration.describe()["file"],
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "machine": _machine(),
            "seconds": round(seconds, 1), "trials": int(trials),
            "populations": cfg.populations, "riders_per_population": 2 * cfg.riders,
            "trials_per_rider_course_mode": cfg.trials, "population_seeds": f"{POPULATION_SEED}+p",
            "iterations": cfg.iterations, "fd_step": cfg.step, "history": history,
            "leave_one_course_out_iterations": cfg.loco_iterations,
            "covariance": "sandwich: the paper's SEs and the draw of simulated riders (a bootstrap over riders, "
                          f"{BOOTSTRAP} draws), with a uniform prior over each range",
            "method": "Levenberg-Marquardt, forward-difference Jacobian under common random numbers",
        },
    }


def write_yaml(path, doc):
    import yaml
    from pure_jax.fileio import write_text
    write_text(path, yaml.safe_dump(doc, sort_keys=False, width=120))


def load_target(path) -> dict:
    """A table in the layout of :data:`optimise.study.PAPER_TABLE_II` (YAML: stat -> column ->
    [mean, se]); refused with file, field and problem."""
    import yaml
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except FileNotFoundError:
        raise InputError(path, "", "no such file") from None
    except (OSError, yaml.YAMLError) as e:
        raise InputError(path, "", f"cannot read: {str(e).splitlines()[0]}") from None
    out = {}
    for k, cols in study.PAPER_TABLE_II.items():
        for c in cols:
            try:
                m, se = doc[k][c]
                m, se = float(m), float(se)
            except (KeyError, TypeError, ValueError):
                raise InputError(path, f"{k}.{c}", "expected [mean, se]") from None
            if not (np.isfinite(m) and np.isfinite(se) and se >= 0):
                raise InputError(path, f"{k}.{c}", "mean and se must be finite, se >= 0")
            out.setdefault(k, {})[c] = (m, se)
    return out


def fig_fit(doc, path):
    summary = {"table": {r["cell"]: {"mean": r["simulated"], "low": r["low"] if np.isfinite(r["low"]) else r["simulated"],
                                     "high": r["high"] if np.isfinite(r["high"]) else r["simulated"],
                                     "paper": r["paper"], "paper_se": r["paper_se"]} for r in doc["cells"]}}
    study.fig_cells(summary, path, "Calibrated rider model: simulated cells (95 % interval over populations) "
                    "against Table II (+- 2 SE)")


def main(args) -> int:
    t0 = time.perf_counter()
    commit = _git_commit()   # the code the fit runs on
    start = calibration.active()
    names = tuple(args.fit) if args.fit else (FIT_QUICK if args.quick else FIT_DEFAULT)
    for n in names:
        if n not in calibration.CONSTANTS:
            raise InputError("--fit", n, f"unknown constant (known: {', '.join(calibration.NAMES)})")
    cfg = CalibrateConfig.quick(names) if args.quick else CalibrateConfig(names=names)
    if args.populations:
        cfg = dataclasses.replace(cfg, populations=args.populations)
    if args.iterations is not None:
        cfg = dataclasses.replace(cfg, iterations=args.iterations)
    if args.loco_iterations is not None:
        cfg = dataclasses.replace(cfg, loco_iterations=args.loco_iterations)
    target = load_target(args.target) if args.target else study.PAPER_TABLE_II
    values = P.defaults()
    sim = Simulator(cfg, start.values, values, progress=not args.no_progress)
    k = len(names) + 1
    n_cand = (k + len(DAMPING)) * cfg.iterations + k
    n_cand += len(study.COURSE_CODES) * ((k + len(DAMPING)) * cfg.loco_iterations + k) if cfg.loco_iterations else 0
    print(f"calibrate: {len(names)} constants ({', '.join(names)}), {cfg.populations} populations of "
          f"{2 * cfg.riders} riders, about {n_cand * cfg.populations * 2 * cfg.riders * 8 * cfg.trials} trials",
          file=sys.stderr)
    theta0 = calibration.as_vector(start.values, names)
    findings = not args.target   # a table of one's own: its cells only
    log = lambda m: print(m, file=sys.stderr)   # noqa: E731
    problem = Problem(target, None, findings)
    f = fit_many(sim, [problem], [theta0], cfg.iterations, not args.no_progress, log)[0]
    theta, r, J, cells, history = f.theta, f.r, f.J, f.cells, f.history
    cov = covariance(J, names, residual_noise(problem, sim.bootstrap_cells(f.candidate)))
    fnd = {k: bool(v[0]) if len(v) == 1 else int(np.sum(v))
           for k, v in study.population_findings(cells).items()}
    target_label = args.target or "the paper's Table II and text findings"
    resume = loco_resume(start.document, names, target_label)
    if resume:
        log(f"leave one course out: going on from the {resume[study.COURSE_CODES[0]][1]} iterations in {start.source}")
    loco_out = (loco(sim, target, names, cfg.loco_iterations, not args.no_progress, log, resume)
                if cfg.loco_iterations else {})
    command = "pure-jax calibrate " + " ".join(sys.argv[2:]) if len(sys.argv) > 2 else "pure-jax calibrate"
    doc = document(start, names, theta, cov, cells, target, fnd, loco_out, history, cfg,
                   time.perf_counter() - t0, sim.trials, command, commit)
    doc["residuals"] = dict(zip(residual_names(findings=findings), map(float, r)))
    doc["target"] = target_label
    write_yaml(args.out, doc)
    png = os.path.splitext(args.out)[0] + "_cells.png"
    fig_fit(doc, png)
    print("constant            value      sd  (prior sd)  identified")
    for n in names:
        c = doc["constants"][n]
        print(f"  {n:16s} {c['value']:8.3f} {c['sd']:7.3f}  ({c['prior_sd']:.3f})  {c['identified']}")
    print(f"cost {history[0]['cost']:.1f} -> {float(r @ r):.1f} over {len(r)} residuals")
    for row in doc["cells"]:
        print(f"  {row['cell']:9s} sim {row['simulated']:6.2f} [{row['low']:6.2f}, {row['high']:6.2f}]  paper "
              f"{row['paper']:g} ({row['paper_se']:g}){'' if row['within_2se'] else '  outside 2 SE'}")
    for code, e in loco_out.items():
        print(f"  leave out {code}: Ci {e['Ci']['predicted']:.2f} [{e['Ci']['low']:.2f}, {e['Ci']['high']:.2f}] "
              f"paper {e['Ci']['paper']:g} ({e['Ci']['paper_se']:g}); Tc {e['Tc']['predicted']:.1f} "
              f"[{e['Tc']['low']:.1f}, {e['Tc']['high']:.1f}] paper {e['Tc']['paper']:g}")
    print(f"wrote {args.out}, {png} ({time.perf_counter() - t0:.0f} s)")
    return 0
