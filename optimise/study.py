"""`pure-jax study`: the simulated counterpart of the published study (facts.md).

Protocol per rider: 2 courses (ST, ZZ) x 2 widths x 2 modes (no shared control,
shared control) x 3 trials = 24 trials; 10 riders per group sampled from Table I.
Statistics as the paper's Table II: per rider, the mean over their trials of a
condition; then the mean and standard error over riders.
"""
from __future__ import annotations

import csv
import io
import os
import sys
import warnings

import jax
import jax.numpy as jnp
import numpy as np

from optimise import compare, trials
from pure_jax import params as P
from pure_jax import sim
from pure_jax.rider import profile as rider_profile
from pure_jax.world import course as world_course

#: Table II of the paper (mean, standard error), for the side-by-side report.
PAPER_TABLE_II = {
    "Tc": {"no_sc": (25.9, 2.5), "sc": (25.9, 2.6), "STW": (26.3, 1.5), "STN": (34.3, 3.7), "ZZW": (19.6, 2.7), "ZZN": (23.3, 2.8)},
    "Ct": {"no_sc": (0.7, 0.1), "sc": (0.3, 0.1), "STW": (0.2, 0.1), "STN": (1.1, 0.1), "ZZW": (0.2, 0.1), "ZZN": (0.6, 0.1)},
    "Cm": {"no_sc": (0.6, 0.1), "sc": (0.2, 0.1), "STW": (0.1, 0.0), "STN": (0.6, 0.1), "ZZW": (0.2, 0.1), "ZZN": (0.6, 0.2)},
    "Ci": {"no_sc": (2.5, 0.4), "sc": (0.9, 0.2), "STW": (0.6, 0.2), "STN": (3.0, 0.4), "ZZW": (0.8, 0.2), "ZZN": (2.5, 0.5)},
}
COURSE_CODES = tuple(world_course.STUDY_COURSES)  # STW, STN, ZZW, ZZN
N_TRIALS = 3
MODES = {"no_sc": sim.MODE_NO_SC, "sc": sim.MODE_SC}


def study_population(seed: int, n_per_group: int, calib=None):
    """10 riders per group (seeded), abu first; returns (ids, groups, profiles). ``calib``:
    the population constants (default: the active calibration)."""
    key = jax.random.key(seed)
    parts = [rider_profile.sample_population(jax.random.fold_in(key, g), name, n_per_group, calib)
             for g, name in enumerate(rider_profile.GROUPS)]
    profiles = jax.tree_util.tree_map(lambda *xs: jnp.concatenate(xs), *parts)
    groups = [name for name in rider_profile.GROUPS for _ in range(n_per_group)]
    ids = [f"{g}{i:02d}" for g in rider_profile.GROUPS for i in range(n_per_group)]
    return ids, groups, profiles


def study_specs():
    return [world_course.load_course(world_course.STUDY_COURSES[c]) for c in COURSE_CODES]


def run_protocol(values, populations, backend="reduced", progress=True, desc="study", n_trials=N_TRIALS,
                 weave=False):
    """The protocol for several populations in one batch.

    ``populations``: a list of (seed, profiles) with the same number of riders each; the
    noise of population p's trials is that of ``pure-jax study --seed p`` (its trial keys
    from ``key(seed)``), so one population's results are those of the one-seed study.
    Returns (per-trial results, table over all riders, riders per population)."""
    n = int(jax.tree_util.tree_leaves(populations[0][1])[0].shape[0])
    profiles = jax.tree_util.tree_map(lambda *xs: jnp.concatenate(xs), *[p for _, p in populations])
    one = trials.trial_table(n, len(COURSE_CODES), n_trials, tuple(MODES.values()))
    keys = jnp.concatenate([trials.trial_keys(seed, one) for seed, _ in populations])
    table = trials.TrialTable(*(np.concatenate([x + (i * n if f == "rider" else 0) for i in range(len(populations))])
                                for f, x in zip(one._fields, one)))
    res = trials.run_trials(sim.SimConfig(backend=backend), P.controller_params(values), profiles,
                            world_course.stack_courses(study_specs()), table, 0, desc=desc, progress=progress,
                            keys=keys, weave=weave)
    return res, table, n


#: The cells of Table II: (statistic, column); a column is a mode (pooled over courses) or a
#: course (pooled over modes).
CELLS = tuple((k, c) for k in ("Tc", "Ct", "Cm", "Ci") for c in tuple(MODES) + COURSE_CODES)


def population_cells(res, n_riders: int, groups=None, n_trials: int = N_TRIALS) -> dict:
    """Table II per population, from :func:`run_protocol`'s results: for each cell the mean
    over a population's riders of each rider's mean over their trials in the cell (Tc over
    completed trials), shape (populations,); also per course and mode ``("Ci", "STW",
    "sc")`` and, with ``groups`` (per rider of a population, 0 abu, 1 mwcu), per group and
    mode ``("Ci", "abu", "sc")``."""
    shape = (-1, n_riders, len(COURSE_CODES), n_trials, len(MODES))
    x = {k: np.asarray(res[k], np.float64).reshape(shape) for k in ("Tc", "Ct", "Cm", "Ci", "completed")}
    x["Tc"] = np.where(x["completed"] > 0, x["Tc"], np.nan)

    def cell(v, where):   # where: mask over (course, trial, mode) -> per population mean of rider means
        with np.errstate(invalid="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            per_rider = np.nanmean(np.where(where, v, np.nan), axis=(2, 3, 4))
            return np.nanmean(per_rider, axis=1)
    course = np.arange(len(COURSE_CODES))[:, None, None]
    mode = np.arange(len(MODES))[None, None, :]
    out = {}
    for k in ("Tc", "Ct", "Cm", "Ci"):
        for m, label in enumerate(MODES):
            out[(k, label)] = cell(x[k], np.broadcast_to(mode == m, shape[2:]))
            for c, code in enumerate(COURSE_CODES):
                out[(k, code, label)] = cell(x[k], np.broadcast_to((course == c) & (mode == m), shape[2:]))
        for c, code in enumerate(COURSE_CODES):
            out[(k, code)] = cell(x[k], np.broadcast_to(course == c, shape[2:]))
    for m, label in enumerate(MODES):
        out[("completed", label)] = cell(x["completed"], np.broadcast_to(mode == m, shape[2:]))
    if "weave" in res:   # per population: how far its riders' mean shared-control weave exceeds the threshold
        from optimise.weave import WEAVE_AMPLITUDE
        w = np.asarray(res["weave"], np.float64).reshape(shape)
        per_rider = np.nanmean(w[..., 1], axis=(2, 3))
        out[("weave", "sc")] = np.nanmean(per_rider, axis=1)
        out[("weavers", "sc")] = np.sum(per_rider >= WEAVE_AMPLITUDE, axis=1).astype(np.float64)
        out[("weave_excess", "sc")] = np.sum(np.maximum(per_rider - WEAVE_AMPLITUDE, 0.0), axis=1)
    if groups is not None:
        g = np.asarray(groups)
        for k in ("Tc", "Ci"):
            for gi, name in enumerate(rider_profile.GROUPS):
                for m, label in enumerate(MODES):
                    sub = {kk: v[:, g == gi] for kk, v in x.items()}
                    out[(k, name, label)] = cell(sub[k], np.broadcast_to(mode == m, shape[2:]))
    return out


def population_findings(cells: dict) -> dict[str, np.ndarray]:
    """The four findings (as :func:`findings`) per population, from :func:`population_cells`."""
    halved = np.all([cells[("Ci", c, "sc")] <= 0.5 * cells[("Ci", c, "no_sc")] for c in COURSE_CODES], axis=0)
    tc = np.abs(cells[("Tc", "sc")] - cells[("Tc", "no_sc")]) / cells[("Tc", "no_sc")]
    narrow = (cells[("Ci", "STN")] > cells[("Ci", "STW")]) & (cells[("Ci", "ZZN")] > cells[("Ci", "ZZW")])
    no_sc = cells[("Ci", "no_sc")]
    return {"sc_halves_ci_every_course": halved, "tc_change_within_10pct": tc <= 0.10,
            "narrow_scores_higher_ci": narrow, "no_sc_ci_in_study_range": (no_sc >= 0.5) & (no_sc <= 4.0)}


def run_study(values, seed=0, n_per_group=10, backend="reduced", progress=True):
    """Runs the protocol; returns (study dict, per-trial results, table, ids, groups, specs, profiles)."""
    ids, groups, profiles = study_population(seed, n_per_group)
    specs = study_specs()
    res, table, _ = run_protocol(values, [(seed, profiles)], backend, progress)
    group_of = np.array([rider_profile.GROUPS.index(g) for g in groups])[table.rider]

    def by(m):
        """The paper's mean (SE) over riders, and every mean's 95 % interval (cluster
        bootstrap over riders) under "intervals"."""
        return dict(trials.summarise_by_rider(res, table.rider, m),
                    intervals=compare.figures(res, table.rider, m, seed))
    study = {
        "overall": {label: by(table.mode == mode) for label, mode in MODES.items()},
        "courses": {code: {label: by((table.course == i) & (table.mode == mode)) for label, mode in MODES.items()}
                    for i, code in enumerate(COURSE_CODES)},
        "groups": {g: {label: by((group_of == gi) & (table.mode == mode)) for label, mode in MODES.items()}
                   for gi, g in enumerate(rider_profile.GROUPS)},
        # The paper's course columns pool both modes.
        "courses_pooled": {code: by(table.course == i) for i, code in enumerate(COURSE_CODES)},
    }
    return study, res, table, ids, groups, specs, profiles


def findings(study) -> dict[str, bool]:
    """The study's four findings, checked on the simulated study (targets.md)."""
    c = study["courses"]
    o = study["overall"]
    halved = all(c[k]["sc"]["Ci"] <= 0.5 * c[k]["no_sc"]["Ci"] for k in COURSE_CODES)
    tc_change = abs(o["sc"]["Tc"] - o["no_sc"]["Tc"]) / o["no_sc"]["Tc"]
    pooled = study["courses_pooled"]
    narrow_harder = pooled["STN"]["Ci"] > pooled["STW"]["Ci"] and pooled["ZZN"]["Ci"] > pooled["ZZW"]["Ci"]
    in_range = 0.5 <= o["no_sc"]["Ci"] <= 4.0
    return {"sc_halves_ci_every_course": bool(halved), "tc_change_within_10pct": bool(tc_change <= 0.10),
            "narrow_scores_higher_ci": bool(narrow_harder), "no_sc_ci_in_study_range": bool(in_range),
            "tc_change": float(tc_change)}


def format_table(study) -> str:
    """Table II layout: simulated mean (SE) beside the paper's."""
    cols = ["no_sc", "sc"] + list(COURSE_CODES)
    head = ["", "no S-C", "S-C"] + list(COURSE_CODES)
    def cell(key, col):
        m = study["overall"][col] if col in MODES else study["courses_pooled"][col]
        return f"{m[key]:.1f} ({m[key + '_se']:.1f})"
    lines = ["simulated | paper", " | ".join(f"{h:>17s}" for h in head)]
    for key in ("Tc", "Ct", "Cm", "Ci"):
        sim_cells = [cell(key, c) for c in cols]
        paper = [f"{PAPER_TABLE_II[key][c][0]:g} ({PAPER_TABLE_II[key][c][1]:g})" for c in cols]
        lines.append(" | ".join([f"{key + ' sim':>17s}"] + [f"{s:>17s}" for s in sim_cells]))
        lines.append(" | ".join([f"{key + ' paper':>17s}"] + [f"{s:>17s}" for s in paper]))
    lines.append("")
    lines.append("per course and mode (simulated, mean per trial [95 % interval over riders]): "
                 "Ci no S-C -> S-C, Tc no S-C -> S-C")
    iv = lambda m, k, fmt: (f"{m['intervals'][k]['mean']:{fmt}} [{_end(m['intervals'][k]['low'], fmt)}, "
                            f"{_end(m['intervals'][k]['high'], fmt)}]") if m["intervals"][k]["mean"] is not None else "n/a"
    for code in COURSE_CODES:
        c = study["courses"][code]
        lines.append(f"  {code}: Ci {iv(c['no_sc'], 'Ci', '.2f')} -> {iv(c['sc'], 'Ci', '.2f')}   Tc "
                     f"{iv(c['no_sc'], 'Tc', '.1f')} -> {iv(c['sc'], 'Tc', '.1f')} s   completed "
                     f"{c['no_sc']['completed']:.2f} -> {c['sc']['completed']:.2f}")
    return "\n".join(lines)


def _end(x, fmt: str) -> str:
    return "n/a" if x is None else f"{x:{fmt}}"


def trials_csv(res, table, ids, groups) -> str:
    buf = io.StringIO()
    w = csv.writer(buf)
    keys = ["Ci", "Ct", "Cm", "failures", "completed", "Tc", "fell", "diverged"] + list(trials.EXTRA_KEYS)
    w.writerow(["rider", "group", "course", "mode", "trial"] + keys)
    for i in range(len(table.rider)):
        mode = "sc" if table.mode[i] == sim.MODE_SC else "no_sc"
        w.writerow([ids[table.rider[i]], groups[table.rider[i]], COURSE_CODES[table.course[i]], mode,
                    int(table.trial[i]) + 1] + [f"{float(res[k][i]):.6g}" for k in keys])
    return buf.getvalue()


def fig_tc_ci(study, path):
    """Completion time and Collision Index by course and mode (the paper's Fig. 4)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from pure_jax.fileio import atomic_path

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    x = np.arange(len(COURSE_CODES))
    for ax, key, unit in ((axes[0], "Tc", "completion time Tc (s)"), (axes[1], "Ci", "Collision Index Ci")):
        for j, (label, name) in enumerate((("no_sc", "no shared control"), ("sc", "shared control"))):
            means = [study["courses"][c][label][key] for c in COURSE_CODES]
            ses = [study["courses"][c][label][key + "_se"] for c in COURSE_CODES]
            ax.bar(x + (j - 0.5) * 0.38, means, 0.38, yerr=ses, capsize=3, label=name)
        ax.set_xticks(x, COURSE_CODES)
        ax.set_ylabel(unit)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend()
    fig.suptitle("Simulated study: mean (SE) over riders")
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=120, format="png")
    plt.close(fig)


def fig_trajectories(values, profiles, groups, specs, seed, backend, path):
    """One rider of limited trunk control on both narrow courses, with and without shared
    control, coloured by forward speed (the paper's Fig. 5)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from pure_jax.fileio import atomic_path

    rom = np.asarray(profiles.rom_sagittal_deg) + np.asarray(profiles.rom_frontal_deg)
    mw = [i for i, g in enumerate(groups) if g == "mwcu"] or list(range(len(groups)))
    rider = min(mw, key=lambda i: rom[i])
    narrow = [COURSE_CODES.index("STN"), COURSE_CODES.index("ZZN")]
    cfg = sim.SimConfig(backend=backend)
    table = trials.TrialTable(np.full(4, rider), np.repeat(narrow, 2), np.zeros(4, int),
                              np.tile([sim.MODE_NO_SC, sim.MODE_SC], 2))
    keys = trials.trial_keys(seed, table)
    courses = world_course.stack_courses(specs)
    _, traj = sim.batched_rollout(cfg, P.controller_params(values), jnp.asarray(table.mode, jnp.int32),
                                  trials.take(profiles, table.rider), trials.take(courses, table.course), keys,
                                  record=True)
    pos, vel, done = (np.asarray(a) for a in jax.device_get((traj.pos, traj.vel, traj.done)))
    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    norm = plt.Normalize(0.0, 1.2)
    for k, ax in enumerate(axes.T.ravel()):
        spec = specs[table.course[k]]
        _draw_boxes(ax, spec)
        n_valid = int(np.argmax(done[k])) + 1 if done[k].any() else len(done[k])
        p = pos[k, :n_valid]
        speed = np.linalg.norm(vel[k, :n_valid], axis=-1)
        seg = np.stack([p[:-1], p[1:]], axis=1)
        lc = LineCollection(seg, cmap="viridis", norm=norm, linewidth=2.5)
        lc.set_array(speed[:-1])
        ax.add_collection(lc)
        ax.set_aspect("equal")
        ax.autoscale()
        mode = "shared control" if table.mode[k] == sim.MODE_SC else "no shared control"
        ax.set_title(f"{COURSE_CODES[table.course[k]]}, {mode}")
    fig.colorbar(lc, ax=axes, label="speed (m/s)", shrink=0.8)
    fig.suptitle(f"Rider {rider} (mWCU, least trunk range of motion)")
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


def _draw_boxes(ax, spec):
    from matplotlib.patches import Rectangle
    import matplotlib.transforms as mtransforms
    for cx, cy, sx, sy, yaw in np.asarray(spec.boxes):
        r = Rectangle((cx - sx / 2, cy - sy / 2), sx, sy, facecolor="#c8a26b", edgecolor="#6b4f2a", lw=0.5)
        r.set_transform(mtransforms.Affine2D().rotate_around(cx, cy, yaw) + ax.transData)
        ax.add_patch(r)
    route = np.asarray(spec.route)
    ax.plot(route[:, 0], route[:, 1], "k:", lw=0.8)


def parse_seeds(text: str) -> list[int]:
    """``"0-19"`` or ``"0,3,5-7"`` -> the seeds (InputError on anything else)."""
    from pure_jax.errors import InputError
    out: list[int] = []
    try:
        for part in text.split(","):
            lo, _, hi = part.strip().partition("-")
            a, b = int(lo), int(hi) if hi else int(lo)
            if b < a or a < 0:
                raise ValueError
            out.extend(range(a, b + 1))
    except ValueError:
        raise InputError("--seeds", "", f"expected seeds like 0-19 or 0,3,5-7, got {text!r}") from None
    if len(set(out)) != len(out):
        raise InputError("--seeds", "", f"a seed is given twice in {text!r}")
    return out


def seeds_summary(cells: dict, seeds) -> dict:
    """The multi-population report: per finding, in how many populations it holds; per cell
    of Table II the mean over populations with its spread (SD and 2.5-97.5 % range over
    populations) beside the paper's; the halving pooled over populations; which per-mode Tc
    and Ci cells lie within two of the paper's SEs."""
    fnd = population_findings(cells)
    table = {}
    for k, c in CELLS:
        v = cells[(k, c)]
        paper, se = PAPER_TABLE_II[k][c]
        table[f"{k} {c}"] = {"mean": float(np.nanmean(v)), "sd": float(np.nanstd(v, ddof=1)) if len(v) > 1 else None,
                             "low": float(np.nanpercentile(v, 2.5)), "high": float(np.nanpercentile(v, 97.5)),
                             "paper": paper, "paper_se": se,
                             "within_2se": bool(abs(np.nanmean(v) - paper) <= 2 * se)}
    ratio = {c: float(np.nanmean(cells[("Ci", c, "sc")]) / np.nanmean(cells[("Ci", c, "no_sc")])) for c in COURSE_CODES}
    per_mode = [f"{k} {m}" for k in ("Tc", "Ci") for m in MODES]
    return {"populations": len(seeds), "seeds": list(seeds),
            "findings_hold": {k: int(np.sum(v)) for k, v in fnd.items()},
            "findings_per_population": {k: [bool(x) for x in v] for k, v in fnd.items()},
            "table": table,
            "pooled_sc_over_no_sc_ci": ratio, "pooled_halving_margin_met": bool(max(ratio.values()) <= 0.45),
            "per_mode_tc_ci_within_2se": {c: table[c]["within_2se"] for c in per_mode}}


def format_seeds(summary: dict) -> str:
    n = summary["populations"]
    lines = [f"Table II over {n} populations of 20 riders (480 trials each): mean over populations "
             "[2.5-97.5 % of populations] | paper mean (SE)"]
    for k, c in CELLS:
        t = summary["table"][f"{k} {c}"]
        mark = "" if t["within_2se"] else "  (outside 2 SE)"
        lines.append(f"  {k:2s} {c:5s}  {t['mean']:6.2f} [{t['low']:6.2f}, {t['high']:6.2f}]  |  "
                     f"{t['paper']:g} ({t['paper_se']:g}){mark}")
    lines.append("findings, populations where each holds: " + ", ".join(
        f"{k} {v}/{n}" for k, v in summary["findings_hold"].items()))
    lines.append("shared control's Ci over no shared control's, pooled over populations: " + ", ".join(
        f"{c} {r:.2f}" for c, r in summary["pooled_sc_over_no_sc_ci"].items()))
    return "\n".join(lines)


def fig_cells(summary: dict, path, title: str):
    """Every Table II cell: simulated (mean and 2.5-97.5 % over populations) against the
    paper's (mean +- 2 SE)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from pure_jax.fileio import atomic_path

    fig, axes = plt.subplots(1, 4, figsize=(15, 3.8))
    cols = tuple(MODES) + COURSE_CODES
    for ax, k in zip(axes, ("Tc", "Ct", "Cm", "Ci")):
        x = np.arange(len(cols))
        t = [summary["table"][f"{k} {c}"] for c in cols]
        ax.errorbar(x - 0.12, [r["paper"] for r in t], yerr=[2 * r["paper_se"] for r in t], fmt="s", color="k",
                    capsize=3, label="paper (+- 2 SE)")
        ax.errorbar(x + 0.12, [r["mean"] for r in t],
                    yerr=[[r["mean"] - r["low"] for r in t], [r["high"] - r["mean"] for r in t]],
                    fmt="o", color="C0", capsize=3, label="simulated (2.5-97.5 % of populations)")
        ax.set_xticks(x, ["no S-C", "S-C"] + list(COURSE_CODES), rotation=30)
        ax.set_title(k)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


def seeds_main(args, values) -> int:
    from pure_jax.fileio import write_json
    from pure_jax.rider import calibration

    seeds = parse_seeds(args.seeds)
    n = args.riders * 2
    print(f"study: {len(seeds)} populations of {n} riders, {len(seeds) * n * 24} trials on the {args.backend} "
          "backend", file=sys.stderr)
    pops = [(s, study_population(s, args.riders)[2]) for s in seeds]
    groups = [rider_profile.GROUPS.index(g) for g in study_population(seeds[0], args.riders)[1]]
    res, _, n_riders = run_protocol(values, pops, args.backend, desc="study --seeds")
    summary = seeds_summary(population_cells(res, n_riders, groups), seeds)
    summary.update(params=values, backend=args.backend, calibration=calibration.describe())
    os.makedirs(args.out, exist_ok=True)
    write_json(os.path.join(args.out, "seeds.json"), summary)
    fig_cells(summary, os.path.join(args.out, "seeds_cells.png"),
              f"Simulated study over {len(seeds)} populations against the paper's Table II")
    print(format_seeds(summary))
    print(f"wrote {args.out}/seeds.json, seeds_cells.png")
    return 0


def main(args) -> int:
    from pure_jax.fileio import write_json, write_text

    from pure_jax.rider import calibration

    values = P.load_params(args.params) if args.params else P.defaults()
    if getattr(args, "seeds", None):
        return seeds_main(args, values)
    n = args.riders * 2 * len(COURSE_CODES) * N_TRIALS * 2
    print(f"study: {args.riders} riders per group, {n} trials on the {args.backend} backend", file=sys.stderr)
    study, res, table, ids, groups, specs, profiles = run_study(values, args.seed, args.riders, args.backend)
    study["findings"] = findings(study)
    study["params"] = values
    study["seed"] = args.seed
    study["backend"] = args.backend
    study["calibration"] = calibration.describe()
    os.makedirs(args.out, exist_ok=True)
    write_json(os.path.join(args.out, "study.json"), study)
    write_text(os.path.join(args.out, "trials.csv"), trials_csv(res, table, ids, groups))
    fig_tc_ci(study, os.path.join(args.out, "fig4_tc_ci.png"))
    fig_trajectories(values, profiles, groups, specs, args.seed, args.backend,
                     os.path.join(args.out, "fig5_trajectories.png"))
    print(format_table(study))
    print("findings:", ", ".join(f"{k}={v}" for k, v in study["findings"].items()))
    print(f"wrote {args.out}/study.json, trials.csv, fig4_tc_ci.png, fig5_trajectories.png")
    return 0
