"""Do the two physics backends agree on what matters for tuning? (targets.md, Faithfulness)

Runs the same trials (riders x courses x trials, shared control on) under 8 parameter
sets on the reduced and the MJX backend and reports the mean Ci per set on each, and
the Spearman rank correlation of the two rankings (target >= 0.8).

    python -m pure_jax.bench.backends --json docs/backends.json [--riders 4] [--trials 1]
"""
from __future__ import annotations

import argparse
import json
import sys
import time

import jax
import numpy as np

#: Eight parameter sets spread over the tuned knobs (defaults first).
PARAM_SETS = [
    {},
    {"eta": 1.0, "zeta": 0.2, "epsilon": 0.5},
    {"eta": 9.0, "zeta": 3.0, "epsilon": 0.96},
    {"eta": 2.5, "zeta": 5.0, "epsilon": 0.8},
    {"eta": 7.5, "zeta": 0.5, "epsilon": 0.3},
    {"eta": 0.2, "zeta": 0.0, "epsilon": 0.96, "FB_coef": 0.05, "LR_coef": 0.1},
    {"eta": 5.0, "zeta": 8.0, "epsilon": 0.9, "FB_coef": 1.0},
    {"eta": 10.0, "zeta": 1.0, "epsilon": 0.6, "FB_coef": 0.6, "LR_coef": 1.8},
]


def spearman(a, b) -> float:
    ra = np.argsort(np.argsort(a)).astype(float)
    rb = np.argsort(np.argsort(b)).astype(float)
    ra, rb = ra - ra.mean(), rb - rb.mean()
    return float((ra @ rb) / np.sqrt((ra @ ra) * (rb @ rb)))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", required=True)
    ap.add_argument("--riders", type=int, default=4)
    ap.add_argument("--trials", type=int, default=1)
    ap.add_argument("--courses", nargs="+", default=["st_narrow", "zz_narrow"])
    a = ap.parse_args()
    from optimise import trials
    from pure_jax import params as P, sim
    from pure_jax.fileio import write_json
    from pure_jax.rider import profile as rider_profile
    from pure_jax.world import course as world_course

    specs = [world_course.load_course(c) for c in a.courses]
    courses = world_course.stack_courses(specs)
    profiles = rider_profile.sample_population(jax.random.key(11), "all", a.riders)
    table = trials.trial_table(a.riders, len(specs), a.trials, (sim.MODE_SC,))
    out = {"param_sets": PARAM_SETS, "riders": a.riders, "courses": a.courses, "trials": a.trials}
    for backend in ("reduced", "mjx"):
        cfg = sim.SimConfig(backend=backend)
        t0 = time.perf_counter()
        cis = []
        for i, values in enumerate(PARAM_SETS):
            res = trials.run_trials(cfg, P.controller_params(values), profiles, courses, table, seed=5,
                                    desc=f"{backend} set {i + 1}/8")
            cis.append(trials.summarise(res)["Ci"])
        out[backend] = {"mean_Ci": cis, "wall_s": time.perf_counter() - t0}
        print(f"{backend}: mean Ci per set {np.round(cis, 2).tolist()}", file=sys.stderr)
    out["spearman"] = spearman(out["reduced"]["mean_Ci"], out["mjx"]["mean_Ci"])
    write_json(a.json, out)
    print(json.dumps({"spearman": out["spearman"], "reduced": out["reduced"]["mean_Ci"], "mjx": out["mjx"]["mean_Ci"]}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
