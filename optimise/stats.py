"""Intervals over simulated trials: a cluster bootstrap over riders.

A rider's trials are not independent draws (the same body, reaction time and habits
ride every one of them), so the unit of resampling is the rider: each bootstrap
replicate draws riders with replacement and takes all of a drawn rider's trials
together. Every statistic here is a ratio of sums over trials (a mean over the trials
a mask keeps, a paired difference of means, a relative change), so a replicate only
needs each rider's sums, drawn with multinomial counts: one matrix product for all
replicates.

Intervals are percentile intervals (95 % by default) of ``n_boot`` replicates from a
seeded generator, so the same data give the same interval. ``scipy.stats.bootstrap``
with ``method="percentile"`` is the reference they are tested against
(tests/test_stats.py).
"""
from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np

#: Replicates per interval: the percentile end points move by about 0.3 % of the
#: interval's width between seeds at this count.
N_BOOT = 2000
LEVEL = 0.95


class Interval(NamedTuple):
    """A mean over trials with its 95 % interval and what stands behind it."""

    mean: float
    low: float
    high: float
    n_trials: int
    n_riders: int

    def to_json(self) -> dict:
        return {"mean": _num(self.mean), "low": _num(self.low), "high": _num(self.high),
                "n_trials": int(self.n_trials), "n_riders": int(self.n_riders)}

    def below_zero(self) -> bool:
        """The whole interval lies below zero (a decrease that the trials show)."""
        return bool(np.isfinite(self.high) and self.high < 0)

    def above_zero(self) -> bool:
        """The whole interval lies above zero (an increase that the trials show)."""
        return bool(np.isfinite(self.low) and self.low > 0)

    def text(self, fmt: str = ".2f", pct: bool = False) -> str:
        """``"-0.42 [-0.61, -0.25]"``; with ``pct`` the numbers as percentages."""
        k = 100.0 if pct else 1.0
        unit = " %" if pct else ""
        return f"{k * self.mean:{fmt}} [{k * self.low:{fmt}}, {k * self.high:{fmt}}]{unit}"


def _num(x: float):
    x = float(x)
    return x if np.isfinite(x) else None


def replicate_counts(clusters: np.ndarray, n_boot: int = N_BOOT, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """(the distinct clusters in order, (n_boot, n_clusters) counts of each in each replicate).

    Each replicate draws as many clusters as there are, uniformly with replacement. The
    counts depend only on the number of clusters and the seed, so two statistics computed
    with the same counts are resampled together (paired, or jointly for a ratio)."""
    ids = np.unique(np.asarray(clusters))
    rng = np.random.default_rng(seed)
    draws = rng.integers(0, len(ids), size=(n_boot, len(ids)))
    counts = np.zeros((n_boot, len(ids)), np.float64)
    np.add.at(counts, (np.arange(n_boot)[:, None], draws), 1.0)
    return ids, counts


def cluster_sums(columns: np.ndarray, clusters: np.ndarray, ids: np.ndarray) -> np.ndarray:
    """(n_clusters, k) sums of each column over each cluster's trials."""
    columns = np.asarray(columns, np.float64).reshape(len(clusters), -1)
    pos = np.searchsorted(ids, clusters)
    out = np.zeros((len(ids), columns.shape[1]), np.float64)
    np.add.at(out, pos, columns)
    return out


def bootstrap(statistic: Callable[[np.ndarray], np.ndarray], columns: np.ndarray, clusters: np.ndarray,
              n_boot: int = N_BOOT, level: float = LEVEL, seed: int = 0) -> tuple[float, float, float]:
    """(estimate, low, high) of ``statistic`` over the riders' summed ``columns``.

    ``statistic`` maps an (..., k) array of column sums (over all trials, or over one
    replicate's drawn clusters) to a value per leading index; it is evaluated once on
    the data and once per replicate. The interval is the replicates' central ``level``
    percentile range (replicates where the statistic is undefined, NaN, are left out)."""
    clusters = np.asarray(clusters)
    if len(clusters) == 0:
        return float("nan"), float("nan"), float("nan")
    ids, counts = replicate_counts(clusters, n_boot, seed)
    sums = cluster_sums(columns, clusters, ids)
    estimate = float(statistic(sums.sum(0)[None])[0])
    reps = np.asarray(statistic(counts @ sums), np.float64)
    reps = reps[np.isfinite(reps)]
    if len(ids) < 2 or len(reps) == 0:   # one rider: nothing to resample between
        return estimate, float("nan"), float("nan")
    alpha = (1.0 - level) / 2.0
    low, high = np.quantile(reps, [alpha, 1.0 - alpha])
    return estimate, float(low), float(high)


def _ratio(s):
    with np.errstate(invalid="ignore", divide="ignore"):
        return s[..., 0] / s[..., 1]


def _relative(s):
    with np.errstate(invalid="ignore", divide="ignore"):
        return s[..., 0] / s[..., 1] - 1.0


def mean(x: np.ndarray, clusters: np.ndarray, mask: np.ndarray | None = None, seed: int = 0,
         n_boot: int = N_BOOT) -> Interval:
    """The mean of ``x`` over the trials ``mask`` keeps, with its cluster-bootstrap interval."""
    x = np.asarray(x, np.float64)
    mask = np.ones(len(x), bool) if mask is None else np.asarray(mask, bool)
    mask = mask & np.isfinite(x)
    cl = np.asarray(clusters)[mask]
    cols = np.stack([x[mask], np.ones(int(mask.sum()))], -1)
    m, lo, hi = bootstrap(_ratio, cols, cl, n_boot=n_boot, seed=seed)
    return Interval(m, lo, hi, int(mask.sum()), len(np.unique(cl)))


def paired_difference(a: np.ndarray, b: np.ndarray, clusters: np.ndarray, mask: np.ndarray | None = None,
                      seed: int = 0, n_boot: int = N_BOOT) -> tuple[Interval, Interval]:
    """(mean of b - a, relative change mean(b) / mean(a) - 1) over trials paired by index.

    Trial i of ``a`` and of ``b`` are the same rider, course and noise (common random
    numbers): the difference is taken trial by trial, and the rider's pairs are resampled
    together, so what the two share cancels out of the interval. A pair counts where both
    values are finite and ``mask`` keeps it (for completion times: both finished)."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    mask = np.ones(len(a), bool) if mask is None else np.asarray(mask, bool)
    mask = mask & np.isfinite(a) & np.isfinite(b)
    cl = np.asarray(clusters)[mask]
    n, riders = int(mask.sum()), len(np.unique(cl))
    ones = np.ones(n)
    d = bootstrap(_ratio, np.stack([b[mask] - a[mask], ones], -1), cl, n_boot=n_boot, seed=seed)
    r = bootstrap(_relative, np.stack([b[mask], a[mask]], -1), cl, n_boot=n_boot, seed=seed)
    return Interval(*d, n, riders), Interval(*r, n, riders)


#: The risk-averse objective's tail: the worst fifth of riders.
CVAR_TAIL = 0.2


def cvar_weights(per_rider: np.ndarray, worst: float = CVAR_TAIL) -> np.ndarray:
    """Weights over riders (summing to 1) that pick the worst ``worst`` fraction (at least
    one rider; higher is worse): ``weights @ per_rider`` is the conditional value at risk,
    and the same weights give its (sub)gradient from per-rider gradients."""
    v = np.asarray(per_rider, np.float64)
    k = max(1, int(np.ceil(worst * len(v))))
    w = np.zeros(len(v))
    w[np.argsort(-v, kind="stable")[:k]] = 1.0 / k
    return w


def cvar(per_rider: np.ndarray, worst: float = CVAR_TAIL) -> float:
    """Mean over the worst ``worst`` fraction of riders (at least one) of a per-rider figure
    (higher is worse): the conditional value at risk of the rider distribution."""
    return float(cvar_weights(per_rider, worst) @ np.asarray(per_rider, np.float64))


def per_rider_means(x: np.ndarray, clusters: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(the riders in order, each rider's mean of ``x`` over their finite trials), ``x`` of
    shape (n,) or (n, k)."""
    x = np.asarray(x, np.float64)
    x2 = x.reshape(len(x), -1)
    ok = np.isfinite(x2)
    ids = np.unique(np.asarray(clusters))
    pos = np.searchsorted(ids, clusters)
    s = np.zeros((len(ids), x2.shape[1]))
    c = np.zeros((len(ids), x2.shape[1]))
    np.add.at(s, pos, np.where(ok, x2, 0.0))
    np.add.at(c, pos, ok.astype(float))
    with np.errstate(invalid="ignore"):
        m = s / c
    return ids, m.reshape((len(ids),) + x.shape[1:])


def paired_cvar(a: np.ndarray, b: np.ndarray, clusters: np.ndarray, worst: float = CVAR_TAIL,
                n_boot: int = N_BOOT, level: float = LEVEL, seed: int = 0) -> tuple[Interval, Interval]:
    """(CVaR of b's per-rider means, CVaR(b) - CVaR(a)) with intervals: riders drawn with
    replacement, the same draws for both, each replicate's CVaR over its drawn riders."""
    _, ma = per_rider_means(a, clusters)
    _, mb = per_rider_means(b, clusters)
    keep = np.isfinite(ma) & np.isfinite(mb)
    ma, mb = ma[keep], mb[keep]
    n = len(ma)
    if n == 0:
        nan = float("nan")
        return Interval(nan, nan, nan, 0, 0), Interval(nan, nan, nan, 0, 0)
    k = max(1, int(np.ceil(worst * n)))
    draws = np.random.default_rng(seed).integers(0, n, size=(n_boot, n))
    top = lambda v: -np.sort(-v, axis=-1)[..., :k].mean(-1)
    rb, ra = top(mb[draws]), top(ma[draws])
    alpha = (1.0 - level) / 2.0
    q = lambda r: np.quantile(r, [alpha, 1 - alpha]) if n > 1 else (np.nan, np.nan)
    n_trials = int(np.isin(np.asarray(clusters), np.unique(np.asarray(clusters))[keep]).sum())
    vb, db = cvar(mb, worst), cvar(mb, worst) - cvar(ma, worst)
    return Interval(vb, *q(rb), n_trials, n), Interval(db, *q(rb - ra), n_trials, n)
