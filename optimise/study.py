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


def study_population(seed: int, n_per_group: int):
    """10 riders per group (seeded), abu first; returns (ids, groups, profiles)."""
    key = jax.random.key(seed)
    parts = [rider_profile.sample_population(jax.random.fold_in(key, g), name, n_per_group)
             for g, name in enumerate(rider_profile.GROUPS)]
    profiles = jax.tree_util.tree_map(lambda *xs: jnp.concatenate(xs), *parts)
    groups = [name for name in rider_profile.GROUPS for _ in range(n_per_group)]
    ids = [f"{g}{i:02d}" for g in rider_profile.GROUPS for i in range(n_per_group)]
    return ids, groups, profiles


def run_study(values, seed=0, n_per_group=10, backend="reduced", progress=True):
    """Runs the protocol; returns (study dict, per-trial results, table, ids, groups, specs, profiles)."""
    ids, groups, profiles = study_population(seed, n_per_group)
    specs = [world_course.load_course(world_course.STUDY_COURSES[c]) for c in COURSE_CODES]
    courses = world_course.stack_courses(specs)
    table = trials.trial_table(len(ids), len(specs), N_TRIALS, tuple(MODES.values()))
    cfg = sim.SimConfig(backend=backend)
    res = trials.run_trials(cfg, P.controller_params(values), profiles, courses, table, seed, desc="study",
                            progress=progress)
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


def main(args) -> int:
    from pure_jax.fileio import write_json, write_text

    values = P.load_params(args.params) if args.params else P.defaults()
    n = args.riders * 2 * len(COURSE_CODES) * N_TRIALS * 2
    print(f"study: {args.riders} riders per group, {n} trials on the {args.backend} backend", file=sys.stderr)
    study, res, table, ids, groups, specs, profiles = run_study(values, args.seed, args.riders, args.backend)
    study["findings"] = findings(study)
    study["params"] = values
    study["seed"] = args.seed
    study["backend"] = args.backend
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
