"""Where the closed loop's time goes, by ablation: the loop's wall time with one part taken out.

``python -m pure_jax.bench.ablate [--batch 1024] [--seconds 1] [--rounds 8] [--devices 2] [--parts physics,scan,...]``

Each part is replaced, while the program is traced, by something that costs next to nothing
(:data:`PARTS` says what each returns instead); the full loop and every ablated one are
compiled in one process and timed in turns (``pure_jax.bench.run._time_in_turns``), the batch split over
``--devices`` CPU devices as ``pure-jax bench`` runs it. A part's share is what its removal
saves: 1 - its program's best time over the full loop's, and the median of the same ratio
round by round. The ablated loops compute other things (the robot no longer moves, the scan
sees nothing), so their downstream work may change too: a share bounds what a faster form of
that part alone could save. A part whose program gives the full loop's results bit for bit is
flagged: its patch did not reach the traced loop (it found nothing to replace).

Why not the profiler (``python -m pure_jax.bench.profile``): its kernel times are the devices' kernel
time, and on 2 cores the devices' kernels overlap and one device's independent kernels run at
once, so a kernel's share need not be what its removal saves (the far strip sums'
kernels and the soft penalty's looked like 10 % and 4 % of the time; removing the penalty saved
nothing). Why not one core (``taskset``): with XLA's parallel task assigner on, one device held
to one core hardly moved with a part removed (the whole scan: 0 % on one core, 18 % on 2
devices; docs/throughput_log.md).
"""
from __future__ import annotations

import argparse
import os
import sys
from typing import Callable, NamedTuple


class Part(NamedTuple):
    """One ablation: what it takes out, and the patch (``apply(patch)``; ``patch(module, name,
    value)`` sets an attribute until the program is traced)."""
    what: str
    apply: Callable


def _physics(patch):
    from pure_jax.dynamics import reduced
    import jax
    # a derivative that is a small multiple of the state: the integrator's adds stay, the
    # equations of motion (both planes, twice a tick) go, in each of the derivative's forms
    fake = lambda pps, iz, y, *a: jax.tree_util.tree_map(lambda v: 1e-3 * v, y)
    patch(reduced, "FORMS", {form: fake for form in reduced.FORMS})


def _strip_sums(patch):
    from pure_jax.papf import controller
    patch(controller, "_strip_sums", lambda params, feat, thr, ux, uy, M, relax: (0.0 * ux, 0.0 * ux, 0.0 * uy, 0.0 * uy))


def _scan(patch):
    import jax.numpy as jnp
    from pure_jax.world import scan
    patch(scan, "scan_ordered", lambda c, h, cy, sy, m, pose, angles, more:
          (jnp.full(angles.shape, 5.0) + 0.0 * pose[0], jnp.int32(8)))


def _prepare(patch):
    import jax
    import jax.numpy as jnp
    from pure_jax import papf
    from pure_jax.papf import controller
    real = controller.prepare_scan

    def constant_scan(params, ranges, angles, temperature=None, split=None):
        # the features of an empty 5 m scan: XLA folds them; a zero times the ranges keeps the
        # scan that feeds them alive
        feat = real(params, jnp.full(ranges.shape, 5.0), angles, temperature, split)
        live = lambda x: x + 0.0 * ranges[0] if isinstance(x, jax.Array) and jnp.issubdtype(x.dtype, jnp.floating) else x
        return jax.tree_util.tree_map(live, feat)
    patch(controller, "prepare_scan", constant_scan)
    patch(papf, "prepare_scan", constant_scan)


def _contacts(patch):
    import jax.numpy as jnp
    from pure_jax.world import collisions
    patch(collisions, "box_distance_xy", lambda center, half, c, s, mask, pos:
          (jnp.full(mask.shape, 5.0) + 0.0 * pos[0], jnp.zeros(mask.shape), jnp.zeros(mask.shape)))


def _contact_selection(patch):
    import jax.numpy as jnp
    from pure_jax import sim
    patch(sim, "_contact_boxes", lambda cfg, g, course, pos, speed:
          (jnp.arange(cfg.contact_boxes, dtype=jnp.int32) + (0.0 * pos[0]).astype(jnp.int32), jnp.bool_(True)))


def _cull_order(patch):
    import jax
    import jax.numpy as jnp

    def first_k(x, k):   # the cull's top_k (sim._scan_boxes, its only caller in the loop)
        return x[:k], jnp.arange(k, dtype=jnp.int32) + (0.0 * x[0]).astype(jnp.int32)
    patch(jax.lax, "top_k", first_k)


def _rider_tick(patch):
    from pure_jax.rider import behaviour
    patch(behaviour, "tick", lambda profile, rs, pl, obs, draw, dt:
          (rs, behaviour.RiderAction(torso_torque=0.0 * pl.desired_world, twist_deg=0.0 * obs.yaw)))


def _rider_look(patch):
    import jax.numpy as jnp
    from pure_jax.rider import behaviour
    # (nothing ahead would change nothing where no box lies within 7 m ahead)
    patch(behaviour, "_box_ahead", lambda course, pos, d: jnp.float32(3.0) + 0.0 * pos[0])


def _rider_room(patch):
    import jax.numpy as jnp
    from pure_jax.rider import behaviour
    patch(behaviour, "_room_limits", lambda rs, s, profile: jnp.full(rs.room.shape, 10.0) + 0.0 * s)


def _torso_noise(patch):
    import jax.numpy as jnp
    from pure_jax import threefry
    # (the bench's scans have no noise: the rider's torso noise is the loop's only draw)
    patch(threefry, "normal", lambda key, shape=(), dtype=jnp.float32: jnp.zeros(shape, dtype))


#: The parts, in the order printed.
PARTS = {
    "physics": Part("the reduced model's derivative (reduced.FORMS: both planes, two evaluations a "
                    "tick) -> 1e-3 times the state", _physics),
    "strip_sums": Part("the strip sums (papf.controller._strip_sums, per tick) -> 0; their "
                       "per-scan moments (_split_features) go with them", _strip_sums),
    "scan": Part("the ray casting of the culled boxes (world.scan.scan_ordered, per period) -> 5 m on "
                 "every beam", _scan),
    "prepare_scan": Part("the scan's features (papf.prepare_scan, per period) -> those of a constant 5 m "
                         "scan", _prepare),
    "contacts": Part("the contact distances (world.collisions.box_distance_xy, per tick) -> 5 m, no "
                     "contact", _contacts),
    "contact_selection": Part("the choice of the contact boxes (sim._contact_boxes, per period) -> the "
                              "first ones", _contact_selection),
    "cull_order": Part("the scan cull's ranking (jax.lax.top_k in sim._scan_boxes, per period) -> the first "
                       "boxes", _cull_order),
    "rider_tick": Part("the rider's tick (rider.behaviour.tick: reaction delay, torso torque, twist) -> no "
                       "torque, no twist", _rider_tick),
    "rider_look": Part("the rider's look for the box ahead (behaviour._box_ahead, per period) -> a box "
                       "3 m ahead", _rider_look),
    "rider_room": Part("the rider's speed limits from the room ahead (behaviour._room_limits, per period) -> "
                       "none", _rider_room),
    "torso_noise": Part("the torso noise's draws (threefry.normal, per period) -> zeros", _torso_noise),
}


def ablate(batch: int, seconds: float, rounds: int, parts: list[str]) -> list[dict]:
    import jax
    import numpy as np
    from pure_jax.bench.run import _inputs, _paired_ratio_median, _time_in_turns
    from pure_jax import params as P
    from pure_jax import shard, sim

    cfg = sim.SimConfig(backend="reduced", max_seconds=seconds, early_exit=False, n_beams=360)
    params = P.controller_params()
    inputs = _inputs(batch)
    programs = {}
    for name in ["full"] + parts:
        saved = []

        def patch(module, attr, value, saved=saved):
            saved.append((module, attr, getattr(module, attr)))
            setattr(module, attr, value)
        if name != "full":
            PARTS[name].apply(patch)
        # the backends (and the step functions they close over) are built once and cached
        sim.get_backend.cache_clear()
        try:
            one = jax.jit(lambda p, *a: sim._vmapped(cfg, False, p, *a, 0.0),
                          compiler_options=sim.loop_compiler_options())
            run = lambda *a, one=one: shard.over_devices(one, (params,), a)
            jax.block_until_ready(run(*inputs))     # traced (and compiled) while patched
        finally:
            for module, attr, value in reversed(saved):
                setattr(module, attr, value)
            sim.get_backend.cache_clear()
        programs[name] = (run, inputs)
    timed = _time_in_turns(programs, rounds)
    full = timed["full"]
    fields = full.output[0]._fields
    cat = lambda outs, k: np.concatenate([np.asarray(getattr(o, k)) for o in outs])
    rows = []
    for name in ["full"] + parts:
        t = timed[name]
        same = name != "full" and all(np.array_equal(cat(full.output, k), cat(t.output, k), equal_nan=True)
                                      for k in fields)
        rows.append({"part": name, "best_s": t.best, "rider_seconds_per_s": batch * seconds / t.best,
                     "saves": 1.0 - t.best / full.best,
                     "saves_paired_median": 1.0 - _paired_ratio_median(t, full), "not_applied": same})
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pure_jax.bench.ablate", description=__doc__.split("\n\n")[0])
    ap.add_argument("--batch", type=int, default=1024)
    ap.add_argument("--seconds", type=float, default=1.0)
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--devices", type=int, default=2, help="JAX CPU devices (set before JAX starts)")
    ap.add_argument("--parts", type=str, default=",".join(PARTS), help=f"comma-separated, of: {', '.join(PARTS)}")
    a = ap.parse_args(argv)
    parts = [p for p in a.parts.split(",") if p]
    unknown = [p for p in parts if p not in PARTS]
    if unknown:
        ap.error(f"--parts: unknown part(s) {', '.join(unknown)} (known: {', '.join(PARTS)})")
    if "jax" in sys.modules:
        raise SystemExit("pure_jax.bench.ablate must set the device count before JAX is imported")
    os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "")
                               + f" --xla_force_host_platform_device_count={a.devices}").strip()
    rows = ablate(a.batch, a.seconds, a.rounds, parts)
    import jax
    print(f"batch {a.batch}, {a.seconds:g} s simulated, {jax.local_device_count()} device(s), "
          f"in turns, best of {a.rounds}")
    for r in rows:
        flag = "   (not applied: the full loop's results)" if r["not_applied"] else ""
        print(f"  {r['part']:<18} {1e3 * r['best_s']:8.1f} ms {r['rider_seconds_per_s']:8.0f} rider-s/s   "
              f"saves {100 * r['saves']:5.1f} % (round by round {100 * r['saves_paired_median']:5.1f} %){flag}")
    for name in parts:
        print(f"  {name}: {PARTS[name].what}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
