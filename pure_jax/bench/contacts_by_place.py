"""Where the collisions are: per course and mode, first-contact classes of the boxes by place.

``python -m pure_jax.bench.contacts_by_place [--courses STN ZZN] [--seed 0]``: the study's 20 riders
(seed 0) x 3 trials per course and mode at the node's defaults; every box is a corner box
(within 0.9 m of an inner route vertex: inside or outside the turn) or a straight one, and
the means per trial of touches (t), moves (m) and failures (f) are printed per place
(docs/calibration.md). A diagnostic of the calibration, not a benchmark.
"""
from __future__ import annotations

import argparse

import jax
import jax.numpy as jnp
import numpy as np

CORNER_REACH = 0.9  # m from a route vertex within which a box counts as a corner box


def box_places(route: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """'corner-in', 'corner-out' or 'straight' per box centre (route: the polyline's points)."""
    out = []
    for c in centres:
        dv = np.linalg.norm(route[1:-1] - c, axis=1)
        i = int(np.argmin(dv)) + 1
        d0, d1 = route[i] - route[i - 1], route[i + 1] - route[i]
        inside = (d1 / np.linalg.norm(d1) - d0 / np.linalg.norm(d0)) @ (c - route[i]) > 0
        out.append(("corner-in" if inside else "corner-out") if dv[i - 1] < CORNER_REACH else "straight")
    return np.array(out)


def main() -> None:
    from optimise import study
    from pure_jax import params as P, sim
    from pure_jax.world import course as wc
    ap = argparse.ArgumentParser()
    ap.add_argument("--courses", nargs="+", default=["STN", "ZZN"], choices=list(wc.STUDY_COURSES))
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    _, _, profiles = study.study_population(a.seed, 10)
    n_riders, k = profiles.weight_kg.shape[0], 3
    cfg, params = sim.SimConfig(), P.controller_params(P.defaults())

    def final_classes(mode, prof, course, key):
        return sim.final_state(cfg, params, mode, prof, course, key).coll.klass
    run = jax.jit(jax.vmap(final_classes, in_axes=(0, 0, None, 0)))
    rider = np.repeat(np.arange(n_riders), k)
    prof = jax.tree_util.tree_map(lambda x: x[rider], profiles)
    keys = jax.random.split(jax.random.key(a.seed + 5), len(rider))
    for code in a.courses:
        course = jax.tree_util.tree_map(lambda x: x[0], wc.stack_courses([wc.load_course(wc.STUDY_COURSES[code])]))
        places = box_places(np.asarray(course.route)[: int(course.route_len)], np.asarray(course.box_center))
        for label, mode in (("no SC", sim.MODE_NO_SC), ("SC", sim.MODE_SC)):
            kl = np.asarray(run(jnp.full(len(rider), mode, jnp.int32), prof, course, keys))
            parts = []
            for place in ("corner-out", "corner-in", "straight"):
                sel = kl[:, places == place]
                t, m, f = ((sel == c).sum() / len(rider) for c in (1, 2, 3))
                parts.append(f"{place} t {t:.2f} m {m:.2f} f {f:.2f}")
            ci = ((kl == 1).sum() + 3 * (kl == 2).sum() + 9 * (kl == 3).sum()) / len(rider)
            print(f"{code} {label:5s} Ci {ci:5.2f} | " + " | ".join(parts))


if __name__ == "__main__":
    main()
