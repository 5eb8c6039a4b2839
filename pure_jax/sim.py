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

Culling (speed, no change of results): once per scan period the scan tests only the
boxes that can change the controller's output (:func:`_scan_boxes`, ``cull_boxes``; the exact
controller's loop scans them in order and stops where the rest cannot matter,
:func:`_scan_what_matters`) and the contacts and collision accounting only the boxes within
reach of the robot during the period (:func:`_contact_boxes`, ``contact_boxes``); the rider
perceives the whole course.
``cull_boxes=0, contact_boxes=0`` gives the full loop (tests/test_cull.py compares them). A period
in which more boxes meet the controller's regions (or lie within reach) than the cull keeps may
differ from the full loop: such periods are counted per trial (``cull_misses``) and reported by
:func:`optimise.trials.run_trials` (none on the study's courses at the defaults).

Rider (a modelling choice): the rider plans once per scan period, 20 Hz (behaviour.plan: they
look for the box ahead, steer, choose a speed and a heading from what they see at the
period's start), and acts on the plan every control tick (behaviour.tick: the reaction
delay, the torso's lean and noise, the twist). A person perceives and decides at tens of
Hz, not at the node's 200 Hz; their reaction delay (0.1-0.6 s) dwarfs the 50 ms hold.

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

from pure_jax import papf, reductions, shard, threefry
from pure_jax.dynamics import Command
from pure_jax.params import ControllerParams
from pure_jax.rider import behaviour, mapping
from pure_jax.rider import profile as rider_profile
from pure_jax.world import collisions, route, scan as world_scan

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
    cull_boxes: int = 40           # boxes the scan tests per scan period (0: every box); see _scan_boxes
    contact_boxes: int = 8         # boxes the contacts and collisions test per scan period (0: every box)
    remat: bool = False            # jax.checkpoint each scan period: reverse mode stores only the period carries
    smooth_only: bool = False      # a traced temperature runs the smooth controller alone (it must be > 0)

    @property
    def dt(self) -> float:
        return 1.0 / self.control_hz

    @property
    def n_periods(self) -> int:
        return int(round(self.max_seconds * self.control_hz / self.scan_every))


@functools.lru_cache(maxsize=None)
def get_backend(name: str, form: str = "stacked"):
    """The physics backend ``name`` ("reduced" or "mjx"). ``form``: the reduced model's
    derivative form (``dynamics.reduced.FORMS``: the same equations); MJX has one."""
    from pure_jax import dynamics
    if name == "reduced":
        return dynamics.reduced_backend(form=form)
    if name == "mjx":
        return dynamics.mjx_backend()
    raise ValueError(f"unknown backend {name!r}")


class LoopForm(NamedTuple):
    """How a rollout computes: chosen once per trace by :func:`loop_form` from its
    :class:`SimConfig` and its temperature, and read by every part of the loop below it.

    ``controller``:

    * ``"exact"``: a temperature of 0 (or less) known when tracing. The exact controller alone,
      with the exact loop's own forms: the scan of what matters (:func:`_scan_what_matters`),
      the reduced model's derivative as per-rider scalars (the loop ran 0.88x the time), the
      contact selection over lanes (:func:`_smallest`, 0.89x).
    * ``"smooth"``: the smooth controller alone: a positive temperature known when tracing, or a
      traced one with ``SimConfig.smooth_only`` (it must then be > 0).
    * ``"select"``: a traced temperature: both forms, selected by ``T > 0`` (papf.tick_prepared).

    The smooth loops and their gradients keep the stacked derivative (its forward-mode tangents
    ran faster, docs/throughput_log.md) and scan all the culled boxes. ``backend``: the physics,
    ``SimConfig.backend``; ``dtype``: the loop's float type (float32, or float64 under
    ``jax.enable_x64``).
    """

    controller: str
    backend: str
    dtype: str

    @property
    def exact(self) -> bool:
        return self.controller == "exact"

    @property
    def smooth_only(self) -> bool:
        """The controller traces its smooth form alone (``papf.tick_prepared``'s ``smooth_only``)."""
        return self.controller == "smooth"

    def dynamics(self):
        """This form's physics backend (:func:`get_backend`)."""
        return get_backend(self.backend, "scalars") if self.exact and self.backend == "reduced" else get_backend(self.backend)


def loop_form(cfg: SimConfig, temperature) -> LoopForm:
    """The :class:`LoopForm` of a rollout of ``cfg`` at ``temperature`` (a Python number is
    known when tracing; anything else is traced)."""
    if _is_number(temperature):
        controller = "exact" if temperature <= 0 else "smooth"
    else:
        controller = "smooth" if cfg.smooth_only else "select"
    return LoopForm(controller, cfg.backend, jnp.dtype(_float()).name)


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
    force: Any               # (2,) the boxes' contact force at the current state (world N)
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
    cull_misses: Any         # scan periods whose culled scan or contacts may differ from the whole course's
    boxes_scanned: Any       # boxes the scan tested, summed over the periods run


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
    cull_misses: Any         # periods with more boxes in the controller's regions (or in reach) than the cull keeps
    boxes_scanned: Any       # boxes the scan tested per period, mean over the periods run (the exact loop stops early)


def route_length(course) -> jax.Array:
    """The route's length (m): :func:`pure_jax.world.route.length`."""
    return route.length(route.from_course(course))


def route_progress(course, pos) -> jax.Array:
    """Arc length of the route point nearest ``pos`` (the loop's progress metric):
    :func:`pure_jax.world.route.progress`."""
    return route.progress(route.from_course(course), pos)


def _float():
    """The default float dtype (float32, or float64 under ``jax.enable_x64``)."""
    return jnp.zeros(()).dtype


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
    dtype = _float()
    f32 = lambda x: jnp.asarray(x, dtype)
    zeros = f32(0.0)
    acc = Accumulators(zeros, zeros, zeros, zeros, zeros, zeros, zeros, f32(jnp.inf), zeros, zeros)
    obs = backend.observe(phys)
    force, _ = collisions.contact(course, obs.pos, obs.vel)
    return LoopState(
        phys=phys, force=force.astype(dtype), ctrl=papf.init_state(), rider=behaviour.init_rider(profile, course),
        coll=collisions.init_collisions(course), ranges=jnp.full((cfg.n_beams,), world_scan.MAX_RANGE, dtype),
        prev_cmd=jnp.zeros(3, dtype), prev_lean_rate_sign=zeros, t=zeros, finished=jnp.bool_(False),
        finish_time=f32(jnp.inf), done=jnp.bool_(False), progress=zeros, acc=acc, key=key, cull_misses=zeros,
        boxes_scanned=zeros)


#: Box culling (closed loop only): margins of the regions that decide which boxes a scan
#: period keeps. A period lasts scan_every / control_hz s (50 ms); its regions allow the
#: robot's speed to rise by up to SPEED_MARGIN m/s over it (5 m/s^2; the largest rise in 128
#: study trials was 0.094 m/s) and the robot to move by at most (speed +
#: SPEED_MARGIN) times the period. The loop checks it: a period whose speed rose by more
#: counts as a cull miss (``cull_misses``).
SPEED_MARGIN = 0.25
#: Control ticks of a period unrolled in the compiled loop (XLA CPU runs straight-line code
#: faster than a while loop of small kernels).
_UNROLL_TICKS = 1
CULL_MARGIN = 0.05           # m, on top of every region (plus 8 sigma of scan noise)


#: XLA compile options of forward-mode gradient programs on the CPU (``jax.jit(...,
#: compiler_options=gradient_compiler_options())``): no YNNPACK library fusions, and no tree
#: reduction rewrite. YNNPACK's reduce takes its operands materialised, which under 5 tangents
#: are (5, batch, beams) arrays per strip sum (the forward gradient of bench's smooth objective:
#: 0.55 s against 0.60 s without it). XLA's own reduction loops fuse those products into the
#: sums, but only once its ``tree_reduction_rewriter`` no longer splits each 360-beam sum into a
#: reduce-window over 12 groups, run as a kernel of its own after the products were written out:
#: without the rewrite the forward gradient ran 13 to 15 % faster (``python -m pure_jax.bench.ab``),
#: within 2e-7 relative. The closed loop and the evaluation are about 12 % faster with
#: YNNPACK and the same without the rewrite, so only gradient programs take these options.
GRADIENT_CPU_COMPILER_OPTIONS = {"xla_cpu_experimental_ynn_fusion_type": "",
                                 "xla_disable_hlo_passes": "tree_reduction_rewriter"}


def gradient_compiler_options():
    """:data:`GRADIENT_CPU_COMPILER_OPTIONS` on the CPU backend, else None (XLA's defaults)."""
    return dict(GRADIENT_CPU_COMPILER_OPTIONS) if jax.default_backend() == "cpu" else None


#: XLA compile options of the exact closed loop's programs on the CPU (``pure_jax.shard.jit(...,
#: compiler_options=loop_compiler_options)``): floating-point min and max without NaN
#: propagation. XLA:CPU's default min and max return NaN when either operand is NaN, a
#: compare, a NaN test and a select each; the scan's slab test takes four of them a beam-box
#: pair. With the fast form the scan alone ran about 16 % faster and the loop at batch 1024 took
#: 0.83 to 0.93 of the time at best (medians 0.89 to 1.00; one process, in turns,
#: docs/throughput_log.md), with bit-identical results: on operands that
#: are not NaN both forms give the same value. The loop's NaNs (beams that dropped out, a state
#: gone non-finite) are tested for (``isnan``, ``isfinite``) before any min or max reads them;
#: tests/test_replay.py replays the node's log of NaN and infinite beams through the controller
#: compiled with these options. (The smooth objective and its gradients ran the same with them:
#: they keep XLA's defaults.)
LOOP_CPU_COMPILER_OPTIONS = {"xla_cpu_enable_fast_min_max": True}


def loop_compiler_options():
    """:data:`LOOP_CPU_COMPILER_OPTIONS` on the CPU backend, else None (XLA's defaults)."""
    return dict(LOOP_CPU_COMPILER_OPTIONS) if jax.default_backend() == "cpu" else None


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


class _Geo(NamedTuple):
    """What a rollout computes once from its course (constant over the trial)."""

    box_c: Any      # (B,) cos box_yaw
    box_s: Any      # (B,) sin box_yaw
    box_rho: Any    # (B,) half diagonal of each box (radius of its bounding circle)
    route: route.Route
    route_len: Any  # () m, at least 1 mm


def _geometry(course) -> _Geo:
    half = course.box_half
    r = route.from_course(course)
    return _Geo(jnp.cos(course.box_yaw), jnp.sin(course.box_yaw), jnp.sqrt(reductions.sum(half * half, -1)), r,
                jnp.maximum(route.length(r), 1e-3))


def _scan_boxes(cfg: SimConfig, params, g: _Geo, course, pose, speed):
    """The boxes the scan of one period tests: every box that can change the controller's output.

    onboard.md's tick reads a beam only within the regions of :func:`pure_jax.papf.support` at
    the period's speed bound: (a) for the forces, where its padded range is within the
    influence radius and its hit lies in the front/back or left/right strip (raw range within
    ``force``), (b) as a spin sample (within ``spin``), (c) as the alarm's critical point, the
    beam of least padded range. Padding shortens a range by at most ``pad``.

    (a, b): each region (strip x disc) is convex in the robot frame and holds the robot
    centre, so the segment from the robot to any point of one lies inside it: a box that does
    not meet the regions neither makes nor blocks a hit inside them. A box meets a strip when
    its centre lies within the strip's half width plus the box's own half extent across it
    (its support: hx |cos| + hy |sin| of its yaw in the robot frame), and the disc when its
    bounding circle does (thr with the speed bound over the period, SPEED_MARGIN, which the
    loop checks).

    (c): the critical beam's raw range is at most R + pad, with R the least range of the
    culled scan (the least padded range is at most R, and padding takes at most pad). A box
    left out whose distance from the robot exceeds that reads only beyond it: every beam it
    could change has a padded range above R, so the critical point and its range are the
    culled scan's. Nor can a box matter beyond the support's ``alarm`` reach, where the alarm
    cannot sound. So the nearest boxes
    are kept after the strips' ones, and :func:`_cull_exact` checks after the scan that every
    box nearer than min(R + pad, that radius) was kept (grown by CULL_MARGIN + 8 sigma of scan
    noise, as every region).

    So the scan of these boxes gives the controller exactly what the full scan gives
    (formats.md: "a faster scan may skip what cannot change the controller's output"); only
    beams the controller ignores may read differently. Kept: the ``cfg.cull_boxes`` boxes,
    those meeting the strips first, then the nearest (by the distance of their bounding
    circle, which no point of a box is nearer than). Returns (indices (k,), strip (B,): the
    boxes meeting the strips, near (B,): those distances, inf for padding boxes), for
    :func:`_cull_exact`; tests/test_cull.py checks the cull is exact on study courses and that
    the results are unchanged.
    """
    k = cfg.cull_boxes
    rel = course.box_center - pose[:2]
    cy, sy = jnp.cos(pose[2]), jnp.sin(pose[2])
    bx = cy * rel[:, 0] + sy * rel[:, 1]
    by = -sy * rel[:, 0] + cy * rel[:, 1]
    d = jnp.sqrt(bx * bx + by * by)
    m = _cull_margin(cfg)
    sup = papf.support(params, speed + SPEED_MARGIN)
    r_strip = jnp.maximum(sup.force, sup.spin) + m
    # each box's half extent along the robot's x and y axes
    cos_rel = jnp.abs(g.box_c * cy + g.box_s * sy)
    sin_rel = jnp.abs(g.box_s * cy - g.box_c * sy)
    hx, hy = course.box_half[:, 0], course.box_half[:, 1]
    in_fb = jnp.abs(by) <= sup.fb_half + m + hx * sin_rel + hy * cos_rel
    in_lr = jnp.abs(bx) <= sup.lr_half + m + hx * cos_rel + hy * sin_rel
    near = d - g.box_rho        # no point of a box lies nearer the robot (its bounding circle)
    strip = course.box_mask & (near <= r_strip) & (in_fb | in_lr)
    score = jnp.where(strip, near - 1e4, jnp.where(course.box_mask, near, 1e5))
    # (only the indices of top_k: taking its values, or gathering by its indices here, made
    # this selection 2.3x slower on XLA:CPU)
    _, idx = jax.lax.top_k(-score, k)
    return idx, strip, jnp.where(course.box_mask, near, jnp.inf)


def _cull_margin(cfg: SimConfig):
    return CULL_MARGIN + 8.0 * cfg.scan_sigma


def _cull_exact(cfg: SimConfig, params, strip, near, ranges):
    """Whether a culled scan (``ranges`` as the controller reads them: with their noise, NaN
    where a beam dropped out) gives the controller what the full scan gives: the cull
    (:func:`_scan_boxes`) kept every box meeting the strips and every box within reach of the
    alarm's critical point (nearer than min(R + pad, the support's alarm reach), R the least
    culled range that did not drop out, grown by the margin, which holds 8 sigma of noise).
    Those rank first, so it kept them all when there are at most ``cfg.cull_boxes`` of them.
    (The period's speed bound is checked after its ticks.)"""
    return jnp.sum(strip | (near <= _critical_reach(cfg, params, ranges))) <= cfg.cull_boxes


def _critical_reach(cfg: SimConfig, params, ranges):
    """How far from the robot a box can hold the alarm's critical point of a scan that reads
    ``ranges`` (:func:`_cull_exact`): min(R + pad, the support's alarm reach) plus the margin.
    Non-decreasing in every range: a scan of more boxes (lower ranges) reaches no further."""
    m = _cull_margin(cfg)
    sup = papf.support(params, 0.0)   # (its pad and alarm reach do not depend on the speed)
    least = jnp.min(jnp.where(jnp.isnan(ranges), jnp.inf, ranges))
    return jnp.minimum(least + sup.pad + m, sup.alarm + m)


#: The scan of what matters (:func:`_scan_what_matters`) decides whether to go on from every
#: 4th beam: a reach as safe, at most a chunk of boxes more, and 2 to 3 % off the loop at batch
#: 1024 (one process, in turns).
_REACH_STRIDE = 4


def _scan_what_matters(cfg: SimConfig, params, boxes, near, n_strip, pose, angles, reads):
    """The exact controller's scan of the culled boxes (in :func:`_scan_boxes`' order: those
    meeting the strips, then the nearest), stopped where the rest cannot matter: after the
    ``n_strip`` strip boxes, once the next box lies beyond :func:`_critical_reach` of the ranges
    scanned so far as the controller reads them (``reads``: with the period's noise). Those
    ranges only fall as boxes are added, and so does the reach, so every box that
    :func:`_cull_exact` finds in reach of the final scan was scanned, and the controller gets
    what the scan of all ``cfg.cull_boxes`` gives it (tests/test_cull.py). Most periods need
    far fewer boxes (on the study's courses a median of 17 of 40 over 30 s trials, at most 9 in
    the first second). The smooth controller reads beams outside the regions too: it scans all
    ``cfg.cull_boxes``. Returns (ranges (N,), the boxes scanned ())."""
    def more(ranges, n):
        nxt = near[jnp.minimum(n, near.shape[0] - 1)]
        # every _REACH_STRIDE-th beam: their least range is at least all beams', so the reach too
        return (n < n_strip) | (nxt <= _critical_reach(cfg, params, reads(ranges)[::_REACH_STRIDE]))

    return world_scan.scan_ordered(*boxes, pose, angles, more)


def _contact_boxes(cfg: SimConfig, g: _Geo, course, pos, speed, lanes: bool = False):
    """The ``cfg.contact_boxes`` boxes nearest the robot (signed distance): every box the disc
    can touch during the period when the next nearest lies beyond ROBOT_RADIUS plus the
    period's reach (then the contacts, collision classes and penalty are the full course's).
    Returns (indices (k,), exact ()). ``lanes``: by :func:`_smallest`'s rounds over lanes (the
    exact loop's form), else by :func:`_smallest_argmin` (the same choice)."""
    k = cfg.contact_boxes
    sd, _ = collisions.box_distance_trig(course.box_center, course.box_half, g.box_c, g.box_s, course.box_mask, pos)
    nearest, idx = (_smallest if lanes else _smallest_argmin)(sd, k + 1)
    reach = cfg.scan_every * cfg.dt * (speed + SPEED_MARGIN) + CULL_MARGIN
    return idx[:k], nearest[k] > collisions.ROBOT_RADIUS + reach


def _smallest(x, k: int):
    """The ``k`` smallest of ``x`` (1-D) and their indices, smallest first, ties by lower index:
    ``top_k(-x, k)``'s choice (inside the compiled loop XLA:CPU turns top_k into a full sort
    of every row, about 2 ms a period at batch 512 for 9 of 72 boxes).

    By k rounds, each the least entry after the one taken last (in the order of value, then
    index), over :func:`reductions.lanes`' rows first: each round is one vector loop across
    the lanes and a short one over them, with nothing written back between rounds. (k rounds
    of ``argmin``, each masking the entry it took, ran the loop 1.03x slower: XLA:CPU reduces
    along the 72 boxes one element at a time.)"""
    n = x.shape[0]
    # +inf entries (masked boxes) rank after every finite one, by index; the padding after them
    sx = jax.lax.stop_gradient(x)    # (no derivative through the choice; x[idx] has one)
    key, flat = reductions.lanes(jnp.where(sx == jnp.inf, jnp.finfo(x.dtype).max, sx), jnp.inf)
    big = jnp.iinfo(jnp.int32).max
    last_v, last_i = jnp.array(-jnp.inf, x.dtype), jnp.int32(-1)
    idx = []
    for _ in range(k):
        after = (key > last_v) | ((key == last_v) & (flat > last_i))
        last_v, last_i = reductions.lanes_first(jnp.where(after, key, jnp.inf), jnp.where(after, flat, big))
        idx.append(jnp.minimum(last_i, n - 1))   # (k <= n: never the padding)
    idx = jnp.stack(idx)
    return x[idx], idx


def _smallest_argmin(x, k: int):
    """:func:`_smallest`'s choice by k rounds of ``argmin``, each masking the entry it took: the
    smooth loops' form (with :func:`_smallest` their objective and its forward gradient ran
    1.05x to 1.09x slower, ``python -m pure_jax.bench.ab``)."""
    iota = jnp.arange(x.shape[0])
    # +inf entries (masked boxes) rank below the taken ones (+inf), so none is taken twice
    key = jnp.where(x == jnp.inf, jnp.finfo(x.dtype).max, x)
    vals, idx = [], []
    for _ in range(k):
        i = jnp.argmin(key)
        vals.append(x[i])
        idx.append(i)
        key = jnp.where(iota == i, jnp.inf, key)
    return jnp.stack(vals), jnp.stack(idx).astype(jnp.int32)


class _Boxes(NamedTuple):
    """The boxes one period's contacts test (gathered once per period)."""

    center: Any
    half: Any
    c: Any
    s: Any
    mask: Any


def _idle_collisions(cs, dt):
    """:func:`collisions.update_collisions` of boxes out of reach (depth 0) over ``dt`` s: the
    same arithmetic in one step (a box's clear time is monotone while it is out of reach)."""
    started = cs.klass > collisions.NONE
    clear_time = jnp.where(started, cs.clear_time + dt, 0.0)
    closed = cs.closed | (started & (clear_time >= collisions.T_SEPARATE))
    return cs._replace(in_contact=jnp.zeros_like(cs.in_contact), clear_time=clear_time, closed=closed)


_PER_BOX = ("klass", "in_contact", "closed", "clear_time", "peak_depth", "peak_speed", "push_time")


class _Trial(NamedTuple):
    """What every scan period of a trial reads (fixed over the trial)."""

    cfg: SimConfig
    form: LoopForm
    params: ControllerParams
    mode: Any
    temperature: Any     # a Python number (known when tracing) or traced
    profile: Any
    course: Any
    geo: _Geo
    tes: Any             # the rider's TES ranges
    body: Any            # the rider's body (dynamics.RiderBody)


class _TickInputs(NamedTuple):
    """What every control tick of a scan period reads (:func:`_control_tick`)."""

    trial: _Trial
    boxes: _Boxes        # the period's contact boxes
    features: Any        # papf.ScanFeatures of the period's scan
    plan: Any            # the rider's plan of the period


def _control_tick(inp: _TickInputs, carry, draw):
    s, sub, top_speed = carry
    # sub: the collision state of the period's contact boxes (None: every box); draw: (2,) normal
    # numbers for this tick's torso noise
    tr = inp.trial
    cfg, params, profile, course, g, boxes, body, plan = (tr.cfg, tr.params, tr.profile, tr.course, tr.geo,
                                                          inp.boxes, tr.body, inp.plan)
    backend = tr.form.dynamics()
    dt = cfg.dt
    obs = backend.observe(s.phys)
    rider_state, action = behaviour.tick(profile, s.rider, plan, obs, draw, dt)
    usr = mapping.lean_to_command(params.max_speed, params.ball_radius, tr.tes, obs, action.twist_deg)
    ctrl, out = papf.tick_prepared(params, s.ctrl, inp.features, usr, obs.vel_robot, tr.mode, False, tr.temperature,
                                   tr.form.smooth_only)
    phys = backend.step(s.phys, _command_from_controller(out.vel_cmd, params), action.torso_torque, s.force, body)
    new_obs = backend.observe(phys)
    # One box distance per tick, at the new state: the collisions, the penalty, the clearance
    # and the next tick's contact force (the contact at a state depends on that state alone).
    sd, nx, ny = collisions.box_distance_xy(boxes.center, boxes.half, boxes.c, boxes.s, boxes.mask, new_obs.pos)
    depth, v_in, fn = collisions.contact_terms_xy(sd, nx, ny, boxes.mask, new_obs.vel)
    force = jnp.stack(reductions.sums(fn * nx, fn * ny))
    if sub is None:
        coll = collisions.update_from_terms(s.coll, depth, v_in, fn, dt)
        new_sub, failed_now = None, coll.failed
    else:
        new_sub = collisions.update_from_terms(sub, depth, v_in, fn, dt)
        coll = s.coll   # the boxes out of reach advance once per period (_scan_period)
        failed_now = new_sub.failed
    t = s.t + dt

    crossed = collisions.crossed_finish(course, obs.pos, new_obs.pos)
    failed = failed_now | new_obs.fallen
    finished = s.finished | (crossed & ~failed)
    finish_time = jnp.where(finished & ~s.finished, t, s.finish_time)
    done = finished | failed | new_obs.diverged | (t >= cfg.max_seconds)

    big_m = params.max_speed / params.ball_radius
    route_len = g.route_len
    lean_rate = obs.torso_rate[0]
    sign = jnp.where(lean_rate > 0.05, 1.0, jnp.where(lean_rate < -0.05, -1.0, s.prev_lean_rate_sign))
    reversal = (sign * s.prev_lean_rate_sign < 0).astype(tr.form.dtype)
    max_moment = jnp.maximum(body.max_moment, 1.0)
    pen = collisions.soft_penetration_from(sd, boxes.mask)
    clearance = jnp.min(sd) - collisions.ROBOT_RADIUS
    speed = jnp.sqrt(reductions.sum(new_obs.vel ** 2) + 1e-12)
    effort = reductions.sum(jnp.abs(action.torso_torque) / max_moment) / action.torso_torque.shape[-1]
    a = s.acc
    acc = Accumulators(
        active_ticks=a.active_ticks + 1.0,
        intrusion=a.intrusion + jnp.sqrt(reductions.sum((out.vel_cmd[:2] - usr[:2]) ** 2) + 1e-12) / big_m,
        oscillation=a.oscillation + jnp.sqrt(reductions.sum((out.vel_cmd[:2] - s.prev_cmd[:2]) ** 2) + 1e-12) / big_m,
        lean_effort=a.lean_effort + effort,
        lean_reversals=a.lean_reversals + reversal,
        alarm_ticks=a.alarm_ticks + (out.alarm > 0.05).astype(tr.form.dtype),
        soft_penetration=a.soft_penetration + pen * dt,
        min_clearance=jnp.minimum(a.min_clearance, clearance),
        peak_speed=jnp.maximum(a.peak_speed, speed),
        lag=a.lag + dt * (1.0 - s.progress / route_len),
    )
    progress = jnp.maximum(s.progress, route.progress(g.route, new_obs.pos))
    new = LoopState(phys, force, ctrl, rider_state, coll, s.ranges, out.vel_cmd, sign, t, finished, finish_time,
                    done, progress, acc, s.key, s.cull_misses, s.boxes_scanned)
    # Each part keeps the dtype it started with (modules may fix float32 for their state).
    new = jax.tree_util.tree_map(lambda n, o: n.astype(o.dtype), new, s)
    # A trial that is over stays as it ended: nothing after the end counts.
    # the period's top speed while the trial runs, for the culls' speed bound (a check: no derivative)
    top_speed = jnp.where(s.done, top_speed, jnp.maximum(top_speed, jax.lax.stop_gradient(speed).astype(top_speed.dtype)))
    s, sub = _tree_where(s.done, (s, sub), (new, new_sub))
    return s, sub, top_speed


@functools.lru_cache(maxsize=None)
def _strip_split(n_beams: int):
    return papf.controller.strip_split(world_scan.beam_angles_numpy(n_beams)[2])


def _scan_period(tr: _Trial, s: LoopState) -> LoopState:
    """One scan period: the scan (of the boxes that can matter, :func:`_scan_boxes`) and its
    ``scan_every`` control ticks (contacts with the boxes within reach, :func:`_contact_boxes`)."""
    cfg, form, params, course, g = tr.cfg, tr.form, tr.params, tr.course, tr.geo
    pose = form.dynamics().observe(s.phys)
    # (threefry: jax.random's split and normal draws, bit for bit, as one fused kernel each; the
    # CPU's lowering runs the hash as a rolled loop of 5 kernels: the loop ran 0.96x to 0.97x the
    # time)
    key, k_noise, k_rider = threefry.split(s.key, 3)
    angles = world_scan.beam_angles(cfg.n_beams)[2]
    pose3 = jnp.concatenate([pose.pos, pose.yaw[None]])
    speed = jnp.sqrt(reductions.sum(pose.vel ** 2))
    nb = course.box_mask.shape[0]
    scan_boxes = (course.box_center, course.box_half, g.box_c, g.box_s, course.box_mask)
    exact = jnp.bool_(True)   # the cull keeps every box that matters (else counted: cull_misses)
    culled = 0 < cfg.cull_boxes < nb
    contacts_culled = 0 < cfg.contact_boxes < nb
    noisy = cfg.scan_sigma > 0 or cfg.scan_dropout > 0
    noise = (world_scan.noise_draws(k_noise, angles.shape, jnp.float32, cfg.scan_sigma, cfg.scan_dropout)
             if noisy else None)
    reads = (lambda r: world_scan.apply_noise(noise, r)) if noisy else (lambda r: r)
    if culled:
        idx, strip, near = _scan_boxes(cfg, params, g, course, pose3, speed)
        scan_boxes = tuple(x[idx] for x in scan_boxes)
    if culled and form.exact:
        ranges, n_scanned = _scan_what_matters(cfg, params, scan_boxes, near[idx], jnp.sum(strip), pose3, angles, reads)
    else:
        ranges = world_scan.scan_trig(*scan_boxes, pose3, angles)
        n_scanned = scan_boxes[0].shape[0]
    ranges = reads(ranges)
    if culled:   # from the ranges the controller reads: dropped beams (NaN) never hold its critical point
        exact = _cull_exact(cfg, params, strip, near, jax.lax.stop_gradient(ranges))
    # the smooth controller's scan-only terms too, once per period (at the ticks' temperature);
    # the exact one's strip sums split their beams (papf.controller.strip_split)
    split = None if form.smooth_only else _strip_split(cfg.n_beams)
    features = papf.prepare_scan(params, ranges, angles, tr.temperature, split)
    s = s._replace(ranges=ranges.astype(s.ranges.dtype), key=key)
    if contacts_culled:
        cidx, contacts_exact = _contact_boxes(cfg, g, course, pose.pos, speed, lanes=form.exact)
        exact = exact & contacts_exact
        boxes = _Boxes(course.box_center[cidx], course.box_half[cidx], g.box_c[cidx], g.box_s[cidx],
                       course.box_mask[cidx])
        sub = s.coll._replace(**{f: getattr(s.coll, f)[cidx] for f in _PER_BOX})
    else:
        cidx, sub = None, None
        boxes = _Boxes(course.box_center, course.box_half, g.box_c, g.box_s, course.box_mask)
    # the rider plans once per period (looks ahead, steers, picks a speed and a heading) from
    # what they see at its start, and acts on the plan every tick
    rider, plan = behaviour.plan(tr.profile, s.rider, pose, course, params.max_speed, tr.tes)
    s = s._replace(rider=_tree_where(s.done, s.rider, rider))
    draws = threefry.normal(k_rider, (cfg.scan_every, 2), jnp.float32)
    tick = functools.partial(_control_tick, _TickInputs(tr, boxes, features, plan))
    ticks_before = s.acc.active_ticks
    was_done = s.done
    speed = jax.lax.stop_gradient(speed)
    (s, sub, top_speed), _ = jax.lax.scan(lambda c, z: (tick(c, z), None), (s, sub, speed), draws,
                                          unroll=_UNROLL_TICKS)
    if culled or contacts_culled:   # both culls assume the period's speed bound
        exact = exact & (top_speed <= speed + SPEED_MARGIN)
    s = s._replace(cull_misses=s.cull_misses + (~was_done & ~exact).astype(s.cull_misses.dtype),
                   boxes_scanned=s.boxes_scanned + jnp.where(was_done, 0, n_scanned).astype(s.boxes_scanned.dtype))
    if sub is not None:
        # the boxes out of reach, over the period's active ticks at once (no contact can start
        # on them: the clock of an episode that ended runs on; the period's contact boxes
        # then take their own state back)
        span = ((s.acc.active_ticks - ticks_before) * cfg.dt).astype(s.coll.clear_time.dtype)
        idle = _idle_collisions(s.coll, span)
        coll = idle._replace(failed=sub.failed,
                             **{f: getattr(idle, f).at[cidx].set(getattr(sub, f)) for f in _PER_BOX})
        s = s._replace(coll=coll)
    return s


def _result(cfg: SimConfig, course, s: LoopState) -> TrialResult:
    touches, moves, coll_failures = collisions.counts(s.coll)
    obs = get_backend(cfg.backend).observe(s.phys)
    fell = obs.fallen & ~obs.diverged
    # A fall is a failure (formats.md); a collision failure that ended the trial is already counted.
    failures = coll_failures + jnp.where(fell & (coll_failures == 0), 1, 0)
    f = lambda x: jnp.asarray(x, _float())
    n = jnp.maximum(s.acc.active_ticks, 1.0)
    ci = f(touches) + 3.0 * f(moves) + 9.0 * f(failures)
    return TrialResult(
        Ci=ci, Ct=f(touches), Cm=f(moves), failures=f(failures), completed=f(s.finished),
        Tc=jnp.where(s.finished, s.finish_time, jnp.nan), fell=f(fell), diverged=f(obs.diverged),
        intrusiveness=s.acc.intrusion / n, oscillation=s.acc.oscillation / n * cfg.control_hz,
        lean_effort=s.acc.lean_effort / n, lean_reversals_per_s=s.acc.lean_reversals / jnp.maximum(s.t, cfg.dt),
        alarm_fraction=s.acc.alarm_ticks / n, soft_penetration=s.acc.soft_penetration, progress=s.progress,
        route_length=route_length(course), min_clearance=s.acc.min_clearance, peak_speed=s.acc.peak_speed,
        lag=s.acc.lag, sim_time=s.t, cull_misses=s.cull_misses,
        # every period run holds at least one active tick, and all but the last scan_every
        boxes_scanned=s.boxes_scanned / jnp.maximum(jnp.ceil(s.acc.active_ticks / cfg.scan_every), 1.0))


class Trajectory(NamedTuple):
    """The robot sampled once per scan period (for figures)."""

    pos: Any     # (P, 2)
    vel: Any     # (P, 2)
    done: Any    # (P,)


def _trial(cfg: SimConfig, params: ControllerParams, mode, profile, course, temperature) -> _Trial:
    """What every scan period of the trial reads (:class:`_Trial`)."""
    form = loop_form(cfg, temperature)
    if not _is_number(temperature):       # a Python number stays static: one controller form traced
        temperature = jnp.asarray(temperature, form.dtype)
    profile = behaviour.in_mode(profile, mode)
    return _Trial(cfg, form, params, jnp.asarray(mode, jnp.int32), temperature, profile, course, _geometry(course),
                  rider_profile.tes_ranges(profile), rider_profile.rider_body(profile))


def _run(cfg: SimConfig, params: ControllerParams, mode, profile, course, key, temperature, record: bool):
    """The trial's loop: (the final :class:`LoopState`, a :class:`Trajectory` with ``record``, else None)."""
    trial = _trial(cfg, params, mode, profile, course, temperature)
    form = trial.form
    period = lambda st: _scan_period(trial, st)
    if cfg.remat:   # reverse mode recomputes each period's ticks from its carry (same values, less memory)
        period = jax.checkpoint(period)
    s0 = init_loop(cfg, params, profile, course, key)
    if record:
        def body_fn(s, _):
            s = period(s)
            obs = form.dynamics().observe(s.phys)
            return s, Trajectory(obs.pos, obs.vel, s.done)
        return jax.lax.scan(body_fn, s0, None, length=cfg.n_periods)
    if cfg.early_exit:
        def cond(c):
            i, s = c
            return (i < cfg.n_periods) & ~s.done
        _, s = jax.lax.while_loop(cond, lambda c: (c[0] + 1, period(c[1])), (jnp.int32(0), s0))
    else:
        s, _ = jax.lax.scan(lambda c, _: (period(c), None), s0, None, length=cfg.n_periods)
    return s, None


def final_state(cfg: SimConfig, params: ControllerParams, mode, profile, course, key, temperature=0.0) -> LoopState:
    """One trial's :class:`LoopState` when it is over (or at ``max_seconds``): what
    :func:`rollout`'s metrics are read from, for diagnostics that need more (the per-box
    collision classes: bench/contacts_by_place.py)."""
    return _run(cfg, params, mode, profile, course, key, temperature, False)[0]


def period_states(cfg: SimConfig, params: ControllerParams, mode, profile, course, key, temperature=0.0) -> LoopState:
    """One trial's :class:`LoopState` after each of its ``cfg.n_periods`` scan periods (each leaf
    with a leading period axis; a trial that is over stays as it ended), for diagnostics that
    compare two rollouts period by period (``pure_jax.bench.gradient_jumps``)."""
    trial = _trial(cfg, params, mode, profile, course, temperature)

    def body_fn(s, _):
        s = _scan_period(trial, s)
        return s, s
    return jax.lax.scan(body_fn, init_loop(cfg, params, profile, course, key), None, length=cfg.n_periods)[1]


def rollout(cfg: SimConfig, params: ControllerParams, mode, profile, course, key, temperature=0.0,
            record: bool = False):
    """One trial. Returns a :class:`TrialResult` (and a :class:`Trajectory` with ``record``)."""
    s, traj = _run(cfg, params, mode, profile, course, key, temperature, record)
    return (_result(cfg, course, s), traj) if record else _result(cfg, course, s)


def _vmapped(cfg, record, params, mode, profile, course, key, temperature):
    p_axes = jax.tree_util.tree_map(lambda x: 0 if jnp.ndim(x) > 0 else None, params)
    if _is_number(temperature):   # static: closed over, so the controller traces one form only
        fn = lambda p, m, pr, c, k: rollout(cfg, p, m, pr, c, k, temperature, record)
        return jax.vmap(fn, in_axes=(p_axes, 0, 0, 0, 0))(params, mode, profile, course, key)
    t_axis = 0 if jnp.ndim(temperature) > 0 else None
    fn = lambda p, m, pr, c, k, t: rollout(cfg, p, m, pr, c, k, t, record)
    return jax.vmap(fn, in_axes=(p_axes, 0, 0, 0, 0, t_axis))(params, mode, profile, course, key, temperature)


def batched_rollout(cfg: SimConfig, params: ControllerParams, mode, profile, course, key, temperature=0.0,
                    record: bool = False):
    """:func:`rollout` over a leading batch axis of every argument (params may be shared: leaves of shape ()).

    Called outside a trace with several local devices, each device runs its contiguous share
    of the batch (:func:`pure_jax.shard.over_devices`): the very program one device would run
    on that share, all at once. A trial's figures do not depend on which trials share its
    batch, so the results (numpy, on the host) are bit-identical to one device's. For the
    exact controller (a temperature of 0) that holds at any batch size: since its far strip
    sums are ``reductions.lane_sums``, 12 trials got the same figures alone and in
    batches of 24, 96, 512 and 840 (``python -m pure_jax.bench.batch_dependence``; as ``jnp.sum`` they
    rounded otherwise in batches of 512 and 840). The smooth controller's strip sums are
    ``jnp.sum``: its results are exact while the batch and its shares are both at most 96
    trials (the tuner's) or both 512 or more. Under a trace (inside another ``jit``) it is the
    one-device program on the whole batch.

    A Python-number ``temperature`` (the default 0.0) is compiled in: the controller then
    traces its exact form alone (an array traces both forms and selects, see papf).
    """
    if _is_number(temperature):
        run = lambda *a: _batched_static(cfg, *a, float(temperature), record)
        args = (params, mode, profile, course, key)
    else:
        run = lambda *a: _batched(cfg, *a, record)
        args = (params, mode, profile, course, key, temperature)
    outs = shard.over_devices(run, (), args)
    return outs[0] if len(outs) == 1 else shard.concat(outs)


@functools.partial(shard.jit, static_argnums=(0, 6, 7), compiler_options=loop_compiler_options)   # cfg, temperature, record
def _batched_static(cfg, params, mode, profile, course, key, temperature, record):
    return _vmapped(cfg, record, params, mode, profile, course, key, temperature)


@functools.partial(shard.jit, static_argnums=(0, 7), compiler_options=loop_compiler_options)   # cfg, record
def _batched(cfg, params, mode, profile, course, key, temperature, record):
    return _vmapped(cfg, record, params, mode, profile, course, key, jnp.asarray(temperature, _float()))
