"""Which traits make one rider collide under shared control: swap one trait at a time for a donor's.

``python -m pure_jax.bench.trait_swap --rider 6 --donor 1 --course ZZW``: the study's rider (seed 0)
with each trait of their profile in turn replaced by the donor rider's, 6 trials each in
shared control at the node's defaults; prints the mean Ci and Tc per swap (docs/calibration.md:
study rider abu06's weave). A diagnostic of the calibration, not a benchmark.
"""
from __future__ import annotations

import argparse

import jax
import jax.numpy as jnp
import numpy as np


def main() -> None:
    from optimise import study
    from pure_jax import params as P, sim
    from pure_jax.world import course as wc
    ap = argparse.ArgumentParser()
    ap.add_argument("--rider", type=int, default=6)
    ap.add_argument("--donor", type=int, default=1)
    ap.add_argument("--course", default="ZZW", choices=list(wc.STUDY_COURSES))
    ap.add_argument("--trials", type=int, default=6)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    _, _, pr = study.study_population(a.seed, 10)
    fields = [f for f in pr._fields if f != "group"]
    one = lambda i: jax.tree_util.tree_map(lambda x: x[i], pr)
    base, donor = one(a.rider), one(a.donor)
    variants = [("as sampled", base)] + [(f, base._replace(**{f: getattr(donor, f)})) for f in fields]
    variants.append(("donor", donor))
    k = a.trials
    prof = jax.tree_util.tree_map(lambda *x: jnp.repeat(jnp.stack(x), k, axis=0), *[v for _, v in variants])
    n = len(variants) * k
    course = wc.stack_courses([wc.load_course(wc.STUDY_COURSES[a.course])])
    course = jax.tree_util.tree_map(lambda x: jnp.repeat(x, n, axis=0), course)
    keys = jax.random.split(jax.random.key(a.seed + 11), n)
    res = sim.batched_rollout(sim.SimConfig(), P.controller_params(P.defaults()), jnp.full(n, sim.MODE_SC, jnp.int32),
                              prof, course, keys)
    ci = np.asarray(res.Ci).reshape(-1, k).mean(1)
    tc = np.nanmean(np.asarray(res.Tc).reshape(-1, k), 1)
    print(f"rider {a.rider}, traits swapped one at a time for rider {a.donor}'s, {a.course}, shared control, {k} trials")
    for (name, _), c, t in zip(variants, ci, tc):
        print(f"  {name:22s} Ci {c:6.2f}  Tc {t:5.1f} s")


if __name__ == "__main__":
    main()
