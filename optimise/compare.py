"""Figures with intervals over one set of trials, and paired comparisons of parameter sets.

Every figure is a mean over trials with its 95 % cluster-bootstrap interval
(:mod:`optimise.stats`), as ``{"mean", "low", "high", "n_trials", "n_riders"}``. Two
parameter sets run on the same trials (same rider, course and noise key: common random
numbers) are compared trial by trial: the paired difference and the relative change,
each with its interval. Conventions (formats.md): Tc is a mean over the trials that
finished (paired: both finished); every other figure over all trials that did not
diverge (paired: neither diverged); diverged trials are counted, never averaged in.
"""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from optimise import stats

#: Figures a report gives for every block, and for which a higher value is worse.
METRICS = ("Ci", "Ct", "Cm", "failures", "Tc", "completed", "intrusiveness")
HIGHER_IS_WORSE = {"Ci": True, "Ct": True, "Cm": True, "failures": True, "Tc": True, "completed": False,
                   "intrusiveness": True}
POOLED = "pooled"


def _valid(res) -> np.ndarray:
    return np.asarray(res["diverged"]) <= 0


def _mask_for(metric: str, res, keep: np.ndarray) -> np.ndarray:
    m = keep & _valid(res)
    if metric == "Tc":
        m = m & (np.asarray(res["completed"]) > 0)
    return m


def figures(res: Mapping[str, np.ndarray], clusters: np.ndarray, keep: np.ndarray | None = None,
            seed: int = 0) -> dict:
    """Each metric's mean with its interval over the trials ``keep`` selects, plus counts."""
    n = len(res["Ci"])
    keep = np.ones(n, bool) if keep is None else np.asarray(keep, bool)
    out = {k: stats.mean(res[k], clusters, _mask_for(k, res, keep), seed=seed).to_json() for k in METRICS}
    ok = keep & _valid(res)
    out["trials"] = int(keep.sum())
    out["diverged"] = int((keep & ~_valid(res)).sum())
    out["fell"] = int((ok & (np.asarray(res["fell"]) > 0)).sum())
    out["unfinished"] = int((ok & (np.asarray(res["completed"]) <= 0)).sum())
    return out


def paired(a: Mapping[str, np.ndarray], b: Mapping[str, np.ndarray], clusters: np.ndarray,
           keep: np.ndarray | None = None, seed: int = 0) -> dict:
    """For each metric, b against a on the same trials: {"change": b - a, "relative": b / a - 1}."""
    n = len(a["Ci"])
    keep = np.ones(n, bool) if keep is None else np.asarray(keep, bool)
    out = {}
    for k in METRICS:
        m = _mask_for(k, a, keep) & _mask_for(k, b, keep)
        d, r = stats.paired_difference(a[k], b[k], clusters, m, seed=seed)
        out[k] = {"change": d.to_json(), "relative": r.to_json()}
    ok = keep & _valid(a) & _valid(b)
    out["fell"] = {"a": int((ok & (np.asarray(a["fell"]) > 0)).sum()), "b": int((ok & (np.asarray(b["fell"]) > 0)).sum())}
    out["unfinished"] = {"a": int((ok & (np.asarray(a["completed"]) <= 0)).sum()),
                         "b": int((ok & (np.asarray(b["completed"]) <= 0)).sum())}
    return out


def block_masks(course_of_trial: np.ndarray, blocks: Sequence[str]) -> dict[str, np.ndarray]:
    """{block: trial mask} for each distinct block in course order, then "pooled"."""
    names = list(dict.fromkeys(blocks))
    block_of = np.asarray(blocks, object)[np.asarray(course_of_trial)]
    out = {b: block_of == b for b in names}
    out[POOLED] = np.ones(len(course_of_trial), bool)
    return out


def compare_sets(results: Mapping[str, Mapping[str, np.ndarray]], clusters: np.ndarray, masks: Mapping[str, np.ndarray],
                 base: str, others: Sequence[str], no_sc: str | None = None, seed: int = 0) -> dict:
    """Per block: every label's figures, each of ``others`` paired against ``base``, and
    every shared-control label paired against the no-shared-control trials ``no_sc``."""
    out = {}
    for block, m in masks.items():
        entry = {"figures": {lab: figures(res, clusters, m, seed) for lab, res in results.items()},
                 "vs_" + base: {o: paired(results[base], results[o], clusters, m, seed) for o in others}}
        if no_sc is not None:
            entry["vs_no_sc"] = {lab: paired(results[no_sc], results[lab], clusters, m, seed)
                                 for lab in results if lab != no_sc}
        out[block] = entry
    return out


def verdict(change: Mapping, metric: str) -> str:
    """"better", "worse" (the whole interval on one side of zero) or "no clear change"."""
    iv = stats.Interval(*(np.nan if change[k] is None else change[k] for k in ("mean", "low", "high")),
                        change["n_trials"], change["n_riders"])
    worse = iv.above_zero() if HIGHER_IS_WORSE[metric] else iv.below_zero()
    better = iv.below_zero() if HIGHER_IS_WORSE[metric] else iv.above_zero()
    return "worse" if worse else ("better" if better else "no clear change")


def claims(comparison: Mapping, base: str, other: str, metrics=("Ci", "Tc", "intrusiveness")) -> list[str]:
    """One line per finding of a :func:`compare_sets` result: the pooled change of each
    metric (an improvement only where its interval excludes zero), every block where
    ``other`` is worse than ``base`` beyond its interval, and every block where shared
    control (either file) collides more than no shared control beyond its interval."""
    lines = []
    key = "vs_" + base
    order = [POOLED] + [b for b in comparison if b != POOLED] if POOLED in comparison else list(comparison)
    for block in order:
        entry = comparison[block]
        for metric in metrics:
            ch = entry[key][other][metric]
            v = verdict(ch["change"], metric)
            if block == POOLED:
                lines.append(f"pooled: {metric} {_fmt(ch)}: {v}")
            elif v == "worse":
                lines.append(f"WORSE on {block}: {metric} {_fmt(ch)}")
        for lab, ch in entry.get("vs_no_sc", {}).items():
            if verdict(ch["Ci"]["change"], "Ci") == "worse":
                lines.append(f"COLLIDES MORE THAN NO SHARED CONTROL on {block}: {lab} Ci {_fmt(ch['Ci'])}")
    return lines


def _fmt(ch: Mapping) -> str:
    c, r = ch["change"], ch["relative"]
    if c["mean"] is None:
        return "n/a (no trials)"
    part = f"{c['mean']:+.3f} [{_n(c['low'])}, {_n(c['high'])}]"
    if r["mean"] is not None:
        part += f" ({100 * r['mean']:+.1f} % [{_n(r['low'], 100, '.1f')}, {_n(r['high'], 100, '.1f')}])"
    return part + f", {c['n_trials']} trials, {c['n_riders']} riders"


def _n(x, k=1.0, fmt="+.3f") -> str:
    return "n/a" if x is None else f"{k * x:{fmt}}"
