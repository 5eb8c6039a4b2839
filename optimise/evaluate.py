"""`pure-jax evaluate`: simulated trials with and without shared control (formats.md).

Every trial of a parameter set runs on the same rider, course and noise key as the same
trial without shared control (and, with ``--compare A.yaml B.yaml``, as the same trial
of the other file): common random numbers, so differences are paired. Every mean in
the JSON has its 95 % interval (a cluster bootstrap over riders) under ``intervals``.
"""
from __future__ import annotations

import csv
import io
import os
import sys

import jax
import numpy as np

from optimise import compare, trials
from pure_jax import params as P
from pure_jax import sim
from pure_jax.errors import InputError
from pure_jax.rider import calibration, profile as rider_profile
from pure_jax.world import course as world_course

#: Columns of ``--trials-csv`` (one row per trial).
CSV_COLUMNS = ("rider", "group", "course", "trial", "mode", "params", "Ci", "Ct", "Cm", "Tc", "completed", "failure",
               "fell", "diverged", "intrusiveness")


def riders_from_args(args, seed: int):
    """(ids, RiderProfile) from --riders-file or sampled from --group/--riders."""
    if getattr(args, "riders_file", None):
        return rider_profile.load_riders_csv(args.riders_file)
    if args.riders < 1:
        raise InputError("--riders", "", f"must be at least 1, got {args.riders}")
    profiles = rider_profile.sample_population(jax.random.key(seed + 7919), args.group, args.riders)
    return [f"{args.group}{i:03d}" for i in range(args.riders)], profiles


def _summary(res, table, mask, specs, seed: int) -> dict:
    """formats.md's M (means per trial, per course) with every mean's interval beside it."""
    out = trials.summarise(res, mask)
    out["intervals"] = compare.figures(res, table.rider, mask, seed)
    out["per_course"] = {}
    for i, spec in enumerate(specs):
        m = mask & (table.course == i)
        out["per_course"][spec.name] = dict(trials.summarise(res, m), intervals=compare.figures(res, table.rider, m, seed))
    return out


def _take(res: dict, mask: np.ndarray) -> dict:
    return {k: np.asarray(v)[mask] for k, v in res.items()}


def evaluate(cfg, values, profiles, specs, n_trials, seed, progress=True):
    """Both modes on every rider x course x trial; returns (the JSON-ready summary, the
    per-trial results, the trial table)."""
    courses = world_course.stack_courses(specs)
    n_riders = int(np.shape(profiles.weight_kg)[0])
    table = trials.trial_table(n_riders, len(specs), n_trials, (sim.MODE_NO_SC, sim.MODE_SC))
    res = trials.run_trials(cfg, P.controller_params(values), profiles, courses, table, seed, progress=progress)
    out = {label: _summary(res, table, table.mode == mode, specs, seed)
           for label, mode in (("sc", sim.MODE_SC), ("no_sc", sim.MODE_NO_SC))}
    return out, res, table


def compare_files(cfg, values_a, values_b, profiles, specs, n_trials, seed, progress=True):
    """Two parameter sets and no shared control on the same trials (same keys); returns
    (the JSON-ready summary with the paired changes of b against a, {label: results}, table)."""
    courses = world_course.stack_courses(specs)
    n_riders = int(np.shape(profiles.weight_kg)[0])
    table = trials.trial_table(n_riders, len(specs), n_trials, (sim.MODE_SC,))
    keys = trials.trial_keys(seed, table)
    no_sc_table = table._replace(mode=np.full_like(table.mode, sim.MODE_NO_SC))
    results = {"no_sc": trials.run_trials(cfg, P.controller_params(values_a), profiles, courses, no_sc_table, seed,
                                          desc="no shared control", progress=progress, keys=keys),
               "a": trials.run_trials(cfg, P.controller_params(values_a), profiles, courses, table, seed, desc="A",
                                      progress=progress, keys=keys),
               "b": trials.run_trials(cfg, P.controller_params(values_b), profiles, courses, table, seed, desc="B",
                                      progress=progress, keys=keys)}
    everything = np.ones(len(table.rider), bool)
    out = {lab: _summary(res, table, everything, specs, seed) for lab, res in results.items()}
    masks = compare.block_masks(table.course, [s.name for s in specs])
    out["paired"] = compare.compare_sets(results, table.rider, masks, "a", ["b"], no_sc="no_sc", seed=seed)
    out["claims"] = compare.claims(out["paired"], "a", "b")
    return out, results, table


def trials_csv(rows) -> str:
    """``rows``: (results, table, params label, rider ids, rider groups, course specs) per
    block of trials; one CSV row per trial (:data:`CSV_COLUMNS`)."""
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(CSV_COLUMNS)
    return buf.getvalue() + "".join(_csv_rows(*r) for r in rows)


def _csv_rows(res, table, label, ids, groups, specs) -> str:
    buf = io.StringIO()
    w = csv.writer(buf)
    f = lambda k, i: f"{float(res[k][i]):.6g}"
    for i in range(len(table.rider)):
        mode = "sc" if table.mode[i] == sim.MODE_SC else "no_sc"
        r = int(table.rider[i])
        w.writerow([ids[r], groups[r], specs[int(table.course[i])].name, int(table.trial[i]), mode,
                    label if mode == "sc" else "none", f("Ci", i), f("Ct", i), f("Cm", i), f("Tc", i),
                    int(res["completed"][i] > 0), f("failures", i), int(res["fell"][i] > 0),
                    int(res["diverged"][i] > 0), f("intrusiveness", i)])
    return buf.getvalue()


def _line(label: str, m: dict) -> str:
    iv = m["intervals"]
    c = lambda k, fmt: (f"{iv[k]['mean']:{fmt}} [{iv[k]['low']:{fmt}}, {iv[k]['high']:{fmt}}]"
                        if iv[k]["mean"] is not None and iv[k]["low"] is not None else
                        ("n/a" if iv[k]["mean"] is None else f"{iv[k]['mean']:{fmt}}"))
    return (f"{label:7s} Ci {c('Ci', '.2f')}  Tc {c('Tc', '.1f')} s  Ct {m['Ct']:.2f}  Cm {m['Cm']:.2f}  "
            f"failures {m['failures']:.2f}  completed {m['completed']:.2f}  fell {m['fell']}  diverged {m['diverged']}")


def main(args) -> int:
    from pure_jax.fileio import write_json, write_text

    if args.trials < 1:
        raise InputError("--trials", "", f"must be at least 1, got {args.trials}")
    compare_paths = getattr(args, "compare", None)
    if compare_paths and args.params:
        raise InputError("--compare", "", "give either --params or --compare A.yaml B.yaml, not both")
    if compare_paths:
        values_a, values_b = (P.load_params(p) for p in compare_paths)
    else:
        values_a = P.load_params(args.params) if args.params else P.defaults()
    names = args.course or list(world_course.STUDY_COURSES.values())
    specs = [world_course.load_course(c) for c in names]
    ids, profiles = riders_from_args(args, args.seed)
    groups = [rider_profile.GROUPS[int(g)] for g in np.asarray(profiles.group)]
    cfg = sim.SimConfig(backend=args.backend)
    n_sets = 3 if compare_paths else 2
    n = len(ids) * len(specs) * args.trials * n_sets
    print(f"evaluate: {len(ids)} riders x {len(specs)} courses x {args.trials} trials x {n_sets} "
          f"{'(no shared control, A, B)' if compare_paths else 'modes'} = {n} trials ({args.backend} backend)",
          file=sys.stderr)
    if compare_paths:
        out, results, table = compare_files(cfg, values_a, values_b, profiles, specs, args.trials, args.seed)
        out["params"] = {"a": values_a, "b": values_b, "files": list(compare_paths)}
        csv_rows = [(results["no_sc"], table._replace(mode=np.full_like(table.mode, sim.MODE_NO_SC)), "none", ids,
                     groups, specs),
                    (results["a"], table, os.path.basename(compare_paths[0]), ids, groups, specs),
                    (results["b"], table, os.path.basename(compare_paths[1]), ids, groups, specs)]
    else:
        out, res, table = evaluate(cfg, values_a, profiles, specs, args.trials, args.seed)
        out["params"] = values_a
        csv_rows = [(res, table, os.path.basename(args.params) if args.params else "defaults", ids, groups, specs)]
    out["riders"] = ids
    out["seed"] = args.seed
    out["calibration"] = calibration.describe()
    text = trials_csv(csv_rows) if getattr(args, "trials_csv", None) else None
    write_json(args.json, out)
    if text is not None:
        write_text(args.trials_csv, text)
    for label in (("no_sc", "a", "b") if compare_paths else ("no_sc", "sc")):
        print(_line(label, out[label]))
    if compare_paths:
        for line in out["claims"]:
            print(f"B vs A: {line}")
    print(f"wrote {args.json}" + (f" and {args.trials_csv}" if text is not None else ""))
    return 0
