"""The closed loop: rider -> TES mapping -> onboard controller -> LQR-PI + physics -> scan.

One trial is one rider on one course with one noise key, in one controller mode.
:func:`rollout` simulates it as nested ``lax`` loops: an outer loop over scan
periods (the scan is cast once per period, 20 Hz by default, and held) and an
inner ``lax.scan`` over the control ticks of that period (200 Hz). Everything is
unbatched; :func:`batched_rollout` vmaps it over trials.

Evaluation uses the exact controller (temperature 0) and stops early once the
trial is over (``lax.while_loop``, forward-mode differentiable). Gradient work
uses a fixed-length ``lax.scan`` (reverse-mode differentiable) and, where asked,
the smooth controller; the smooth surrogates of the objective are accumulated on
the way (soft penetration, progress along the route).

Trials that end badly are never averaged in silently: a fall (tilt beyond 30
degrees) counts as a failure and under ``fell``; a non-finite state is a
simulation fault, ``diverged``, and the callers leave it out of every mean.
"""
from __future__ import annotations

import dataclasses
import functools
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp

from pure_jax import papf
from pure_jax.dynamics import Command
from pure_jax.params import ControllerParams
from pure_jax.rider import behaviour, mapping
from pure_jax.rider import profile as rider_profile
from pure_jax.world import collisions, scan as world_scan

#: Largest yaw rate the low-level yaw loop is asked for at full spin command (rad/s).
MAX_YAW_RATE = 1.2
#: Controller modes used by the study (onboard.md): 0 = no shared control, 3 = assistance + alarm.
MODE_NO_SC, MODE_SC = 0, 3


@dataclasses.dataclass(frozen=True)
class SimConfig:
    """Static settings of a rollout (hashable: one compile per distinct config)."""

    backend: str = "reduced"       # "reduced" or "mjx"
    control_hz: float = 200.0      # the node's loop rate
    scan_every: int = 10           # control ticks per scan update: 200 Hz / 10 = 20 Hz
    n_beams: int = 360
    max_seconds: float = 60.0      # a trial that has not finished by then is not completed
    scan_sigma: float = 0.0        # Gaussian range noise (m)
    scan_dropout: float = 0.0      # probability a beam reads NaN
    early_exit: bool = True        # while_loop that stops when the trial is over (not reverse-differentiable)

    @property
    def dt(self) -> float:
        return 1.0 / self.control_hz

    @property
    def n_periods(self) -> int:
        return int(round(self.max_seconds * self.control_hz / self.scan_every))


@functools.lru_cache(maxsize=None)
def get_backend(name: str):
    from pure_jax import dynamics
    if name == "reduced":
        return dynamics.reduced_backend()
    if name == "mjx":
        return dynamics.mjx_backend()
    raise ValueError(f"unknown backend {name!r}")


class Accumulators(NamedTuple):
    """Running sums for the per-trial metrics (all scalars)."""

    active_ticks: Any        # ticks while the trial ran
    intrusion: Any           # sum |vel_cmd - usr| / M (how much the controller changed the command)
    oscillation: Any         # sum |delta vel_cmd| / M per tick
    lean_effort: Any         # sum |torso torque| / max moment
    lean_reversals: Any      # count of sign reversals of the torso pitch rate (beyond a dead band)
    alarm_ticks: Any         # ticks with the alarm sounding (volume > 0.05)
    soft_penetration: Any    # integral of the smooth penetration penalty (for gradients)
    min_clearance: Any       # smallest disc-to-box clearance met (m)
    peak_speed: Any          # m/s
    lag: Any                 # integral of the route fraction still to go (s): a smooth stand-in for Tc


class LoopState(NamedTuple):
    phys: Any
    ctrl: papf.ControllerState
    rider: Any
    coll: Any
    ranges: Any              # the held scan (N,)
    prev_cmd: Any            # (3,) last vel_cmd
    prev_lean_rate_sign: Any
    t: Any                   # s
    finished: Any            # bool: crossed the finish line
    finish_time: Any         # s (inf until finished)
    done: Any                # bool: finished, failed (collision failure or fall) or diverged
    progress: Any            # furthest distance along the route reached (m), smooth surrogate of speed
    acc: Accumulators
    key: Any


class TrialResult(NamedTuple):
    """Metrics of one trial (scalars; a leading batch axis when batched)."""

    Ci: Any
    Ct: Any                  # touches
    Cm: Any                  # moves
    failures: Any            # collision failures plus falls
    completed: Any           # reached the finish
    Tc: Any                  # completion time (s); NaN if not completed
    fell: Any
    diverged: Any
    intrusiveness: Any       # mean |vel_cmd - usr| / M
    oscillation: Any         # mean |delta vel_cmd| / M per tick, x control rate (1/s)
    lean_effort: Any         # mean |torso torque| / max moment
    lean_reversals_per_s: Any
    alarm_fraction: Any
    soft_penetration: Any    # integral of the smooth penetration penalty (m s)
    progress: Any            # distance along the route reached (m)
    route_length: Any        # m
    min_clearance: Any       # m
    peak_speed: Any          # m/s
    lag: Any                 # s: integral of the route fraction still to go (smooth stand-in for Tc)
    sim_time: Any            # s simulated


def route_length(course) -> jax.Array:
    seg = jnp.diff(course.route, axis=0)
    return jnp.sum(jnp.sqrt(jnp.sum(seg * seg, axis=-1) + 1e-12) * (jnp.arange(seg.shape[0]) < course.route_len - 1))


def route_progress(course, pos) -> jax.Array:
    """Arc length of the projection of ``pos`` onto the route polyline (nearest segment)."""
    a, b = course.route[:-1], course.route[1:]
    ab = b - a
    seg_len2 = jnp.sum(ab * ab, axis=-1) + 1e-9
    u = jnp.clip(jnp.sum((pos - a) * ab, axis=-1) / seg_len2, 0.0, 1.0)
    closest = a + u[:, None] * ab
    d2 = jnp.sum((pos - closest) ** 2, axis=-1)
    valid = jnp.arange(ab.shape[0]) < course.route_len - 1
    d2 = jnp.where(valid, d2, jnp.inf)
    seg_len = jnp.sqrt(seg_len2)
    cum = jnp.concatenate([jnp.zeros(1), jnp.cumsum(seg_len * valid)])[:-1]
    i = jnp.argmin(d2)
    return cum[i] + u[i] * seg_len[i]


def _tree_where(cond, new, old):
    return jax.tree_util.tree_map(lambda n, o: jnp.where(cond, n, o), new, old)


def _command_from_controller(vel_cmd, params: ControllerParams) -> Command:
    """The node's output (rad/s of the ball) as the low-level controller's command.

    x, y: ball rad/s times the ball radius is the ball's ground speed (m/s).
    Spin: uz > 0 is counter-clockwise (onboard.md's spin scaling treats uz < 0 as
    clockwise); full command M maps to MAX_YAW_RATE.
    """
    big_m = params.max_speed / params.ball_radius
    return Command(vel=vel_cmd[:2] * params.ball_radius, yaw_rate=vel_cmd[2] / big_m * MAX_YAW_RATE)


def init_loop(cfg: SimConfig, params: ControllerParams, profile, course, key) -> LoopState:
    backend = get_backend(cfg.backend)
    body = rider_profile.rider_body(profile)
    phys = backend.init(body, course.start)
    f32 = jnp.float32
    zeros = f32(0.0)
    acc = Accumulators(zeros, zeros, zeros, zeros, zeros, zeros, zeros, f32(jnp.inf), zeros, zeros)
    return LoopState(
        phys=phys, ctrl=papf.init_state(), rider=behaviour.init_rider(profile, course),
        coll=collisions.init_collisions(course), ranges=jnp.full((cfg.n_beams,), world_scan.MAX_RANGE, f32),
        prev_cmd=jnp.zeros(3, f32), prev_lean_rate_sign=zeros, t=zeros, finished=jnp.bool_(False),
        finish_time=f32(jnp.inf), done=jnp.bool_(False), progress=zeros, acc=acc, key=key)


def _control_tick(cfg: SimConfig, params, mode, temperature, profile, course, features, tes, body, s: LoopState):
    backend = get_backend(cfg.backend)
    dt = cfg.dt
    key, k_rider = jax.random.split(s.key)
    obs = backend.observe(s.phys)
    rider_state, action = behaviour.act(profile, s.rider, obs, course, k_rider, dt, max_speed=params.max_speed,
                                        ranges=tes)
    usr = mapping.lean_to_command(params.max_speed, params.ball_radius, tes, obs, action.twist_deg)
    ctrl, out = papf.tick_prepared(params, s.ctrl, features, usr, obs.vel_robot, mode, False, temperature)
    force, _ = collisions.contact(course, obs.pos, obs.vel)
    phys = backend.step(s.phys, _command_from_controller(out.vel_cmd, params), action.torso_torque, force, body)
    new_obs = backend.observe(phys)
    coll = collisions.update_collisions(s.coll, course, new_obs.pos, new_obs.vel, dt)
    t = s.t + dt

    crossed = collisions.crossed_finish(course, obs.pos, new_obs.pos)
    failed = coll.failed | new_obs.fallen
    finished = s.finished | (crossed & ~failed)
    finish_time = jnp.where(finished & ~s.finished, t, s.finish_time)
    done = finished | failed | new_obs.diverged | (t >= cfg.max_seconds)

    big_m = params.max_speed / params.ball_radius
    route_len = jnp.maximum(route_length(course), 1e-3)
    lean_rate = obs.torso_rate[0]
    sign = jnp.where(lean_rate > 0.05, 1.0, jnp.where(lean_rate < -0.05, -1.0, s.prev_lean_rate_sign))
    reversal = (sign * s.prev_lean_rate_sign < 0).astype(jnp.float32)
    max_moment = jnp.maximum(body.max_moment, 1.0)
    pen = jnp.sum(collisions.soft_penetration(course, new_obs.pos))
    clearance = jnp.min(collisions.box_distance(course, new_obs.pos)[0]) - collisions.ROBOT_RADIUS
    speed = jnp.sqrt(jnp.sum(new_obs.vel ** 2) + 1e-12)
    a = s.acc
    acc = Accumulators(
        active_ticks=a.active_ticks + 1.0,
        intrusion=a.intrusion + jnp.sqrt(jnp.sum((out.vel_cmd[:2] - usr[:2]) ** 2) + 1e-12) / big_m,
        oscillation=a.oscillation + jnp.sqrt(jnp.sum((out.vel_cmd[:2] - s.prev_cmd[:2]) ** 2) + 1e-12) / big_m,
        lean_effort=a.lean_effort + jnp.mean(jnp.abs(action.torso_torque) / max_moment),
        lean_reversals=a.lean_reversals + reversal,
        alarm_ticks=a.alarm_ticks + (out.alarm > 0.05).astype(jnp.float32),
        soft_penetration=a.soft_penetration + pen * dt,
        min_clearance=jnp.minimum(a.min_clearance, clearance),
        peak_speed=jnp.maximum(a.peak_speed, speed),
        lag=a.lag + dt * (1.0 - s.progress / route_len),
    )
    progress = jnp.maximum(s.progress, route_progress(course, new_obs.pos))
    new = LoopState(phys, ctrl, rider_state, coll, s.ranges, out.vel_cmd, sign, t, finished, finish_time,
                    done, progress, acc, key)
    # A trial that is over stays as it ended: nothing after the end counts.
    return _tree_where(s.done, s._replace(key=key), new)


def _scan_period(cfg: SimConfig, params, mode, temperature, profile, course, tes, body, s: LoopState) -> LoopState:
    pose = get_backend(cfg.backend).observe(s.phys)
    key, k_noise = jax.random.split(s.key)
    angles = world_scan.beam_angles(cfg.n_beams)[2]
    ranges = world_scan.scan(course, jnp.concatenate([pose.pos, pose.yaw[None]]), angles)
    if cfg.scan_sigma > 0 or cfg.scan_dropout > 0:
        ranges = world_scan.add_noise(k_noise, ranges, cfg.scan_sigma, cfg.scan_dropout)
    features = papf.prepare_scan(params, ranges, angles)
    s = s._replace(ranges=ranges, key=key)
    tick = functools.partial(_control_tick, cfg, params, mode, temperature, profile, course, features, tes, body)
    s, _ = jax.lax.scan(lambda c, _: (tick(c), None), s, None, length=cfg.scan_every)
    return s


def _result(cfg: SimConfig, course, s: LoopState, body) -> TrialResult:
    touches, moves, coll_failures = collisions.counts(s.coll)
    obs = get_backend(cfg.backend).observe(s.phys)
    fell = obs.fallen & ~obs.diverged
    # A fall is a failure (formats.md); a collision failure that ended the trial is already counted.
    failures = jnp.minimum(coll_failures + jnp.where(fell & (coll_failures == 0), 1, 0), coll_failures + 1)
    f = lambda x: jnp.asarray(x, jnp.float32)
    n = jnp.maximum(s.acc.active_ticks, 1.0)
    ci = f(touches) + 3.0 * f(moves) + 9.0 * f(failures)
    return TrialResult(
        Ci=ci, Ct=f(touches), Cm=f(moves), failures=f(failures), completed=f(s.finished),
        Tc=jnp.where(s.finished, s.finish_time, jnp.nan), fell=f(fell), diverged=f(obs.diverged),
        intrusiveness=s.acc.intrusion / n, oscillation=s.acc.oscillation / n * cfg.control_hz,
        lean_effort=s.acc.lean_effort / n, lean_reversals_per_s=s.acc.lean_reversals / jnp.maximum(s.t, cfg.dt),
        alarm_fraction=s.acc.alarm_ticks / n, soft_penetration=s.acc.soft_penetration, progress=s.progress,
        route_length=route_length(course), min_clearance=s.acc.min_clearance, peak_speed=s.acc.peak_speed,
        lag=s.acc.lag, sim_time=s.t)


class Trajectory(NamedTuple):
    """The robot sampled once per scan period (for figures)."""

    pos: Any     # (P, 2)
    vel: Any     # (P, 2)
    done: Any    # (P,)


def rollout(cfg: SimConfig, params: ControllerParams, mode, profile, course, key, temperature=0.0,
            record: bool = False):
    """One trial. Returns a :class:`TrialResult` (and a :class:`Trajectory` with ``record``)."""
    tes = rider_profile.tes_ranges(profile)
    body = rider_profile.rider_body(profile)
    mode = jnp.asarray(mode, jnp.int32)
    temperature = jnp.asarray(temperature, jnp.float32)
    period = functools.partial(_scan_period, cfg, params, mode, temperature, profile, course, tes, body)
    s0 = init_loop(cfg, params, profile, course, key)
    if record:
        def body_fn(s, _):
            s = period(s)
            obs = get_backend(cfg.backend).observe(s.phys)
            return s, Trajectory(obs.pos, obs.vel, s.done)
        s, traj = jax.lax.scan(body_fn, s0, None, length=cfg.n_periods)
        return _result(cfg, course, s, body), traj
    if cfg.early_exit:
        def cond(c):
            i, s = c
            return (i < cfg.n_periods) & ~s.done
        _, s = jax.lax.while_loop(cond, lambda c: (c[0] + 1, period(c[1])), (jnp.int32(0), s0))
    else:
        s, _ = jax.lax.scan(lambda c, _: (period(c), None), s0, None, length=cfg.n_periods)
    return _result(cfg, course, s, body)


def _vmapped(cfg, record, params, mode, profile, course, key, temperature):
    p_axes = jax.tree_util.tree_map(lambda x: 0 if jnp.ndim(x) > 0 else None, params)
    t_axis = 0 if jnp.ndim(temperature) > 0 else None
    fn = lambda p, m, pr, c, k, t: rollout(cfg, p, m, pr, c, k, t, record)
    return jax.vmap(fn, in_axes=(p_axes, 0, 0, 0, 0, t_axis))(params, mode, profile, course, key, temperature)


@functools.partial(jax.jit, static_argnames=("cfg", "record"))
def batched_rollout(cfg: SimConfig, params: ControllerParams, mode, profile, course, key, temperature=0.0,
                    record: bool = False):
    """:func:`rollout` over a leading batch axis of every argument (params may be shared: leaves of shape ()).

    With several local devices the batch is split between them by ``shard_map``: each
    device runs the very program one device would run on its share, so results are
    bit-identical to one device with the same per-device batch (the batch must divide
    evenly; :func:`optimise.trials.run_trials` pads it so).
    """
    from pure_jax import shard
    temperature = jnp.asarray(temperature, jnp.float32)
    mesh = shard.batch_mesh()
    n = jnp.shape(mode)[0]
    if mesh is None or n % mesh.size:
        return _vmapped(cfg, record, params, mode, profile, course, key, temperature)
    spec = lambda tree: jax.tree_util.tree_map(lambda x: shard.P("batch") if jnp.ndim(x) > 0 else shard.P(), tree)
    args = (params, mode, profile, course, key, temperature)
    out_shape = jax.eval_shape(functools.partial(_vmapped, cfg, record), *args)
    return jax.shard_map(functools.partial(_vmapped, cfg, record), mesh=mesh, in_specs=tuple(spec(a) for a in args),
                         out_specs=spec(out_shape), check_vma=False)(*args)
