"""Forward against reverse mode of the tuner's gradient, as the horizon grows.

``python -m pure_jax.bench.mode_agreement [--seconds 5 20 50] [--temperature 0.05]
[--point defaults] [--x64] [--nudge 1e-6] [--json OUT]``

Both modes differentiate the same rollouts (the tuner's first training batch, 128 trials, at
the horizon given: :func:`pure_jax.bench.gradient_check.make_problem`), forward mode through
the early-exit loop, reverse mode through the full-length loop with each scan period
rematerialised (:meth:`optimise.tune.Problem.smooth_value_and_grad`). The two programs round
differently, so their values part by a few units in the last place; where the closed loop
magnifies such a difference over the horizon, the two gradients part by as much as it is
magnified. Their relative difference per parameter, against the value's, tells rounding that
stays small (both about machine precision) from a derivative that the horizon makes
ill-conditioned (the gradient's difference growing much faster than the value's). The same
is measured directly: the forward-mode gradient again with every tuned parameter moved by
``--nudge`` of its range (1e-6: a step that moves a smooth objective's gradient by about as
much, relative, as its value). ``--x64`` runs in float64 (``jax_enable_x64``; the tuner runs
float32). A diagnostic of the gradient, not a benchmark: each horizon compiles both programs
once.
"""
from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np


def compare(problem, values: dict, temperature: float, nudge: float = 1e-6) -> dict:
    """Value and gradient (node units) by both modes at ``values``, and by forward mode at every
    tuned parameter moved by ``nudge`` of its range; relative differences to the forward mode's."""
    from optimise import tune
    z = np.asarray(tune.from_values(values, problem.space), np.float64)
    dv = np.asarray(tune.dvalues_dz(z, problem.space), np.float64)
    span = np.array([hi - lo for lo, hi in zip(problem.space.lo, problem.space.hi)])
    out = {}
    for mode, reverse, zz in (("forward", False, z), ("reverse", True, z),
                              ("nudged", False, z + nudge * span / dv)):
        t0 = time.perf_counter()
        v, g, _, _ = problem.smooth_value_and_grad(zz, 0, temperature, reverse=reverse)
        out[mode] = {"value": float(v), "grad": (np.asarray(g, np.float64) / dv).tolist(),
                     "seconds": time.perf_counter() - t0}
    f = np.asarray(out["forward"]["grad"])
    for mode in ("reverse", "nudged"):
        out[f"{mode}_grad_rel"] = (np.abs(np.asarray(out[mode]["grad"]) - f) / np.maximum(np.abs(f), 1e-30)).tolist()
        out[f"{mode}_value_rel"] = abs(out[mode]["value"] - out["forward"]["value"]) / max(abs(out["forward"]["value"]), 1e-30)
    out["nudge"] = nudge
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pure_jax.bench.mode_agreement", description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, nargs="+", default=[5.0, 20.0, 50.0], help="horizons (s)")
    ap.add_argument("--temperature", type=float, default=0.05)
    ap.add_argument("--point", default="defaults", help="a point of pure_jax.bench.gradient_check.POINTS")
    ap.add_argument("--x64", action="store_true", help="float64 (the tuner runs float32)")
    ap.add_argument("--nudge", type=float, default=1e-6,
                    help="the forward-mode gradient again with every parameter moved by this fraction of its range")
    ap.add_argument("--json", help="write the figures here")
    from pure_jax.cli import add_calibration_args
    add_calibration_args(ap)
    args = ap.parse_args(argv)
    if args.x64:
        os.environ["JAX_ENABLE_X64"] = "1"
    import jax
    if args.x64:
        jax.config.update("jax_enable_x64", True)
    from pure_jax.rider import calibration
    calibration.use(args.calibration)
    from pure_jax.bench import gradient_check as gc
    values = gc.point_values(args.point)
    dtype = "float64" if args.x64 else "float32"
    rows = []
    for s in args.seconds:
        problem = gc.make_problem(s)
        r = compare(problem, values, args.temperature, args.nudge)
        r.update(seconds=s, names=list(problem.names), trials=int(problem.step_size))
        rows.append(r)
        for mode in ("reverse", "nudged"):
            rel = "  ".join(f"{n} {e:.1e}" for n, e in zip(problem.names, r[f"{mode}_grad_rel"]))
            print(f"{dtype} {s:4.0f} s, {r['trials']} trials, {mode:7s}: value {r[f'{mode}_value_rel']:.1e}; "
                  f"gradient {rel}", flush=True)
    if args.json:
        from pure_jax import fileio
        fileio.write_json(args.json, {"dtype": dtype, "temperature": args.temperature, "point": args.point,
                                      "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
