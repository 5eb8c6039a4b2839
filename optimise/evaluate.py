"""`pure-jax evaluate`: simulated trials with and without shared control (formats.md)."""
from __future__ import annotations

import sys

import jax
import numpy as np

from optimise import trials
from pure_jax import params as P
from pure_jax import sim
from pure_jax.errors import InputError
from pure_jax.rider import profile as rider_profile
from pure_jax.world import course as world_course


def riders_from_args(args, seed: int):
    """(ids, RiderProfile) from --riders-file or sampled from --group/--riders."""
    if getattr(args, "riders_file", None):
        return rider_profile.load_riders_csv(args.riders_file)
    if args.riders < 1:
        raise InputError("--riders", "", f"must be at least 1, got {args.riders}")
    profiles = rider_profile.sample_population(jax.random.key(seed + 7919), args.group, args.riders)
    return [f"{args.group}{i:03d}" for i in range(args.riders)], profiles


def evaluate(cfg, values, profiles, specs, n_trials, seed, progress=True):
    """Both modes on every rider x course x trial; returns the JSON-ready summary."""
    courses = world_course.stack_courses(specs)
    n_riders = int(np.shape(profiles.weight_kg)[0])
    table = trials.trial_table(n_riders, len(specs), n_trials, (sim.MODE_NO_SC, sim.MODE_SC))
    res = trials.run_trials(cfg, P.controller_params(values), profiles, courses, table, seed, progress=progress)
    out = {}
    for label, mode in (("sc", sim.MODE_SC), ("no_sc", sim.MODE_NO_SC)):
        m = table.mode == mode
        summary = trials.summarise(res, m)
        summary["per_course"] = {spec.name: trials.summarise(res, m & (table.course == i))
                                 for i, spec in enumerate(specs)}
        out[label] = summary
    return out, res, table


def main(args) -> int:
    from pure_jax.fileio import write_json

    values = P.load_params(args.params) if args.params else P.defaults()
    if args.trials < 1:
        raise InputError("--trials", "", f"must be at least 1, got {args.trials}")
    names = args.course or list(world_course.STUDY_COURSES.values())
    specs = [world_course.load_course(c) for c in names]
    ids, profiles = riders_from_args(args, args.seed)
    cfg = sim.SimConfig(backend=args.backend)
    n = len(ids) * len(specs) * args.trials * 2
    print(f"evaluate: {len(ids)} riders x {len(specs)} courses x {args.trials} trials x 2 modes = {n} trials "
          f"({args.backend} backend)", file=sys.stderr)
    out, _, _ = evaluate(cfg, values, profiles, specs, args.trials, args.seed)
    out["params"] = values
    out["riders"] = ids
    write_json(args.json, out)
    for label in ("no_sc", "sc"):
        m = out[label]
        print(f"{label:6s} Ci {m['Ci']:.2f}  Tc {m['Tc']:.1f} s  Ct {m['Ct']:.2f}  Cm {m['Cm']:.2f}  "
              f"failures {m['failures']:.2f}  completed {m['completed']:.2f}  fell {m['fell']}  diverged {m['diverged']}")
    print(f"wrote {args.json}")
    return 0
