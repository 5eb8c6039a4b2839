"""Lateral weave: how much each simulated rider's robot oscillates sideways.

``python -m optimise.weave --out DIR [--vary NAME=VALUE ...]``

The measure (:func:`lateral_amplitude`): the robot's velocity sampled once per scan period
(20 Hz); its direction of travel is the 1 s moving average of the velocity; the lateral
velocity is the component across that direction, less its own 1 s moving average (the
slow corrections of a rider following a route); the amplitude is sqrt(2) times the RMS of
what remains, after the first second and until the trial ends. A sideways sine of
amplitude A at 1 Hz or faster scores A. A rider *weaves* when the amplitude reaches
:data:`WEAVE_AMPLITUDE` (0.15 m/s: at 1 Hz, +-2.4 cm of sideways motion, half the 5 cm
margin a 0.60 m robot has in the study's 0.70 m path).

The command rides 40 riders of each group once on every built-in course, six shapes no
tuning job sees (a hall of free-standing pillars among them) and three generated halls of
obstacles, with and without shared control at the node's defaults, and reports each rider's amplitude (the mean over their
trials), the riders who weave, and Ci in each mode with its 95 % interval. ``--vary``
changes rider traits or controller parameters for a diagnosis (e.g. ``feedback_gain=0``,
``reaction_delay*0.5``, ``LR_coef=0.3``).
"""
from __future__ import annotations

import argparse
import os
import sys

import jax
import jax.numpy as jnp
import numpy as np

WEAVE_AMPLITUDE = 0.15   # m/s
WINDOW_S = 1.0
RIDER_SEED = 5_551_212   # the riders' key: fold_in(key(RIDER_SEED), group); used here alone
TRIAL_SEED = 4_242


def _moving_average(x: np.ndarray, n: int) -> np.ndarray:
    """Centred moving average over ``n`` samples along axis 0 (edges: the shorter window)."""
    c = np.cumsum(np.concatenate([np.zeros((1,) + x.shape[1:]), x]), axis=0)
    idx = np.arange(len(x))
    lo = np.clip(idx - n // 2, 0, len(x))
    hi = np.clip(idx - n // 2 + n, 0, len(x))
    return (c[hi] - c[lo]) / (hi - lo).reshape((-1,) + (1,) * (x.ndim - 1))


def lateral_amplitude(vel: np.ndarray, n_valid: int, hz: float) -> float:
    """Amplitude (m/s) of the sideways oscillation of one trial's velocity ``vel`` (P, 2)
    sampled at ``hz``, over its first ``n_valid`` samples (module docstring)."""
    n = int(round(WINDOW_S * hz))
    v = np.asarray(vel, np.float64)[:n_valid]
    if len(v) < 3 * n:
        return float("nan")
    d = _moving_average(v, n)
    d = d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-6)
    lat = d[:, 0] * v[:, 1] - d[:, 1] * v[:, 0]
    rest = (lat - _moving_average(lat, n))[n:]
    return float(np.sqrt(2.0 * np.mean(rest ** 2)))


#: Generated courses of free-standing obstacles in a hall, at seeds no tuning job draws.
OBSTACLE_SEEDS = (9_000_001, 9_000_002, 9_000_003)


def weave_courses():
    """Every built-in course, the six shapes of :func:`pure_jax.bench.unseen_check.unseen_courses`
    (a hall of free-standing pillars among them) and three generated halls of obstacles."""
    from pure_jax.bench.unseen_check import unseen_courses
    from pure_jax.world import build_courses, course as world_course
    return ([world_course.load_course(c) for c in world_course.BUILTIN_COURSES] + unseen_courses()
            + [build_courses.generate(s, "obstacle") for s in OBSTACLE_SEEDS])


def parse_vary(items) -> tuple[dict, dict]:
    """``NAME=VALUE`` (set) or ``NAME*FACTOR`` (scale) for rider traits; ``NAME=VALUE`` for
    the node's live parameters. Returns (rider changes, parameter values)."""
    from pure_jax import params as P
    from pure_jax.errors import InputError
    from pure_jax.rider.profile import RiderProfile
    rider, values = {}, {}
    for item in items or []:
        op = "*" if "*" in item else "="
        name, _, text = item.partition(op)
        try:
            x = float(text)
        except ValueError:
            raise InputError("--vary", item, "expected NAME=VALUE or NAME*FACTOR") from None
        if name in RiderProfile._fields and name != "group":
            rider[name] = (op, x)
        elif name in P.LIVE_PARAMS and op == "=":
            values[name] = x
        else:
            raise InputError("--vary", item, "not a rider trait (NAME=VALUE or NAME*FACTOR) or a live parameter "
                             "(NAME=VALUE)")
    return rider, values


def run(vary=(), n_riders: int = 40, progress: bool = True, courses=None) -> dict:
    """Every rider once on every course in both modes; per rider and mode the amplitude and Ci."""
    from optimise import compare, trials
    from pure_jax import params as P
    from pure_jax import sim
    from pure_jax.rider import calibration, profile as rider_profile
    from pure_jax.world import course as world_course

    rider_change, values = parse_vary(vary)
    values = {**P.defaults(), **values}
    parts = [rider_profile.sample_population(jax.random.fold_in(jax.random.key(RIDER_SEED), g), name, n_riders)
             for g, name in enumerate(rider_profile.GROUPS)]
    profiles = jax.tree.map(lambda *xs: jnp.concatenate(xs), *parts)
    for name, (op, x) in rider_change.items():
        old = getattr(profiles, name)
        profiles = profiles._replace(**{name: (old * x if op == "*" else jnp.full_like(old, x))})
    specs = weave_courses()
    if courses:
        specs = [s for s in specs if s.name in courses]
        if not specs:
            from pure_jax.errors import InputError
            raise InputError("--course", ",".join(courses), "none of these is among the courses of this check")
    courses = world_course.stack_courses(specs)
    modes = (sim.MODE_NO_SC, sim.MODE_SC)
    table = trials.trial_table(2 * n_riders, len(specs), 1, modes)
    res = trials.run_trials(sim.SimConfig(), P.controller_params(values), profiles, courses, table, TRIAL_SEED,
                            desc="weave", progress=progress, weave=True)
    amp = res["weave"]
    group = np.repeat(np.arange(2), n_riders)
    out = {"vary": list(vary), "params": values, "courses": [s.name for s in specs], "riders_per_group": n_riders,
           "weave_amplitude_threshold": WEAVE_AMPLITUDE, "calibration": calibration.describe(), "modes": {}}
    for label, mode in (("no_sc", sim.MODE_NO_SC), ("sc", sim.MODE_SC)):
        m = table.mode == mode
        per_rider = np.array([np.nanmean(amp[m & (table.rider == r)]) for r in range(2 * n_riders)])
        by_course = {s.name: compare.figures(res, table.rider, m & (table.course == c), TRIAL_SEED)["Ci"]
                     for c, s in enumerate(specs)}
        out["modes"][label] = {
            "amplitude_per_rider": [float(a) for a in per_rider],
            "weaving_riders": int(np.sum(per_rider >= WEAVE_AMPLITUDE)),
            "weaving_riders_by_group": {g: int(np.sum(per_rider[group == gi] >= WEAVE_AMPLITUDE))
                                        for gi, g in enumerate(rider_profile.GROUPS)},
            "amplitude_median": float(np.nanmedian(per_rider)), "amplitude_max": float(np.nanmax(per_rider)),
            "Ci": compare.figures(res, table.rider, m, TRIAL_SEED)["Ci"], "Ci_by_course": by_course,
        }
    a, b = (table.mode == sim.MODE_NO_SC), (table.mode == sim.MODE_SC)
    ra = {k: v[a] for k, v in res.items()}
    rb = {k: v[b] for k, v in res.items()}
    clusters, course = table.rider[a], table.course[a]
    grp = group[clusters]
    out["sc_minus_no_sc_Ci"] = {"pooled": compare.paired(ra, rb, clusters, None, TRIAL_SEED)["Ci"]["change"],
                                **{s.name: compare.paired(ra, rb, clusters, course == c, TRIAL_SEED)["Ci"]["change"]
                                   for c, s in enumerate(specs)}}
    out["sc_minus_no_sc_Ci_by_group"] = {
        g: {s.name: compare.paired(ra, rb, clusters, (course == c) & (grp == gi), TRIAL_SEED)["Ci"]["change"]
            for c, s in enumerate(specs)} for gi, g in enumerate(rider_profile.GROUPS)}
    out["sc_no_worse_everywhere"] = {g: all(v["mean"] is None or v["mean"] <= 0 for v in d.values())
                                     for g, d in out["sc_minus_no_sc_Ci_by_group"].items()}
    out["trials"] = int(len(amp))
    return out


def figure(out: dict, path: str):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from pure_jax.fileio import atomic_path

    n = out["riders_per_group"]
    fig, ax = plt.subplots(figsize=(10, 3.8))
    x = np.arange(2 * n)
    for label, name, dx in (("no_sc", "no shared control", -0.2), ("sc", "shared control (node defaults)", 0.2)):
        ax.bar(x + dx, out["modes"][label]["amplitude_per_rider"], 0.4, label=name)
    ax.axhline(WEAVE_AMPLITUDE, color="k", ls="--", lw=0.8, label=f"weave ({WEAVE_AMPLITUDE} m/s)")
    ax.axvline(n - 0.5, color="grey", lw=0.8)
    ax.set_xlabel(f"rider (ABU 0-{n - 1}, mWCU {n}-{2 * n - 1})")
    ax.set_ylabel("lateral oscillation amplitude (m/s)")
    title = "Sideways weave per rider, mean over " + ", ".join(out["courses"])
    if out["vary"]:
        title += " | " + " ".join(out["vary"])
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


def main(argv=None) -> int:
    from pure_jax.fileio import write_json
    from pure_jax.cli import add_calibration_args
    from pure_jax.rider import calibration
    ap = argparse.ArgumentParser(prog="python -m optimise.weave", description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, help="output directory (weave.json, weave.png)")
    ap.add_argument("--vary", nargs="+", metavar="CHANGE", help="NAME=VALUE or NAME*FACTOR (rider traits), "
                    "NAME=VALUE (live parameters)")
    ap.add_argument("--riders", type=int, default=40, help="riders per group (default 40)")
    add_calibration_args(ap)
    ap.add_argument("--course", nargs="+", help="only these of the check's courses (by name)")
    a = ap.parse_args(argv)
    calibration.use(a.calibration)
    out = run(a.vary or (), a.riders, courses=a.course)
    os.makedirs(a.out, exist_ok=True)
    write_json(os.path.join(a.out, "weave.json"), out)
    figure(out, os.path.join(a.out, "weave.png"))
    for label in ("no_sc", "sc"):
        m = out["modes"][label]
        ci = m["Ci"]
        print(f"{label}: weaving riders {m['weaving_riders']} of {2 * out['riders_per_group']} "
              f"{m['weaving_riders_by_group']}, amplitude median {m['amplitude_median']:.3f} max "
              f"{m['amplitude_max']:.3f} m/s; Ci {ci['mean']:.2f} [{ci['low']:.2f}, {ci['high']:.2f}]; "
              + ", ".join(f"{k} {v['mean']:.2f}" for k, v in m["Ci_by_course"].items()))
    print("shared control's Ci less no shared control's, paired: " + ", ".join(
        f"{k} {v['mean']:+.2f} [{v['low']:+.2f}, {v['high']:+.2f}]" for k, v in out["sc_minus_no_sc_Ci"].items()))
    for g, d in out["sc_minus_no_sc_Ci_by_group"].items():
        worse = [f"{k} {v['mean']:+.2f} [{v['low']:+.2f}, {v['high']:+.2f}]" for k, v in d.items()
                 if v["mean"] is not None and v["mean"] > 0]
        print(f"{g}: shared control collides more than none on {len(worse)} of {len(d)} courses"
              + (": " + ", ".join(worse) if worse else ""))
    print(f"{out['trials']} trials; wrote {a.out}/weave.json, weave.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
