"""Where the smooth objective jumps: the discrete events a gradient cannot see, found and named.

``python -m pure_jax.bench.gradient_jumps [--seconds 20] [--riders 2] [--param FB_coef]
[--point defaults] [--temperature 0.05] [--window 0.002] [--grid 401] [--jumps 6] [--json OUT]``

A gradient by automatic differentiation is the derivative of the rollout it runs; where a
rollout's objective is a step function of a parameter (a decision that switches, an event whose
time is quantised to the loop's ticks or plans), it misses what the steps add up to, which
central differences over a step size see. This finds those steps and names their cause, in
float64 (``jax_enable_x64``), on :mod:`pure_jax.bench.gradient_check`'s problem (the tuner's
first training batch, ``--riders`` riders a step, one trial each on each of the step's courses):

1. each trial's accumulated lag (the smooth objective's time term) on ``--grid`` parameter values
   across ``+-window`` (a fraction of the parameter's range) around the point;
2. the ``--jumps`` largest departures of a grid step from the median step, each bisected to
   adjacent float64 values of the parameter;
3. both rollouts of a bisected pair recorded scan period by scan period: the *cause* is the
   state field with the largest difference at the first period where the largest difference
   grows 30-fold (and above 1e-6), so that a jump a thousand times smaller than the one that
   follows (a float32 range rounding the other way, say) is not blamed for it.

Prints each jump (its size in lag-seconds, the period, the fields that parted) and the sum of
the jumps per cause beside the trials' total change and the part the median step explains
(the part a gradient sees). A diagnostic of the gradient, not a benchmark.
"""
from __future__ import annotations

import argparse
import collections
import dataclasses
import json
import os
import sys

import numpy as np

#: Causes named by the state field that parts first, checked in this order (field, threshold).
CAUSES = (
    (".rider.seen_dist", 1e-3, "the rider's box ahead (the look strip's edge)"),
    (".ranges", 1e-3, "a scan beam across a box's edge"),
    (".rider.target_speed", 1e-4, "the rider's speed decision (a limit that switches)"),
    (".progress", 1e-3, "the progress metric's nearest route point"),
    (".rider.progress", 1e-3, "the rider's progress (nearest route point)"),
)
GROWTH = 30.0


def _setup(args):
    os.environ.setdefault("JAX_ENABLE_X64", "1")
    import jax
    jax.config.update("jax_enable_x64", True)
    import jax.numpy as jnp
    from optimise import tune
    from pure_jax import sim
    from pure_jax.bench import gradient_check as gc

    prob = gc.make_problem(args.seconds, args.riders)
    names = prob.names
    i = names.index(args.param)
    vals = gc.point_values(args.point)
    u0 = gc.to_u(names, vals)
    table = prob._smooth_table(0, args.temperature)
    profiles, courses, keys, _ = prob._inputs(0, table)
    cfg = dataclasses.replace(prob.smooth_cfg, early_exit=False)
    base = dict(prob.base)
    temp = jnp.float64(args.temperature)

    def z_at(u):
        uu = u0.copy()
        uu[i] = u
        return jnp.asarray(gc._u_to_z(uu))

    def lag(z, prof, course, key):
        p = tune.params_from_z(z, names, base)
        return sim.final_state(cfg, p, sim.MODE_SC, prof, course, key, temp).acc.lag

    def record(z, prof, course, key):
        return sim.period_states(cfg, tune.params_from_z(z, names, base), sim.MODE_SC, prof, course, key, temp)

    return dict(jax=jax, jnp=jnp, u0=u0[i], z_at=z_at, lag_grid=jax.jit(jax.vmap(lag, in_axes=(0, None, None, None))),
                lag=jax.jit(lag), record=jax.jit(record), profiles=profiles, courses=courses, keys=keys,
                n_trials=int(keys.shape[0]), n_periods=cfg.n_periods)


def field_differences(jax, ra, rb) -> dict:
    """{field path: (periods,) largest absolute difference of that field between two recordings}."""
    out = {}
    for (path, x), y in zip(jax.tree_util.tree_flatten_with_path(ra)[0], jax.tree_util.tree_leaves(rb)):
        if jax.numpy.issubdtype(x.dtype, jax.dtypes.prng_key):
            continue
        d = np.asarray(x, np.float64) - np.asarray(y, np.float64)
        d = np.abs(np.where(np.isfinite(d), d, 0.0))
        out[jax.tree_util.keystr(path)] = d.reshape(d.shape[0], -1).max(1)
    return out


def cause(diffs: dict) -> tuple[int, str, list]:
    """(period, cause, the five fields that differ most there) of the first 30-fold growth."""
    state = np.max(np.stack([v for k, v in diffs.items() if not k.startswith(".acc") and k != ".ranges"]), 0)
    prev = 1e-12
    for p in range(state.shape[0]):
        if state[p] > GROWTH * max(prev, 1e-9) and state[p] > 1e-6:
            top = sorted(((k, float(v[p])) for k, v in diffs.items() if not k.startswith(".acc")), key=lambda t: -t[1])
            for field, thr, label in CAUSES:
                if field in diffs and diffs[field][p] > thr:
                    return p, label, top[:5]
            return p, f"other: {top[0][0]}", top[:5]
        prev = max(prev, state[p])
    return -1, "none (the objective's own accumulator)", []


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pure_jax.bench.gradient_jumps", description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--riders", type=int, default=2, help="riders a step (one trial each on each of 4 courses)")
    ap.add_argument("--param", default="FB_coef")
    ap.add_argument("--point", default="defaults", choices=("defaults", "p1", "p2"))
    ap.add_argument("--temperature", type=float, default=0.05)
    ap.add_argument("--window", type=float, default=0.002, help="half-width, a fraction of the parameter's range")
    ap.add_argument("--grid", type=int, default=401)
    ap.add_argument("--jumps", type=int, default=6, help="largest jumps bisected per trial")
    ap.add_argument("--json")
    from pure_jax.cli import add_calibration_args
    add_calibration_args(ap)
    args = ap.parse_args(argv)
    from pure_jax.rider import calibration
    calibration.use(args.calibration)
    e = _setup(args)
    jax, z_at = e["jax"], e["z_at"]
    us = e["u0"] + np.linspace(-args.window, args.window, args.grid)
    zs = e["jnp"].stack([z_at(u) for u in us])
    per_cause = collections.defaultdict(lambda: [0, 0.0])
    rows, total, seen = [], 0.0, 0.0
    for j in range(e["n_trials"]):
        take = lambda t: jax.tree_util.tree_map(lambda x: x[j], t)
        trial = (take(e["profiles"]), take(e["courses"]), e["keys"][j])
        lag = np.asarray(e["lag_grid"](zs, *trial))
        steps = np.diff(lag)
        med = float(np.median(steps))
        total += lag[-1] - lag[0]
        seen += med * (args.grid - 1)
        for k in np.argsort(-np.abs(steps - med))[:args.jumps]:
            a, b, la, lb = us[k], us[k + 1], lag[k], lag[k + 1]
            for _ in range(60):
                m = 0.5 * (a + b)
                if m in (a, b):
                    break
                lm = float(e["lag"](z_at(m), *trial))
                if abs(lm - la) < abs(lm - lb):
                    a, la = m, lm
                else:
                    b, lb = m, lm
            period, label, top = cause(field_differences(jax, e["record"](z_at(a), *trial), e["record"](z_at(b), *trial)))
            per_cause[label][0] += 1
            per_cause[label][1] += lb - la
            rows.append({"trial": j, "jump": lb - la, "period": period, "cause": label, "fields": top})
            print(f"trial {j:3d} jump {lb - la:+.3g} s at period {period}: {label} ("
                  + "; ".join(f"{f} {d:.2g}" for f, d in top) + ")", flush=True)
    jumps = sum(v[1] for v in per_cause.values())
    print(f"\nlag change over the window, summed over {e['n_trials']} trials: {total:+.4g} s; the median step's "
          f"part (what a gradient sees): {seen:+.4g} s; the {len(rows)} jumps bisected: {jumps:+.4g} s")
    print(f"{'jumps':>5} {'sum (s)':>10}  cause")
    for label, (n, s) in sorted(per_cause.items(), key=lambda t: -abs(t[1][1])):
        print(f"{n:5d} {s:+10.4g}  {label}")
    if args.json:
        from pure_jax.fileio import atomic_path
        with atomic_path(args.json) as tmp:
            with open(tmp, "w") as f:
                json.dump({"args": vars(args), "total_change": total, "median_step_part": seen, "rows": rows,
                           "per_cause": {k: {"jumps": v[0], "sum": v[1]} for k, v in per_cause.items()}}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
