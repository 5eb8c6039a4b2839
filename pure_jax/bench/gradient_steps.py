"""The gradient method's step rule, chosen on validation: normalised steps against Adam.

``python -m pure_jax.bench.gradient_steps [--seeds 0 1 2] [--group all] [--json OUT]``

For each seed and each rule, ``pure-jax tune --group G --method grad --seed S`` with the
tuner's own sizes, and the rule's validation figure: the paired change of the exact objective
against the node's defaults on the job's 1,000 validation trials, with its 95 % interval
(cluster bootstrap over riders), and the iterate it ends at. ``normalised`` is
:func:`optimise.tune.gradient_optimizer` (a step of ``lr`` along the negative gradient's
direction), ``adam`` is ``optax.adam(lr)`` at the same ``lr``. Each job takes about 5 minutes
alone on 2 cores; the test set is run by each job as always but not read here (the choice is
made on validation).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile

RULES = ("normalised", "adam")


def run_rule(rule: str, seed: int, group: str, out_dir: str, calibration=None) -> dict:
    import optax
    from optimise import tune
    from pure_jax import cli
    keep = tune.gradient_optimizer
    if rule == "adam":
        tune.gradient_optimizer = lambda lr: optax.adam(lr)
    try:
        rc = cli.main(["tune", "--group", group, "--method", "grad", "--seed", str(seed), "--out", out_dir]
                      + (["--calibration", calibration] if calibration else []))
    finally:
        tune.gradient_optimizer = keep
    if rc:
        raise SystemExit(f"tune exited with {rc} ({rule}, seed {seed})")
    with open(os.path.join(out_dir, f"{group}.json")) as f:
        prov = json.load(f)
    change = prov["validation"]["grad"]["objective_change"]["change"]
    return {"rule": rule, "seed": seed, "change": change, "values": prov["history"]["grad"][-1]["values"],
            "validation_Ci": prov["validation"]["grad"]["Ci"], "defaults_Ci": prov["validation"]["defaults"]["Ci"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pure_jax.bench.gradient_steps", description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--group", default="all", choices=("abu", "mwcu", "all"))
    ap.add_argument("--json", help="write the figures here")
    from pure_jax.cli import add_calibration_args
    add_calibration_args(ap)
    args = ap.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in args.seeds:
            for rule in RULES:
                r = run_rule(rule, seed, args.group, os.path.join(tmp, f"{rule}_{seed}"), args.calibration)
                rows.append(r)
                c = r["change"]
                print(f"seed {seed} {rule:10s}: validation objective change {c['mean']:+.3f} "
                      f"[{c['low']:+.3f}, {c['high']:+.3f}] ({c['n_trials']} paired trials); Ci "
                      f"{r['defaults_Ci']['mean']:.2f} -> {r['validation_Ci']['mean']:.2f}", flush=True)
    for rule in RULES:
        ch = [r["change"] for r in rows if r["rule"] == rule]
        below = sum(c["high"] < 0 for c in ch)
        print(f"{rule:10s}: mean change {sum(c['mean'] for c in ch) / len(ch):+.3f}; "
              f"wholly below zero at {below} of {len(ch)} seeds")
    if args.json:
        from pure_jax import fileio
        fileio.write_json(args.json, {"group": args.group, "rows": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
