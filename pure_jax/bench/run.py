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
  subprocess with 2 CPU devices (``pure_jax/bench/sharding.py``),
- the default tuning job's wall time and peak memory, ``pure-jax tune --group all`` in a
  child process (``pure_jax/bench/tune_job.py``).
"""
from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import time
from typing import Any, NamedTuple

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


def loop_program(backend: str, batch: int, seconds: float, n_beams: int = 360):
    """The benchmarked closed loop: (cfg, params, the batched rollout over every local device,
    its inputs), fixed length (no early exit), the node's defaults, ``batch`` trials of the
    study's courses."""
    from pure_jax import params as P, sim
    cfg = sim.SimConfig(backend=backend, max_seconds=seconds, early_exit=False, n_beams=n_beams)
    params = P.controller_params()
    return cfg, params, lambda *a: sim.batched_rollout(cfg, params, *a), _inputs(batch)


#: Timed calls of the closed loop after its first (compiling) one: the report gives the best.
#: (One call can meet a shared machine's slow spell: one read 3736 and then 3581 rider-s/s,
#: the second after a change that ran the loop 0.87x the time in turns. The other figures are
#: bests of several calls too: the gradient's of 5. 5 calls take about a second more than 3
#: at batch 1024, 2 s.)
LOOP_TIMED_CALLS = 5


def closed_loop(backend: str, batch: int, seconds: float, n_beams: int = 360) -> dict:
    cfg, params, fn, inputs = loop_program(backend, batch, seconds, n_beams)
    first, best, out = _time(fn, *inputs, repeats=LOOP_TIMED_CALLS)
    # the boxes each trial's scan tested per period, as the loop counted them
    boxes_scanned = float(np.mean(np.asarray(out.boxes_scanned)))
    flops, flops_error = None, None
    try:
        flops = loop_flops_per_rider_second(cfg, params, inputs, boxes_scanned)
    except Exception as e:  # noqa: BLE001 - cost analysis is best effort, but say why it failed
        flops_error = f"{type(e).__name__}: {e}"
    return {"rider_seconds_per_s": batch * seconds / best, "batch": batch, "beams": n_beams,
            "scan_hz": cfg.control_hz / cfg.scan_every, "control_hz": cfg.control_hz, "sim_seconds": seconds,
            "wall_s": best, "timed_calls": LOOP_TIMED_CALLS, "compile_s": max(first - best, 0.0),
            "flops_per_rider_second": flops,
            **({"flops_error": flops_error} if flops_error else {}),
            "cull_boxes": cfg.cull_boxes, "contact_boxes": cfg.contact_boxes, "devices": jax.local_device_count(),
            "scan_boxes_per_period": boxes_scanned, "rider_plan_hz": cfg.control_hz / cfg.scan_every}


def _flops(fn, *args) -> float:
    cost = jax.jit(fn).lower(*args).compile().cost_analysis()
    cost = cost[0] if isinstance(cost, (list, tuple)) else cost
    return float(cost.get("flops", 0.0))


def loop_flops_per_rider_second(cfg, params, inputs, boxes_scanned: float | None = None) -> float:
    """XLA's flop count of the loop per simulated rider-second, counted piece by piece.

    XLA's cost analysis counts a loop body once, whatever its trip count, so the compiled
    rollout's figure is far too low. Here each piece is compiled without loops: one control
    tick (vmapped) times the control rate, plus per scan period (scan rate): the rider's plan,
    the box selection, the scan of one chunk of 8 boxes times the chunks scanned, and
    prepare_scan (with the strip split, as the loop runs it). The exact loop scans only as many
    chunks as a trial needs (``sim._scan_what_matters``), which depends on the trials:
    ``boxes_scanned`` is their mean per trial and period (``TrialResult.boxes_scanned``, counted by
    the loop), by default every culled box (the most). Under ``vmap`` the chunk loop runs until
    the batch's last scan is done, so the loop executes more than this counts: the work a trial
    needs, not the work its batch does.
    """
    from pure_jax import papf, sim
    from pure_jax.rider import behaviour, profile as rider_profile
    from pure_jax.world import scan as world_scan
    # on one device: the cost analysis of a program over several devices counts one device's
    # share (a slice of a sharded batch may lie on both)
    one = jax.local_devices()[0]
    mode, prof, course, keys = jax.tree_util.tree_map(lambda x: jax.device_put(x[:64], one), inputs)
    n = mode.shape[0]
    s0 = jax.vmap(lambda pr, c, k: sim.init_loop(cfg, params, pr, c, k))(prof, course, keys)
    tes = jax.vmap(rider_profile.tes_ranges)(prof)
    body = jax.vmap(rider_profile.rider_body)(prof)
    geo = jax.vmap(sim._geometry)(course)
    angles = world_scan.beam_angles(cfg.n_beams)[2]
    nb = course.box_mask.shape[-1]
    kc = cfg.contact_boxes if 0 < cfg.contact_boxes < nb else nb
    ks = cfg.cull_boxes if 0 < cfg.cull_boxes < nb else nb
    boxes = jax.vmap(lambda c, g: sim._Boxes(c.box_center[:kc], c.box_half[:kc], g.box_c[:kc], g.box_s[:kc],
                                             c.box_mask[:kc]))(course, geo)
    sub = s0.coll if kc == nb else jax.tree_util.tree_map(lambda x: x[:, :kc] if x.ndim == 2 else x, s0.coll)
    sub = sub if kc < nb else None
    ranges = jnp.full((n, cfg.n_beams), 3.0)
    split = None if sim.loop_form(cfg, 0.0).smooth_only else sim._strip_split(cfg.n_beams)   # as _scan_period prepares it
    feat = jax.vmap(lambda r: papf.prepare_scan(params, r, angles, None, split))(ranges)

    obs = jax.vmap(lambda st: sim.get_backend(cfg.backend).observe(st.phys))(s0)
    plan_fn = lambda pr, rs, o, c, t: behaviour.plan(pr, rs, o, c, params.max_speed, t)
    _, plans = jax.vmap(plan_fn)(prof, s0.rider, obs, course, tes)
    draws = jnp.zeros((n, 2))

    # the loop knows ok when tracing (concrete parameters): trace the tick the same way
    ok = None if feat.split is None else bool(np.all(np.asarray(feat.split.ok)))
    feat = feat if feat.split is None else feat._replace(split=feat.split._replace(ok=None))

    form = sim.loop_form(cfg, 0.0)

    def tick(pr, c, g, b, f, t, bd, m, pl, st, sb, z):
        f = f if f.split is None else f._replace(split=f.split._replace(ok=ok))
        trial = sim._Trial(cfg, form, params, m, 0.0, pr, c, g, t, bd)
        return sim._control_tick(sim._TickInputs(trial, b, f, pl), (st, sb, jnp.zeros((), jnp.float32)), z)
    # a control tick, plus the rider's plan's share (once per scan period)
    f_tick = _flops(jax.vmap(tick), prof, course, geo, boxes, feat, tes, body, mode, plans, s0, sub, draws)
    f_tick += _flops(jax.vmap(plan_fn), prof, s0.rider, obs, course, tes) / cfg.scan_every
    chunk = course._replace(box_center=course.box_center[:, :8], box_half=course.box_half[:, :8],
                            box_yaw=course.box_yaw[:, :8], box_mask=course.box_mask[:, :8])
    pose = jnp.zeros((n, 3))
    f_chunk = _flops(jax.vmap(lambda c, p: world_scan.scan(c, p, angles)), chunk, pose)
    f_prep = _flops(jax.vmap(lambda r: papf.prepare_scan(params, r, angles, None, split)), ranges)
    f_sel = 0.0
    if ks < nb:
        f_sel += _flops(jax.vmap(lambda g, c, p: sim._scan_boxes(cfg, params, g, c, p, 0.5)), geo, course, pose)
    if kc < nb:
        f_sel += _flops(jax.vmap(lambda g, c, p: sim._contact_boxes(cfg, g, c, p, 0.5, lanes=True)), geo, course, pose[:, :2])
    chunks = -(-ks // 8) if boxes_scanned is None else boxes_scanned / 8
    per_scan = f_sel + f_chunk * chunks + f_prep
    scan_hz = cfg.control_hz / cfg.scan_every
    return (f_tick * cfg.control_hz + per_scan * scan_hz) / n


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


def gradient_programs(batch: int = 128, seconds: float = 2.0):
    """The programs :func:`gradient_ratio` times, jitted, and their input ``z`` (the node's
    defaults): the smooth objective (the tuner's gradient loop: fixed length, the smooth
    controller alone at a traced temperature), its forward-mode gradient (jacfwd: the 5
    tangents batched), its reverse-mode gradient (grad, ``jax.checkpoint`` per scan period),
    and the exact objective with early exit (the loop ``pure-jax evaluate`` and the tuner's
    monitor run)."""
    import dataclasses
    from optimise import objective, tune
    from pure_jax import params as P, sim
    names = P.DEFAULT_TUNED
    # the tuner's gradient loop: fixed length, the smooth controller alone (tune.Problem.smooth_cfg)
    cfg = sim.SimConfig(max_seconds=seconds, early_exit=False, smooth_only=True)
    cfg_rev = dataclasses.replace(cfg, remat=True)
    cfg_exact = sim.SimConfig(max_seconds=seconds)
    mode, prof, courses, keys = _inputs(batch)
    z = jnp.asarray(tune.from_values(P.defaults(), names))
    base = tuple(sorted(P.defaults().items()))
    w = objective.Weights()
    ref = objective.Reference(jnp.full(batch, 30.0), jnp.full(batch, 20.0))

    def value(zz, c=cfg):
        res = tune._sc_results(c, names, base, zz, prof, courses, keys, jnp.float32(0.5))
        return objective.combine(objective.smooth_terms(res, ref, w, seconds), w, 1.0 - res["diverged"])

    def exact(zz):
        res = tune._sc_results(cfg_exact, names, base, zz, prof, courses, keys, 0.0)
        return objective.combine(objective.exact_terms(res, ref), w, 1.0 - res["diverged"])

    return {"value": jax.jit(value),
            "forward": jax.jit(jax.jacfwd(value), compiler_options=sim.gradient_compiler_options()),
            "reverse": jax.jit(jax.grad(lambda zz: value(zz, cfg_rev))),
            "exact": jax.jit(exact, compiler_options=sim.loop_compiler_options())}, z


class Timed(NamedTuple):
    """One program's timings from :func:`_time_in_turns`."""
    output: Any            # its result (from the untimed first call)
    samples: list          # s, one per round, in round order

    @property
    def best(self) -> float:
        """s, the fastest of the rounds."""
        return min(self.samples)


def _time_in_turns(programs: dict, rounds: int) -> dict:
    """``{name: Timed}`` of each ``(fn, args)``: all compiled first, then timed in turns, one
    call of each per round. On a shared, noisy machine a slow spell then costs every program
    alike instead of the one that ran in it (timed one after another, the same programs gave a
    gradient ratio of 6.2x in one run and 3.4x to 3.7x in the next ones)."""
    outs = {k: jax.block_until_ready(fn(*a)) for k, (fn, a) in programs.items()}
    samples = {k: [] for k in programs}
    for _ in range(rounds):
        for k, (fn, a) in programs.items():
            t0 = time.perf_counter()
            jax.block_until_ready(fn(*a))
            samples[k].append(time.perf_counter() - t0)
    return {k: Timed(outs[k], samples[k]) for k in programs}


def _paired_ratio_median(num: Timed, den: Timed) -> float:
    """The median over rounds of ``num``'s time over ``den``'s in the same round: a ratio of
    two calls a moment apart, so a slow spell that spans a round cancels out, where best over
    best can pair a lucky call of one with an unlucky one of the other."""
    return float(np.median([n / d for n, d in zip(num.samples, den.samples)]))


def gradient_ratio(batch: int = 128, seconds: float = 2.0, rounds: int = 5) -> dict:
    """Cost of the gradient of the smooth objective over 5 parameters, as a multiple of one
    evaluation of the same objective (the same smooth, fixed-length loop at the same traced
    temperature, the same batch and horizon; compile time apart), in forward mode (jacfwd:
    the 5 tangents batched) and in reverse mode (grad with ``jax.checkpoint`` around each scan
    period, ``SimConfig(remat=True)``: the backward pass keeps only the period carries).
    Also the same gradient over one evaluation of the exact objective with early exit, the
    loop ``pure-jax evaluate`` and the tuner's monitor run (``exact_eval_*``). Each program is
    one ``jit``, so all of them run on one device (the tuner gives each device its share).
    The programs are timed in turns, each one's best of ``rounds`` (:func:`_time_in_turns`);
    ``*_paired_median`` are the medians of the same ratios taken round by round."""
    from pure_jax import params as P
    fns, z = gradient_programs(batch, seconds)
    # design.md: measure forward and reverse mode, check they agree, report the cheaper one.
    # (Reverse mode without remat measured ~39x on this machine: every tick's residuals stored.)
    timed = _time_in_turns({k: (fn, (z,)) for k, fn in fns.items()}, rounds)
    t_f, t_e, t_fwd, t_rev = (timed[k].best for k in ("value", "exact", "forward", "reverse"))
    g_fwd, g_rev = timed["forward"].output, timed["reverse"].output
    agree = float(jnp.max(jnp.abs(g_fwd - g_rev)) / (jnp.max(jnp.abs(g_fwd)) + 1e-30))
    best = "forward (jacfwd)" if t_fwd <= t_rev else "reverse (grad, remat per scan period)"
    t_g = min(t_fwd, t_rev)
    g = timed["forward" if t_fwd <= t_rev else "reverse"]
    return {"gradient_cost_ratio": t_g / t_f, "forward_cost_ratio": t_fwd / t_f,
            "gradient_cost_ratio_paired_median": _paired_ratio_median(g, timed["value"]),
            "forward_cost_ratio_paired_median": _paired_ratio_median(timed["forward"], timed["value"]),
            "reverse_cost_ratio": t_rev / t_f, "reverse_mode": "jax.grad, jax.checkpoint per scan period",
            "exact_eval_gradient_cost_ratio": t_g / t_e, "exact_eval_s": t_e,
            "forward_reverse_max_rel_diff": agree, "eval_s": t_f,
            "grad_s": t_g, "batch": batch, "params": len(P.DEFAULT_TUNED), "mode": best,
            "controller": "smooth form alone (smooth_only), temperature 0.5 traced",
            "timing": f"in turns, each one's best of {rounds}; paired medians round by round"}


def tuner_step_ratio(rounds: int = 5) -> dict:
    """The default tuning job's own gradient step (``pure-jax tune``'s first step: its riders,
    courses, horizon and temperature, split over the local devices as the tuner splits it),
    as a multiple of one evaluation of the same smooth objective on the same trials: what a
    user's tuning run pays per gradient. Timed in turns, each one's best of ``rounds``."""
    from optimise import objective, tune
    from pure_jax import params as P
    cfg = tune.TuneConfig()
    names, base = P.DEFAULT_TUNED, P.defaults()
    problem = tune.Problem(cfg, tune.group_sets(cfg, "all", 0), names, base, objective.GROUP_WEIGHTS["all"], 0)
    z = np.asarray(tune.from_values(P.complete(base), names))
    temperature = cfg.temperature0
    n = len(problem.step_table(0).rider)
    timed = _time_in_turns({"value": (lambda: problem.smooth_value(z, 0, temperature), ()),
                            "gradient": (lambda: problem.smooth_value_and_grad(z, 0, temperature), ())}, rounds)
    t_v, t_g = timed["value"].best, timed["gradient"].best
    value_from_gradient = timed["gradient"].output[0]
    return {"gradient_cost_ratio": t_g / t_v,
            "gradient_cost_ratio_paired_median": _paired_ratio_median(timed["gradient"], timed["value"]),
            "eval_s": t_v, "grad_s": t_g, "trials": n,
            "trials_per_device": -(-n // jax.local_device_count()), "horizon_s": cfg.max_seconds,
            "temperature": temperature, "params": len(names),
            "value_rel_diff": abs(value_from_gradient - timed["value"].output) / max(abs(timed["value"].output), 1e-30),
            "timing": f"in turns, each one's best of {rounds}; paired medians round by round",
            "what": "tune.Problem.smooth_value_and_grad (forward mode, the tuner's step) over tune.Problem.smooth_value"}


def matmul_peak_flops() -> float:
    n = 1024
    a = jnp.ones((n, n), jnp.float32)
    f = jax.jit(lambda x: x @ x)
    _, best, _ = _time(f, a, repeats=5)
    return 2 * n ** 3 / best


def sharding_subprocess(batch: int, seconds: float) -> dict:
    env = dict(os.environ, XLA_FLAGS="--xla_force_host_platform_device_count=2")
    cmd = [sys.executable, "-m", "pure_jax.bench.sharding", "--batch", str(batch), "--seconds", str(seconds)]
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
              ("tuner_step", tuner_step_ratio),
              ("peak_flops", matmul_peak_flops),
              ("sharding", lambda: sharding_subprocess(args.batch, min(args.seconds, 1.0)))]
    if not args.skip_tune_job:
        from pure_jax.bench.tune_job import tune_job
        steps.append(("tune_job", tune_job))
    for name, fn in steps:
        print(f"bench: {name} ...", file=sys.stderr, flush=True)
        report[name] = fn()
    report["gradient_cost_ratio"] = report["gradient"]["gradient_cost_ratio"]
    red = report["reduced"]
    if red.get("flops_per_rider_second"):
        # The loop's flops over the machine's measured matmul peak: an upper bound no
        # elementwise, branch-free loop reaches (matmul is the best case for the FPUs).
        report["reduced"]["arithmetic_limit_rider_seconds_per_s"] = report["peak_flops"] / red["flops_per_rider_second"]
        report["reduced"]["fraction_of_arithmetic_limit"] = (
            red["rider_seconds_per_s"] / red["arithmetic_limit_rider_seconds_per_s"])
    report["ratios"] = {
        "reduced_over_native_mujoco": red["rider_seconds_per_s"] / report["native_mujoco_physics"]["sim_seconds_per_s"],
    }
    write_json(args.json, report)
    print(json.dumps(report, indent=2))
    return 0
