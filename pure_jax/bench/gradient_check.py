"""The smooth objective's gradient against central differences, at the tuner's settings.

``python -m pure_jax.bench.gradient_check [--json OUT.json] [--seconds 50] [--temperatures 0.05 0.005]
[--points defaults p1 p2] [--steps 0.02 0.004] [--riders 6] [--mode fwd|rev]``

Builds :class:`optimise.tune.Problem` as ``pure-jax tune --group all`` does (``TuneConfig()``
defaults but the horizon: its first training batch of 128 trials, float32, the group's
weights, seed 0; ``--riders N`` takes N riders a step instead of 32) and at
each point and temperature compares ``Problem.smooth_value_and_grad`` (step 0's trials) with
central differences of ``Problem.smooth_value`` on the same trials, at two step sizes given
as fractions of each parameter's range (``P.LIVE_PARAMS[name].lo/.hi``).

Every figure is per unit of the parameter's range: ``dJ/du`` with ``u = (value - lo) / (hi -
lo)`` (the gradient in z, the tuner's coordinates, divided by ``du/dz``). An entry is
*steady* when its two differences agree within 10 % (relative to the larger), and *agrees*
when the gradient is within 10 % of the smaller step's difference (or 1e-3 absolute) with
the same sign.

Both are means over the batch's trials, so each entry also shows (forward mode) the paired
difference of the two over the trials, gradient less the smaller step's difference trial by
trial, with its 95 % interval (cluster bootstrap over riders): an interval off 0 (``*``) is a
disagreement that the trials' spread does not explain, one about 0 a gradient that is right on
average and noisy. ``tails``: trials whose gradient is more than ``TAIL`` times a typical
trial's difference away from its own (the gradient of a rollout blowing up).
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time

import numpy as np

#: The points checked: the node's defaults and two others (the tuned names only).
POINTS = {
    "defaults": None,
    "p1": {"eta": 3.1, "zeta": 0.4, "epsilon": 0.90, "FB_coef": 0.8, "LR_coef": 0.9},
    "p2": {"eta": 7.2, "zeta": 2.5, "epsilon": 0.75, "FB_coef": 0.2, "LR_coef": 1.3},
}
STEADY_REL = 0.10
AGREE_REL = 0.10
AGREE_ABS = 1e-3
#: A trial's gradient more than this many times the median |difference| of a trial away from its
#: own difference counts as a tail trial (:func:`check_point`).
TAIL = 10.0


def make_problem(seconds: float = 50.0, riders: int | None = None, seed: int = 0, group: str = "all"):
    """The tuner's Problem (``pure-jax tune --group G`` with its defaults), horizon ``seconds``;
    ``riders``: riders per step (one trial each on each of the step's courses)."""
    from optimise import objective, tune
    from pure_jax import params as P
    cfg = dataclasses.replace(tune.TuneConfig(), max_seconds=float(seconds))
    if riders is not None:
        cfg = dataclasses.replace(cfg, riders_per_step=int(riders), min_step_trials=1)
    weights = objective.parse_weights("", objective.GROUP_WEIGHTS[group])
    return tune.Problem(cfg, tune.group_sets(cfg, group, seed), P.DEFAULT_TUNED, P.defaults(), weights, seed)


def point_values(name: str) -> dict:
    from pure_jax import params as P
    vals = {n: P.LIVE_PARAMS[n].default for n in P.DEFAULT_TUNED}
    vals.update(POINTS[name] or {})
    return vals


def to_u(names, values: dict) -> np.ndarray:
    """Each tuned parameter's value as a fraction of its range (``P.LIVE_PARAMS[name].lo/.hi``)."""
    from pure_jax import params as P
    return np.array([(values[n] - P.LIVE_PARAMS[n].lo) / (P.LIVE_PARAMS[n].hi - P.LIVE_PARAMS[n].lo) for n in names])


def _u_to_z(u):
    u = np.clip(np.asarray(u, np.float64), 1e-6, 1 - 1e-6)
    return np.log(u / (1 - u))


def check_point(problem, values: dict, temperature: float, steps=(0.02, 0.004), step: int = 0, mode: str = "fwd"):
    """Rows (one per tuned parameter) of the gradient against central differences at ``values``.

    In forward mode every trial's gradient row and every trial's differences are kept, so each
    row also holds, over the trials (95 %, cluster bootstrap over riders, ``optimise.stats``):
    the gradient's mean with its interval, the smaller step's difference likewise, and their
    paired difference (gradient less difference, trial by trial): an interval that excludes 0
    is a disagreement the trials' spread does not explain. ``tail_trials`` counts the trials
    whose gradient lies more than ``TAIL`` times the median |difference| of a trial away from
    their own difference (gradients that blow up in a few rollouts)."""
    import jax.numpy as jnp
    from optimise import stats
    from pure_jax import params as P
    names = problem.names
    lo = np.array([P.LIVE_PARAMS[n].lo for n in names])
    hi = np.array([P.LIVE_PARAMS[n].hi for n in names])
    u0 = to_u(names, values)
    z0 = _u_to_z(u0)
    riders = np.asarray(problem.step_table(step).rider)
    t0 = time.perf_counter()
    if mode == "fwd":
        total, valid, jac = problem.smooth_trials(jnp.asarray(z0, jnp.float32), step, temperature, grad=True)
        den = max(float(valid.sum()), 1.0)
        value, gz = float(total.sum()) / den, jac.sum(0) / den
    else:
        value, gz = reverse_value_and_grad(problem, z0, step, temperature)
        jac = None
    t_grad = time.perf_counter() - t0
    gz = np.asarray(gz, np.float64)
    # the gradient in u: dJ/du = dJ/dz / (du/dz), du/dz = u (1 - u) at the float32 z the tuner uses
    zf = np.asarray(jnp.asarray(z0, jnp.float32), np.float64)
    uf = 1.0 / (1.0 + np.exp(-zf))
    gu = gz / (uf * (1.0 - uf))
    rows = []
    for i, n in enumerate(names):
        cds, per_trial = [], []
        for h in steps:
            up, dn = u0.copy(), u0.copy()
            up[i] += h
            dn[i] -= h
            zu, zd = _u_to_z(up), _u_to_z(dn)
            # the actual u the float32 z stand for (the step the objective saw)
            uu = 1.0 / (1.0 + np.exp(-np.float64(np.float32(zu[i]))))
            ud = 1.0 / (1.0 + np.exp(-np.float64(np.float32(zd[i]))))
            tu, vu = problem.smooth_trials(jnp.asarray(zu, jnp.float32), step, temperature)
            td, vd = problem.smooth_trials(jnp.asarray(zd, jnp.float32), step, temperature)
            cds.append((tu.sum() / max(vu.sum(), 1.0) - td.sum() / max(vd.sum(), 1.0)) / (uu - ud))
            per_trial.append(((tu - td) / (uu - ud), (vu > 0) & (vd > 0)))
        big, small = cds[0], cds[-1]
        steady = abs(big - small) <= STEADY_REL * max(abs(big), abs(small))
        g = float(gu[i])
        agrees = (abs(g - small) <= AGREE_REL * abs(small) and np.sign(g) == np.sign(small)) or abs(g - small) <= AGREE_ABS
        row = {"param": n, "value": float(values[n]), "grad": g, "cd": [float(c) for c in cds],
               "steady": bool(steady), "agrees": bool(agrees), "objective": float(value),
               "grad_seconds": t_grad, "range": float(hi[i] - lo[i])}
        if jac is not None:
            g_trial = jac[:, i] / (uf[i] * (1.0 - uf[i]))
            cd_trial, ok = per_trial[-1]
            ok = ok & (valid > 0)
            spread = lambda x: stats.mean(x, riders, ok)
            tail = TAIL * max(float(np.median(np.abs(cd_trial[ok]))), 1e-12)
            row.update(grad_mean=spread(g_trial).to_json(), cd_mean=spread(cd_trial).to_json(),
                       grad_less_cd=stats.paired_difference(cd_trial, g_trial, riders, ok)[0].to_json(),
                       tail_trials=int(np.sum(ok & (np.abs(g_trial - cd_trial) > tail))), trials=int(ok.sum()))
        rows.append(row)
    return rows


def trial_outcomes(problem, values: dict, step: int = 0) -> dict:
    """How the step's trials end at ``values`` (the exact loop, shared control on): a gradient
    at a point where the trials crash is the derivative of when they crash. Counts over the
    trials: finished, ended by a collision failure or a fall, and the mean time simulated."""
    import jax
    import jax.numpy as jnp
    from optimise import tune
    from pure_jax import params as P
    table = problem.step_table(step)
    prof, courses, keys, _ = problem._inputs(step, table)
    z = jnp.asarray(_u_to_z(to_u(problem.names, values)), jnp.float32)
    base = tuple(sorted(P.complete(problem.base).items()))
    res = jax.jit(lambda *a: tune._sc_results(problem.sim_cfg, problem.space, base, z, *a, 0.0))(prof, courses, keys)
    done, fail, fell = (np.asarray(res[k]) > 0 for k in ("completed", "failures", "fell"))
    return {"trials": int(done.size), "finished": int(done.sum()), "ended_by_failure": int((fail & ~done).sum()),
            "fell": int(fell.sum()), "mean_seconds": float(np.mean(np.asarray(res["sim_time"])))}


def reverse_value_and_grad(problem, z0, step: int, temperature: float):
    """The smooth objective and its gradient in z by reverse mode (:meth:`Problem.smooth_value_and_grad`
    with ``reverse=True``: ``jax.grad`` through the fixed-length, rematerialised loop)."""
    import jax.numpy as jnp
    value, g, _, _ = problem.smooth_value_and_grad(jnp.asarray(z0, jnp.float32), step, temperature, reverse=True)
    return float(value), np.asarray(g)


def _beyond_spread(r) -> bool:
    """The paired interval of gradient less difference excludes 0."""
    d = r.get("grad_less_cd")
    return d is not None and d["low"] is not None and (d["low"] > 0 or d["high"] < 0)


def summarise(rows) -> dict:
    n = len(rows)
    steady = [r for r in rows if r["steady"]]
    ok = [r for r in steady if r["agrees"]]
    return {"entries": n, "steady": len(steady), "steady_fraction": len(steady) / max(n, 1),
            "steady_agree": len(ok), "steady_agree_fraction": len(ok) / max(len(steady), 1),
            "all_agree": sum(r["agrees"] for r in rows),
            "beyond_spread": sum(_beyond_spread(r) for r in rows),
            "with_tail_trials": sum(r.get("tail_trials", 0) > 0 for r in rows)}


def print_table(rows, steps, file=sys.stdout):
    h = " ".join(f"{'CD ' + format(s, 'g'):>10}" for s in steps)
    print(f"{'point':>8} {'T':>6} {'param':>8} {'grad':>10} {h} {'steady':>6} {'agrees':>6}  "
          f"{'grad - CD ' + format(steps[-1], 'g') + ' over trials [95 %]':>36} {'tails':>5}", file=file)
    for r in rows:
        cds = " ".join(f"{c:10.4f}" for c in r["cd"])
        d = r.get("grad_less_cd")
        paired = (f"{d['mean']:+9.4f} [{d['low']:+9.4f}, {d['high']:+9.4f}]{'*' if _beyond_spread(r) else ' '}"
                  if d else f"{'':>33}")
        tails = f"{r['tail_trials']:>5}" if "tail_trials" in r else f"{'':>5}"
        print(f"{r['point']:>8} {r['temperature']:6g} {r['param']:>8} {r['grad']:10.4f} {cds} "
              f"{'yes' if r['steady'] else 'no':>6} {'yes' if r['agrees'] else 'no':>6}  {paired:>36} {tails}", file=file)
    s = summarise(rows)
    print(f"steady {s['steady']}/{s['entries']} ({100 * s['steady_fraction']:.0f} %), of which agree "
          f"{s['steady_agree']}/{s['steady']} ({100 * s['steady_agree_fraction']:.0f} %); all entries agreeing "
          f"{s['all_agree']}/{s['entries']}; gradient and difference apart beyond the trials' spread (*) "
          f"{s['beyond_spread']}/{s['entries']}; entries with tail trials {s['with_tail_trials']}/{s['entries']}",
          file=file)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pure_jax.bench.gradient_check", description=__doc__.splitlines()[0])
    ap.add_argument("--json", help="write the rows and the summary here")
    ap.add_argument("--seconds", type=float, default=50.0, help="horizon (default 50 s, the tuner's)")
    ap.add_argument("--riders", type=int, default=None, help="riders per step, one trial each on each of the "
                    "step's 4 courses (default: the tuner's batch, 32 riders, 128 trials)")
    ap.add_argument("--temperatures", type=float, nargs="+", default=[0.05, 0.005])
    ap.add_argument("--points", nargs="+", default=list(POINTS), choices=list(POINTS))
    ap.add_argument("--steps", type=float, nargs="+", default=[0.02, 0.004],
                    help="central-difference steps, fractions of each parameter's range (default 0.02 0.004)")
    ap.add_argument("--mode", choices=("fwd", "rev"), default="fwd",
                    help="fwd: Problem.smooth_value_and_grad (jacfwd); rev: the same by reverse mode")
    ap.add_argument("--seed", type=int, default=0)
    from pure_jax.cli import add_calibration_args
    add_calibration_args(ap)
    args = ap.parse_args(argv)
    from pure_jax.rider import calibration
    calibration.use(args.calibration)
    problem = make_problem(args.seconds, args.riders, args.seed)
    rows, outcomes = [], {}
    t0 = time.perf_counter()
    for pt in args.points:
        outcomes[pt] = o = trial_outcomes(problem, point_values(pt))
        print(f"[{pt}: {o['finished']}/{o['trials']} trials finish, {o['ended_by_failure']} end by a collision failure"
              f" or a fall ({o['fell']} falls), {o['mean_seconds']:.1f} s simulated on average]", file=sys.stderr)
        for temp in args.temperatures:
            for r in check_point(problem, point_values(pt), temp, tuple(args.steps), mode=args.mode):
                rows.append(dict(r, point=pt, temperature=temp))
            print(f"[{pt} T={temp:g} done, {time.perf_counter() - t0:.0f} s]", file=sys.stderr)
    print_table(rows, args.steps)
    if args.json:
        from pure_jax.fileio import atomic_path
        with atomic_path(args.json) as tmp:
            with open(tmp, "w") as f:
                json.dump({"seconds": args.seconds, "steps": args.steps, "mode": args.mode, "rows": rows,
                           "outcomes": outcomes, "summary": summarise(rows), "wall_s": time.perf_counter() - t0}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
