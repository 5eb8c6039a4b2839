"""Sharded versus one-device throughput at the same total batch (run with 2+ CPU devices).

Prints one JSON line: rider-seconds per second on one device, on all local devices, and on one
device with the whole process held to one core; their ratios; and whether the sharded and
one-device runs gave identical results.

Why the third figure: one XLA CPU device is not one core. It splits its larger kernels over
every core of the machine (XLA's parallel task assignment), so the sharded run's speedup over
it is the gain of several devices over a device that already uses the cores in part. The
one-core run says how much of the machine one device already takes (``one_device_over_one_core``)
and how the devices scale from one core (``sharded_over_one_core``; the ideal is the device
count).
"""
from __future__ import annotations

import argparse
import contextlib
import json
import os

import jax
import numpy as np


@contextlib.contextmanager
def one_core(cpu: int = 0):
    """Every thread of this process (XLA's worker threads too) held to CPU ``cpu`` while inside,
    then given back its own CPUs. Threads that start inside inherit the creating thread's CPUs."""
    tids = [int(t) for t in os.listdir("/proc/self/task")]
    before = {}
    for t in tids:
        try:
            before[t] = os.sched_getaffinity(t)
            os.sched_setaffinity(t, {cpu})
        except OSError:   # a thread that ended meanwhile
            pass
    try:
        yield
    finally:
        for t, cpus in before.items():
            try:
                os.sched_setaffinity(t, cpus)
            except OSError:
                pass


def can_pin() -> bool:
    """Whether :func:`one_core` can work here (Linux, more than one CPU allowed)."""
    return hasattr(os, "sched_setaffinity") and os.path.isdir("/proc/self/task") and len(os.sched_getaffinity(0)) > 1


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--batch", type=int, default=1024)
    ap.add_argument("--seconds", type=float, default=1.0)
    ap.add_argument("--repeats", type=int, default=3, help="timed runs of each, in turns (best taken)")
    a = ap.parse_args()
    from pure_jax.bench.run import _inputs, _paired_ratio_median, _time_in_turns
    from pure_jax import params as P, sim
    cfg = sim.SimConfig(max_seconds=a.seconds, early_exit=False)
    params = P.controller_params()
    inputs = _inputs(a.batch)
    # One device: the program batched_rollout gives each device, on the whole batch there.
    one_fn = lambda p, *x: sim._batched_static(cfg, p, *x, 0.0, False)
    one = jax.device_put((params,) + tuple(inputs), jax.local_devices()[0])
    fn = lambda *x: sim.batched_rollout(cfg, params, *x)   # each device its share (shard.over_devices)
    many = inputs
    programs = {"one": (one_fn, one), "many": (fn, many)}
    if can_pin():
        def one_on_one_core(*x):
            with one_core(min(os.sched_getaffinity(0))):
                return jax.block_until_ready(one_fn(*x))
        programs["one_core"] = (one_on_one_core, one)
    # compile both, then time them in turns, each one's best of --repeats: the machine is
    # shared and noisy, and a slow spell then costs both alike rather than one of them
    timed = _time_in_turns(programs, a.repeats)
    one_t, many_t = timed["one"], timed["many"]
    t1, tn = one_t.best, many_t.best
    same = all(np.array_equal(np.asarray(x), np.asarray(y), equal_nan=True)
               for x, y in zip(jax.tree_util.tree_leaves(one_t.output), jax.tree_util.tree_leaves(many_t.output)))
    rate = lambda t: a.batch * a.seconds / t
    report = {"devices": jax.local_device_count(), "one_device_rider_seconds_per_s": rate(t1),
              "sharded_rider_seconds_per_s": rate(tn), "speedup": t1 / tn,
              "speedup_paired_median": _paired_ratio_median(one_t, many_t),
              "identical_results": bool(same), "repeats": a.repeats, "batch": a.batch}
    if "one_core" in timed:
        tc = timed["one_core"].best
        report.update(one_core_rider_seconds_per_s=rate(tc), one_device_over_one_core=tc / t1,
                      sharded_over_one_core=tc / tn)
    print(json.dumps(report))


if __name__ == "__main__":
    main()
