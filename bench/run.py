"""`pure-jax bench`: throughput figures of targets.md, measured in one run.

Every figure is a ratio or a rate measured here, in this process, on this machine:
- closed-loop rider-seconds per wall-clock second, per backend (compile time apart),
- native MuJoCo (``mujoco.rollout``, all cores) stepping the project's own MJCF,
  physics only, as the baseline a user would otherwise reach for,
- the cost of a forward-mode gradient over 5 parameters as a multiple of one
  evaluation of the same objective,
- the arithmetic limit of this loop on this machine: XLA's flop count per
  rider-second over a measured matmul peak,
- sharded (all local devices) versus one device at the same total batch: run in a
  subprocess with 2 CPU devices (``bench/sharding.py``).
"""
from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import time

import jax
import jax.numpy as jnp
import numpy as np


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    devs = ", ".join(sorted({d.device_kind for d in jax.devices()}))
    return f"{cpu}; {os.cpu_count()} cores; JAX {jax.__version__} on {jax.default_backend()} ({devs})"


def _inputs(batch: int, seed: int = 0):
    from optimise import trials
    from pure_jax.rider import profile as rider_profile
    from pure_jax.world import course as world_course
    specs = [world_course.load_course(n) for n in world_course.STUDY_COURSES.values()]
    courses = world_course.stack_courses(specs)
    profiles = rider_profile.sample_population(jax.random.key(seed), "all", 16)
    table = trials.TrialTable(np.arange(batch) % 16, np.arange(batch) % len(specs), np.arange(batch) // 64,
                              np.full(batch, 3))
    return (jnp.asarray(table.mode, jnp.int32), trials.take(profiles, table.rider), trials.take(courses, table.course),
            trials.trial_keys(seed, table))


def _time(fn, *args, repeats: int = 1):
    t0 = time.perf_counter()
    out = jax.block_until_ready(fn(*args))
    first = time.perf_counter() - t0
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        jax.block_until_ready(fn(*args))
        best = min(best, time.perf_counter() - t0)
    return first, best, out


def closed_loop(backend: str, batch: int, seconds: float, n_beams: int = 360) -> dict:
    from pure_jax import params as P, shard, sim
    cfg = sim.SimConfig(backend=backend, max_seconds=seconds, early_exit=False, n_beams=n_beams)
    inputs = shard.shard_batch(_inputs(batch))
    params = P.controller_params()
    fn = jax.jit(lambda *a: sim.batched_rollout(cfg, params, *a))
    first, best, _ = _time(fn, *inputs)
    flops = None
    try:
        cost = fn.lower(*inputs).compile().cost_analysis()
        cost = cost[0] if isinstance(cost, (list, tuple)) else cost
        flops = float(cost.get("flops", 0.0)) or None
    except Exception:  # noqa: BLE001 - cost analysis is best effort
        pass
    return {"rider_seconds_per_s": batch * seconds / best, "batch": batch, "beams": n_beams,
            "scan_hz": cfg.control_hz / cfg.scan_every, "control_hz": cfg.control_hz, "sim_seconds": seconds,
            "wall_s": best, "compile_s": max(first - best, 0.0), "flops_per_rider_second": flops / (batch * seconds) if flops else None}


def native_mujoco(seconds: float = 2.0, batch: int = 64) -> dict:
    import mujoco
    from mujoco import rollout
    from pure_jax.dynamics import MJCF_PATH
    model = mujoco.MjModel.from_xml_path(MJCF_PATH)
    data = [mujoco.MjData(model) for _ in range(os.cpu_count() or 1)]
    nstep = int(round(seconds / model.opt.timestep))
    state0 = np.zeros((batch, mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS)))
    d = mujoco.MjData(model)
    mujoco.mj_getState(model, d, state0[0], mujoco.mjtState.mjSTATE_FULLPHYSICS)
    state0[:] = state0[0]
    ctrl = np.zeros((batch, nstep, model.nu))
    runner = rollout.Rollout(nthread=os.cpu_count())
    runner.rollout(model, data, state0, ctrl, nstep=nstep)  # warm-up
    t0 = time.perf_counter()
    runner.rollout(model, data, state0, ctrl, nstep=nstep)
    wall = time.perf_counter() - t0
    return {"sim_seconds_per_s": batch * seconds / wall, "batch": batch, "nstep": nstep, "timestep": model.opt.timestep,
            "threads": os.cpu_count()}


def gradient_ratio(batch: int = 128, seconds: float = 2.0) -> dict:
    from optimise import objective, tune
    from pure_jax import params as P, sim
    names = P.DEFAULT_TUNED
    cfg = sim.SimConfig(max_seconds=seconds, early_exit=False)
    mode, prof, courses, keys = _inputs(batch)
    z = jnp.asarray(tune.from_values(P.defaults(), names))
    base = tuple(sorted(P.defaults().items()))
    w = objective.Weights()

    def value(zz):
        res = tune._sc_results(cfg, names, base, zz, prof, courses, keys, jnp.float32(0.5))
        ref = objective.Reference(jnp.full(batch, 30.0), jnp.full(batch, 20.0))
        return objective.combine(objective.smooth_terms(res, ref, w, seconds), w, 1.0 - res["diverged"])

    f = jax.jit(value)
    g = jax.jit(jax.jacfwd(value))
    _, t_f, _ = _time(f, z)
    _, t_g, _ = _time(g, z)
    return {"gradient_cost_ratio": t_g / t_f, "eval_s": t_f, "grad_s": t_g, "batch": batch, "params": len(names),
            "mode": "forward (jacfwd)"}


def matmul_peak_flops() -> float:
    n = 1024
    a = jnp.ones((n, n), jnp.float32)
    f = jax.jit(lambda x: x @ x)
    _, best, _ = _time(f, a, repeats=5)
    return 2 * n ** 3 / best


def sharding_subprocess(batch: int, seconds: float) -> dict:
    env = dict(os.environ, XLA_FLAGS="--xla_force_host_platform_device_count=2")
    cmd = [sys.executable, "-m", "bench.sharding", "--batch", str(batch), "--seconds", str(seconds)]
    out = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=1800)
    if out.returncode != 0:
        return {"error": out.stderr.strip().splitlines()[-1] if out.stderr.strip() else "failed"}
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(args) -> int:
    from pure_jax.fileio import write_json
    report = {"machine": machine()}
    steps = [("reduced", lambda: closed_loop("reduced", args.batch, args.seconds))]
    if not args.skip_mjx:
        steps.append(("mjx", lambda: closed_loop("mjx", max(args.batch // 4, 8), min(args.seconds, 1.0))))
    steps += [("native_mujoco_physics", lambda: native_mujoco(args.seconds)),
              ("gradient", lambda: gradient_ratio(min(args.batch, 128), min(args.seconds, 2.0))),
              ("peak_flops", matmul_peak_flops),
              ("sharding", lambda: sharding_subprocess(args.batch, min(args.seconds, 1.0)))]
    for name, fn in steps:
        print(f"bench: {name} ...", file=sys.stderr, flush=True)
        report[name] = fn()
    report["gradient_cost_ratio"] = report["gradient"]["gradient_cost_ratio"]
    red = report["reduced"]
    if red.get("flops_per_rider_second"):
        report["reduced"]["arithmetic_limit_rider_seconds_per_s"] = report["peak_flops"] / red["flops_per_rider_second"]
    report["ratios"] = {
        "reduced_over_native_mujoco": red["rider_seconds_per_s"] / report["native_mujoco_physics"]["sim_seconds_per_s"],
    }
    write_json(args.json, report)
    print(json.dumps(report, indent=2))
    return 0
