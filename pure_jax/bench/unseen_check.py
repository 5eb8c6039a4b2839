"""Tuned files against the node's defaults on courses and riders no tuning run ever sees.

``python -m pure_jax.bench.unseen_check --abu tuned/abu.yaml --mwcu tuned/mwcu.yaml --json OUT.json``

Six course shapes built here and nowhere else (an L-bend, a hairpin, a bent corridor with gates, a hall of
free-standing pillars, a steep zigzag and a double S), at the study's path widths (0.70,
0.80 and 0.90 m, narrowings of 0.65 and 0.70 m); 40 riders per group sampled from a key
no other command uses; two trials each, with and without shared control. Each group's
file is scored paired against the defaults (same riders, courses and noise), with 95 %
intervals over riders, and checked against targets.md: mean Ci at least 30 % lower with
the whole interval of the change below zero, mean Tc at most 5 % longer, and no more
falls or unfinished trials.
"""
from __future__ import annotations

import argparse
import math
import sys

import jax

from pure_jax.world.build_courses import corridor
from pure_jax.world.course import check_course

#: The riders' key: fold_in(key(RIDER_SEED), group index); used by this script alone.
RIDER_SEED = 8_675_309
TRIAL_SEED = 31_337
N_RIDERS, N_TRIALS = 40, 2


def _legs(turns_and_lengths):
    import numpy as np
    pts, h = [np.zeros(2)], 0.0
    for turn, length in turns_and_lengths:
        h += math.radians(turn)
        pts.append(pts[-1] + length * np.array([math.cos(h), math.sin(h)]))
    return np.array(pts)


def unseen_courses() -> list:
    """The six shapes; each passes the course checks (route clearance to every box)."""
    import numpy as np
    specs = [
        corridor("lbend_070", _legs([(0, 3.2), (-90, 3.2)]), 0.70),
        corridor("hairpin_080", _legs([(0, 3.0), (90, 1.9), (90, 3.0)]), 0.80),
        corridor("gates_090", _legs([(0, 3.0), (-30, 3.0), (30, 3.0)]), 0.90,
                 pinches=[(1.8, 0.325, 0.325, 2), (4.5, 0.35, 0.35, 2), (7.2, 0.325, 0.325, 2)]),
        corridor("steepzz_090", _legs([(0, 1.2), (55, 2.2), (-110, 2.2), (110, 2.2), (-55, 1.2)]), 0.90,
                 pinches=[(3.4, 0.35, 0.35, 1), (5.6, 0.35, 0.35, 1)]),
        corridor("doubles_080", _legs([(0, 2.6), (75, 2.2), (-75, 2.2), (-75, 2.2), (75, 2.6)]), 0.80),
    ]
    # a 1.6 m hall with staggered free-standing boxes; the route weaves between them
    xs = [2.4, 4.6, 6.8]
    pillars, route = [], [np.zeros(2)]
    for i, x in enumerate(xs):
        side = 1.0 if i % 2 == 0 else -1.0
        pillars.append([x, side * 0.32, 0.40, 0.30, 0.0])
        route += [np.array([x - 0.7, -side * 0.30]), np.array([x + 0.7, -side * 0.30])]
    route.append(np.array([9.0, 0.0]))
    specs.append(corridor("pillars_160", [(0, 0), (9.0, 0)], 1.6, extra_boxes=pillars, route=np.array(route)))
    for s in specs:
        problems = check_course(s)
        if problems:
            raise RuntimeError(f"{s.name}: {problems[0]}")
    return specs


def check(group_files: dict, progress: bool = True) -> dict:
    from optimise import compare, evaluate
    from pure_jax import params as P
    from pure_jax import sim
    from pure_jax.rider import profile as rider_profile

    specs = unseen_courses()
    out = {"courses": [s.name for s in specs], "riders_per_group": N_RIDERS, "trials": N_TRIALS, "groups": {}}
    for group, path in group_files.items():
        profiles = rider_profile.sample_population(
            jax.random.fold_in(jax.random.key(RIDER_SEED), rider_profile.GROUPS.index(group)), group, N_RIDERS)
        summary, _, _ = evaluate.compare_files(sim.SimConfig(), P.defaults(), P.load_params(path), profiles, specs,
                                               N_TRIALS, TRIAL_SEED, progress=progress)
        pooled = summary["paired"][compare.POOLED]["vs_a"]["b"]
        ci, tc = pooled["Ci"], pooled["Tc"]
        verdict = {
            "ci_at_least_30pct_lower": ci["relative"]["mean"] is not None and ci["relative"]["mean"] <= -0.30,
            "ci_interval_below_zero": ci["change"]["high"] is not None and ci["change"]["high"] < 0,
            "tc_at_most_5pct_longer": tc["relative"]["mean"] is not None and tc["relative"]["mean"] <= 0.05,
            "no_more_falls": pooled["fell"]["b"] <= pooled["fell"]["a"],
            "no_more_unfinished": pooled["unfinished"]["b"] <= pooled["unfinished"]["a"],
        }
        out["groups"][group] = {"file": path, "params": P.load_params(path), "paired": summary["paired"],
                                "claims": summary["claims"], "verdict": verdict, "meets_target": all(verdict.values()),
                                "figures": {k: summary[k]["intervals"] for k in ("no_sc", "a", "b")}}
    return out


def main(argv=None) -> int:
    from pure_jax.fileio import write_json
    ap = argparse.ArgumentParser(prog="python -m pure_jax.bench.unseen_check", description=__doc__.split("\n\n")[0])
    ap.add_argument("--abu", help="the file tuned for able-bodied users")
    ap.add_argument("--mwcu", help="the file tuned for manual wheelchair users")
    ap.add_argument("--json", required=True)
    from pure_jax.cli import add_calibration_args
    add_calibration_args(ap)
    a = ap.parse_args(argv)
    from pure_jax.rider import calibration
    calibration.use(a.calibration)
    files = {g: p for g, p in (("abu", a.abu), ("mwcu", a.mwcu)) if p}
    if not files:
        ap.error("give --abu and/or --mwcu")
    out = check(files)
    write_json(a.json, out)
    for g, r in out["groups"].items():
        p = r["paired"]["pooled"]["vs_a"]["b"]
        ci, tc = p["Ci"], p["Tc"]
        print(f"{g}: Ci change {ci['change']['mean']:+.3f} [{ci['change']['low']:+.3f}, {ci['change']['high']:+.3f}] "
              f"({100 * ci['relative']['mean']:+.1f} % [{100 * ci['relative']['low']:+.1f}, "
              f"{100 * ci['relative']['high']:+.1f}]), Tc {100 * tc['relative']['mean']:+.1f} % "
              f"[{100 * tc['relative']['low']:+.1f}, {100 * tc['relative']['high']:+.1f}], falls "
              f"{p['fell']['a']} -> {p['fell']['b']}, unfinished {p['unfinished']['a']} -> {p['unfinished']['b']}; "
              f"{ci['change']['n_trials']} paired trials, {ci['change']['n_riders']} riders; "
              f"target {'met' if r['meets_target'] else 'NOT met'}")
        for c in r["claims"]:
            print(f"  {c}")
    print(f"wrote {a.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
