"""The rider as a driver: route following, braking, delay, noise, torso control.

One rider, unbatched; ``jit``/``vmap``-able; smooth where it is natural (soft mins, soft
saturations) and finite always. Steps 1-3 and the heading point of step 6 are the rider's
decisions, :func:`plan`, made once per scan period in the closed loop (20 Hz, from what the
rider sees at its start); steps 4-6 act on the plan every control tick, :func:`tick`.
:func:`act` is both on one tick.

1. **Progress** along the route polyline: the nearest point of the part of the route
   between the last progress ``s`` and ``s + PROGRESS_WINDOW`` (monotone by construction;
   the last segment extends past the route's end so the rider rides on over the finish).
2. **Steering** along the route *rounded* at its corners (the rider's own line, planned
   once per trial as they walked the course, :func:`plan_corner_cuts`): each corner is an
   arc whose midpoint passes ``cut`` inside the vertex, cut = the room from the vertex to
   the inside corner less the robot's radius and ``CORNER_MARGIN`` (0.12 m), within
   [0.02, 0.08] m; radius ``rho = cut / (sec(theta / 2) - 1)``. The rider predicts where
   the robot will be after their correction takes effect, ``t_ant = reaction_delay +
   anticipation`` ahead (position ``pos + t_ant vel``, progress ``s + t_ant |v|``), and asks
   for the reference's tangent there plus a sideways correction toward the reference,
   ``-0.3 softsat(steering_gain * lateral_gain * e / 0.3)`` m/s for a predicted cross-track error
   ``e`` (a lead on the delayed lateral loop; without it the loop weaves by +-5 cm, the
   whole margin of a 0.60 m robot in a 0.70 m path). ``d`` is the unit direction of that
   wish; the robot is driven along it omnidirectionally (lean in the robot frame); the
   heading is handled in step 6.
3. **Speed**: ``v = softmin(preferred_speed, v_align, v_turn_i..., v_room_j..., v_obs)``
   (temperature 0.03 m/s). ``v_align = preferred_speed * relu(cos e_d)`` with ``e_d`` the
   angle between the robot's heading and ``d``: the rider drives forward, and waits for
   the robot to face the way before going on (no speed at 90 degrees off).
   Each corner i (rounded radius rho_i, its arc starting d_i ahead) allows
   ``sqrt(lat_accel rho_i + 2 decel (d_i - lookahead) / brake_judgement)`` (soft relu,
   ``lookahead = 0.15 m + preview |v|``); 0.2 m past the arc its limit lifts at
   4 (m/s)/m. The room along the route (distance to the nearest box less the robot's
   radius, planned at 128 route points, :func:`plan_room`) caps the speed at each tight
   spot j at ``room_j / room_time`` (at 0.09 s: 0.55 m/s with 5 cm each side), braked for in
   time the same way (with the node's speed assistance on, at ``room_j / (sc_room_fraction
   room_time)``: :func:`in_mode`). The nearest box ahead (inside a 0.2 m half-width strip along
   ``d``, up to 7 m; boxes beyond
   the next turn are the wall where the path turns and are left to the corner's limit) at
   distance D allows ``sqrt(2 decel (D - 0.4 m) / brake_judgement)``. brake_judgement < 1
   (braking distance under-estimated) brakes late. The rider looks for the box ahead at
   20 Hz in the closed loop and holds what they saw in between (``act``'s ``fresh``).
4. **Reaction delay**: the desired world velocity passes through a cascade of 4 first-order
   lags of ``reaction_delay / 4`` each (an Erlang delay whose mean is reaction_delay; a few
   numbers of state instead of a sample buffer, so reverse-mode rollouts stay small).
   The delayed value in the robot frame is the rider's ``intent``.
5. **Lean**: ``cmd = intent + w * feedback_gain * e_along``, with ``e_along`` the part of
   ``intent - vel_robot`` along the route's direction (sideways the rider steers by the
   plan's cross-track correction, not by a second loop on sideways velocity), per robot axis,
   ``w = 1 - compliance`` where the robot is slower than intended (a non-compliant rider
   leans harder, fighting the shared controller's counter-lean; a compliant one yields)
   and ``w = 1`` where it is faster (everyone leans back when going too fast); the split
   is a sigmoid of ``err * intent / (0.05 m/s)^2``. Desired lean =
   ``cmd / max_speed * lean_full`` where ``lean_full`` is the lean giving a full command
   under the rider's TES ranges (IMU and seat channels fused, static seat moment
   ``m g d sin(lean)``), soft-limited to 0.9 of half the ROM per axis. The torso torque
   is the torque that holds the current lean against the trunk model of the physics
   (``k lean - m g d sin(tilt + lean)``: passive stiffness k = 2 m g d, m = 0.58 weight,
   d = 0.25 height, see profile.trunk_model) plus a PD toward the desired lean
   (bandwidth torso_wn, total damping ratio 0.9 with the passive damping), plus
   Ornstein-Uhlenbeck noise (SD ``jitter`` Nm, 0.3 s), soft-saturated at the max moments
   (sagittal for pitch, frontal for roll): never above them. Sign convention (as in
   dynamics.plane): a positive torso torque pushes the lean (pitch forward, roll left)
   positive; seat moment = k lean + c lean_rate - torque.
6. **Heading**: the rider twists to face the route ahead, decisively, before and through
   turns: a heading point on the rounded route at ``s + 0.15 m + preview max(|v|, v_target) +
   heading_lead`` (beyond the lookahead at the speed the rider means to ride, so the twist starts
   before the corner and does not fade where the node slows the robot); with ``e`` the angle from the heading to it,
   ``az = softsat(yaw_gain * e - yaw_damping * yaw_rate)`` (the rate term: the rider eases the
   twist as the robot already turns, which damps the yaw loop), twist_deg = -az * (yaw
   range of that side), first-order lag ``0.5 reaction_delay + 0.1`` s. Positive twist =
   to the right (clockwise), see :mod:`pure_jax.rider.mapping`.

Calibration
-----------
The population constants (the trait bases of :mod:`pure_jax.rider.profile`, and
``anticipation``, ``heading_lead``, ``room_time``, ``lateral_gain``, ``yaw_damping`` and
``sc_room_fraction`` here, carried per rider in the profile) come from the calibration file
(:mod:`pure_jax.rider.calibration`), fitted to the published study by ``pure-jax
calibrate``; docs/calibration.md shows the fit. The constants in capitals below are the
model's structure (geometry, smoothing temperatures, sample counts), not fitted.
"""
from __future__ import annotations

from typing import Any, NamedTuple

import jax
import jax.numpy as jnp

from pure_jax import reductions
from pure_jax.params import LIVE_PARAMS
from pure_jax.rider.profile import RiderProfile, TesRanges, tes_ranges, torso_inertia, trunk_model
from pure_jax.world import route
from pure_jax.world.collisions import ROBOT_RADIUS, box_distance_trig
from pure_jax.world.scan import box_frames, ray_box_distances, slab_entry

PROGRESS_WINDOW = 0.5      # m of route searched ahead of the last progress per tick
CARROT_MIN = 0.15          # m, lookahead at standstill
ROOM_SAMPLES = 128         # route points the rider knows the room at
ROOM_CHUNKS = 8            # plan_room's loop over them (ROOM_SAMPLES / ROOM_CHUNKS points a pass)
CORNER_MARGIN = 0.12      # m the rider keeps from an inside corner when rounding it
CORNER_CUT_MIN, CORNER_CUT_MAX = 0.02, 0.08  # m: limits of how far inside the vertex the arc passes
CORNER_SPEED_SCALE = 1.0   # corner speed sqrt(scale * lat_accel * rho) on the rounded radius rho
LATERAL_MAX = 0.3          # m/s: the most sideways correction a rider asks for
CORNER_PASSED = 0.2        # m past a corner before its limit starts to lift
CORNER_RECOVERY = 4.0      # (m/s)/m: how fast the limit lifts afterwards
PERCEPTION_HALF_WIDTH = 0.2  # m, strip along the travel direction that counts as "ahead"
PERCEPTION_RANGE = 7.0     # m
STOP_MARGIN = 0.4          # m, robot radius 0.30 + 0.10 the rider wants to stop short by
APPROACH_CROSSOVER = 0.5   # gain x delay of the final approach to a stop
MAX_BACK_OFF = 0.1         # m/s, the most a rider backs away from a box they overshot
SPEED_SOFTMIN = 0.03       # m/s, temperature of the soft minimum of the speed limits
N_LAG = 4                  # stages of the reaction-delay cascade
NOISE_TAU = 0.3            # s, correlation time of the torso noise
FEEDBACK_SPLIT = 0.05      # m/s, smoothness of the slower/faster split of the speed feedback
TORSO_DAMPING = 0.9        # damping ratio of the torso under the rider's control (passive included)
LEAN_ROM_FRACTION = 0.9    # desired lean soft-limited to 0.9 of half the ROM
TWIST_LAG_DELAY = 0.5      # twist lag = 0.5 reaction_delay + 0.1 s
TWIST_LAG_EXTRA = 0.1      # s
ALIGN_COS = 0.0            # speed falls to 0 as the heading error to d reaches acos(ALIGN_COS) = 90 deg
DEFAULT_MAX_SPEED = LIVE_PARAMS["max_speed"].default
_TINY = 1e-9


class RiderState(NamedTuple):
    progress: Any       # () m of arc length along the route, monotone
    lag: Any            # (N_LAG, 2) world-frame desired velocity through the delay cascade
    noise: Any          # (2,) Nm, OU torso torque noise (pitch, roll)
    twist: Any          # () deg, current torso twist (positive right)
    intent: Any         # (2,) m/s robot frame: the delayed desired velocity (diagnostic)
    target_speed: Any   # () m/s: the undelayed speed the rider wants now (diagnostic)
    desired_lean: Any   # (2,) rad (pitch, roll) the torso is steered to (diagnostic)
    room_s: Any         # (ROOM_SAMPLES,) m arc length of the route points the room is known at
    room: Any           # (ROOM_SAMPLES,) m room beside the robot there (clearance less the radius)
    route: Any          # route.Route: the route polyline (planned once)
    corners: Any        # _Corners: its rounded corners (planned once, cut by plan_corner_cuts)
    seen_dist: Any      # () m: the box ahead at the last look (PERCEPTION_RANGE: nothing ahead)
    seen_origin: Any    # (2,) where the robot was then
    seen_dir: Any       # (2,) the unit direction looked along


class RiderAction(NamedTuple):
    torso_torque: Any   # (2,) Nm (pitch, roll), the rider's muscle torque on the torso
    twist_deg: Any      # () deg, torso twist (positive right / clockwise)


# ---------------------------------------------------------------- smooth helpers
def _norm(v):
    return jnp.sqrt(reductions.sum(v * v, axis=-1) + _TINY)


def _relu_s(x, scale=0.02):
    """Smooth max(x, 0): 0.5 (x + sqrt(x^2 + scale^2)) (no transcendental)."""
    return 0.5 * (x + jnp.sqrt(x * x + scale * scale))


def softsat(x):
    """Smooth saturation to (-1, 1): x / (1 + x^4)^(1/4), near-identity below ~0.5.

    The fourth root as two square roots: XLA:CPU computes ``power`` one element at a time
    (about 9 ns each in the closed loop's tick, three times a tick), a square root as a vector
    instruction; both are within an ulp or so of the root."""
    x = jnp.clip(x, -1e3, 1e3)  # no overflow of x^4
    return x / jnp.sqrt(jnp.sqrt(1.0 + x ** 4))


def _softmin(v, tau):
    # jax.nn.logsumexp's arithmetic (shift by the max, its gradient stopped). The sum is over
    # rows of 8 lanes (reductions.lane_sum): jnp.sum's YNNPACK reduce adds in an order that
    # depends on the batch size, and XLA's own reduce along the 136 limits ran one element at
    # a time
    x = -v / tau
    m = jax.lax.stop_gradient(jnp.max(x))
    m = jnp.where(jnp.isfinite(m), m, 0.0)
    return -tau * (m + jnp.log(reductions.lane_sum(reductions.lanes(jnp.exp(x - m), 0.0)[0])))


def _rot(yaw, v):
    """Rotates 2-vector v by angle yaw."""
    c, s = jnp.cos(yaw), jnp.sin(yaw)
    return jnp.stack([c * v[0] - s * v[1], s * v[0] + c * v[1]])


# ---------------------------------------------------------------- the rider's line
class _Corners(NamedTuple):
    """The rider's rounded corners, one per route vertex between two valid segments, (S-1,)."""
    vertex_s: Any    # arc length of the vertex along the polyline
    half: Any        # half length of the rounded part (tangent length t), 0 where no corner
    radius: Any      # arc radius (large for a slight bend)
    angle: Any       # signed turn angle (rad, positive = left)
    start: Any       # (S-1, 2) arc start point (on the incoming segment, t before the vertex)
    centre: Any      # (S-1, 2) arc centre
    d0: Any          # (S-1, 2) incoming direction


def _corners(r: route.Route, cut) -> _Corners:
    """Each corner rounded by an arc whose midpoint lies ``cut`` (S-1,) inside the vertex.

    A rider in a narrow path does not ride the polyline's sharp corner: they round it,
    cutting in by the room the path leaves (:func:`plan_corner_cuts`). The cut gives the
    radius per turn angle theta: ``rho = cut / (sec(theta / 2) - 1)``; the arc is limited
    to 0.45 of either segment.
    """
    d0, d1 = r.dir[:-1], r.dir[1:]
    ok = r.valid[:-1] & r.valid[1:]
    cos = jnp.clip(reductions.sum(d0 * d1, axis=-1), -1.0, 1.0)
    sin = d0[:, 0] * d1[:, 1] - d0[:, 1] * d1[:, 0]
    theta = jnp.arctan2(jnp.abs(sin), cos)
    half_theta = 0.5 * theta
    tan_h = jnp.tan(jnp.minimum(half_theta, 1.4))
    sec_m1 = 1.0 / jnp.cos(jnp.minimum(half_theta, 1.4)) - 1.0
    rho = cut / jnp.maximum(sec_m1, 1e-6)
    seg_len = r.cum[1:] - r.cum[:-1]
    t_max = 0.45 * jnp.minimum(seg_len[:-1], seg_len[1:])
    t = jnp.where(ok & (theta > 1e-3), jnp.minimum(rho * tan_h, t_max), 0.0)
    rho = t / jnp.maximum(tan_h, 1e-6)
    sign = jnp.where(sin >= 0.0, 1.0, -1.0)
    vertex = r.a[1:]
    start = vertex - d0 * t[:, None]
    n0 = sign[:, None] * jnp.stack([-d0[:, 1], d0[:, 0]], -1)
    centre = start + rho[:, None] * n0
    return _Corners(r.cum[1:-1], t, jnp.where(t > 0, rho, 1e3), sign * theta, start, centre, d0)


def plan_corner_cuts(course):
    """How far the rider cuts each corner (S-1,) m: the room from the vertex to the nearest
    box along the inside bisector, less the robot's radius and ``CORNER_MARGIN``, within
    [``CORNER_CUT_MIN``, ``CORNER_CUT_MAX``] (riders walk the course before they ride it:
    a wider path is taken on a wider arc, a tight one close to its centre line).

    The inner corner of a 0.70 m path's 90 degree turn is 0.495 m from the vertex: cut
    0.495 - 0.30 - 0.12 = 0.075 m, radius 0.18 m; a 0.80 m path's: 0.146 m, radius 0.35 m.
    """
    r = route.from_course(course)
    w = r.dir[1:] - r.dir[:-1]
    w = w / jnp.maximum(_norm(w), 1e-6)[:, None]
    room = jax.vmap(lambda v, u: jnp.min(ray_box_distances(course, v, u[None])))(r.a[1:], w)
    room = jnp.where(jnp.isfinite(room), room, 1e3)
    return jnp.clip(room - ROBOT_RADIUS - CORNER_MARGIN, CORNER_CUT_MIN, CORNER_CUT_MAX).astype(jnp.float32)


def plan_room(course):
    """The room along the route (planned once, as the rider walked the course): at
    ``ROOM_SAMPLES`` evenly spaced route points, the distance to the nearest box less the
    robot's radius. Returns (arc lengths, room), each (ROOM_SAMPLES,)."""
    r = route.from_course(course)
    s = jnp.linspace(0.0, r.cum[-1], ROOM_SAMPLES)
    pts = jax.vmap(lambda si: route.point_at(r, si)[0])(s)
    # the boxes' cos and sin once, then the points a chunk at a time: in one pass over every
    # point XLA:CPU fuses the cos and sin into the distances and computes them again for each
    # point (128 times; 28 ms of a 1 s rollout at batch 512); a loop keeps them apart
    c, sn = jnp.cos(course.box_yaw), jnp.sin(course.box_yaw)
    nearest = lambda p: jnp.min(box_distance_trig(course.box_center, course.box_half, c, sn, course.box_mask, p)[0])
    dist = jax.lax.map(jax.vmap(nearest), pts.reshape(ROOM_CHUNKS, -1, 2)).reshape(-1)
    return s.astype(jnp.float32), (dist - ROBOT_RADIUS).astype(jnp.float32)


def in_mode(profile: RiderProfile, mode) -> RiderProfile:
    """The rider as they ride in controller ``mode`` (onboard.md): with the node's speed
    assistance on (modes 2 and 3) they keep ``sc_room_fraction`` of their room time, and pass
    a tight spot that much faster (riders leave part of their distance keeping to an
    assistance they trust, as drivers do with driver assistance: the study's riders rode as
    fast with shared control as without it, and touched less); in modes 0 and 1 (no
    assistance) the rider is unchanged."""
    assisted = jnp.asarray(mode, jnp.int32) >= 2
    return profile._replace(room_time=profile.room_time * jnp.where(assisted, profile.sc_room_fraction, 1.0))


def _room_limits(rs, s, profile):
    """Speed allowed now by the tight spots ahead (ROOM_SAMPLES,): the rider passes a spot
    with ``room`` m beside the robot at ``room / room_time`` (at most, braking for it in
    time); spots more than a robot radius behind no longer count."""
    v_room = jnp.maximum(rs.room, 0.0) / profile.room_time
    ahead = rs.room_s - s
    v = jnp.sqrt(v_room ** 2 + 2.0 * profile.decel * _relu_s(ahead) / profile.brake_judgement)
    return jnp.where(ahead > -ROBOT_RADIUS, v, 10.0)


def _reference(r: route.Route, k: _Corners, s):
    """The rider's reference point and unit tangent at polyline arc length ``s``: the
    polyline, with each corner's stretch [vertex - t, vertex + t] mapped onto its arc."""
    p, tangent = route.point_at(r, s)
    delta = s - k.vertex_s
    inside = jnp.abs(delta) < k.half
    i = jnp.argmin(jnp.where(inside, jnp.abs(delta) - k.half, jnp.inf))
    on_arc = inside[i]
    u = (delta[i] + k.half[i]) / jnp.maximum(2.0 * k.half[i], 1e-6)
    phi = u * k.angle[i]
    c, sn = jnp.cos(phi), jnp.sin(phi)
    rel = k.start[i] - k.centre[i]
    p_arc = k.centre[i] + jnp.stack([c * rel[0] - sn * rel[1], sn * rel[0] + c * rel[1]])
    t_arc = jnp.stack([c * k.d0[i, 0] - sn * k.d0[i, 1], sn * k.d0[i, 0] + c * k.d0[i, 1]])
    return jnp.where(on_arc, p_arc, p), jnp.where(on_arc, t_arc, tangent)


def _corner_limits(r: route.Route, k: _Corners, s, lead, profile):
    """Speed allowed now by each corner of the route (m/s), (S-1,).

    The rider wants to be at the corner's speed ``sqrt(lat_accel * rho)`` (its rounded
    radius) when the arc starts, ``lead`` (m) ahead of where they are now; 0.2 m past the
    corner the limit lifts at 4 (m/s)/m.
    """
    vc2 = profile.lat_accel * CORNER_SPEED_SCALE * k.radius
    dist = k.vertex_s - k.half - s
    v = (jnp.sqrt(vc2 + 2.0 * profile.decel * _relu_s(dist - lead) / profile.brake_judgement)
         + CORNER_RECOVERY * _relu_s(s - k.vertex_s - k.half - CORNER_PASSED))
    return jnp.where(k.half > 0, v, 10.0)


def _box_ahead(course, pos, d):
    """Distance along unit ``d`` to the nearest box in the strip |lateral| <= w (7 m if none).

    The scan's slab test (:func:`pure_jax.world.scan.slab_entry`) of the ray from ``pos``
    against each box grown, in its own axes, by the strip's half-width (the bounding box of
    box + strip cross-section); 0 when inside.

    Perception rate (a modelling choice): a rider perceives at tens of Hz, not at the
    node's 200 Hz; see :func:`act` (``fresh``) for what is held between looks.
    """
    w = PERCEPTION_HALF_WIDTH
    cb, sb, ox, oy = box_frames(course, pos)
    # the ray's direction in each box's axes; the strip's cross-section (-dl_y, dl_x) grows the box
    lx, ly = d[0] * cb + d[1] * sb, d[1] * cb - d[0] * sb
    half = course.box_half
    dist = slab_entry(d[0], d[1], cb, sb, ox, oy, half[:, 0] + w * jnp.abs(ly), half[:, 1] + w * jnp.abs(lx),
                      course.box_mask, PERCEPTION_RANGE)
    return jnp.min(dist, initial=PERCEPTION_RANGE)   # a hit beyond the range counts as none


# ---------------------------------------------------------------- the rider
def full_lean(profile: RiderProfile, ranges: TesRanges):
    """Lean (rad) that gives a full command under ``ranges`` (both channels, linearised)."""
    _, _, mgd = torso_inertia(profile)
    lean_imu = jnp.deg2rad(jnp.maximum(ranges.imu_deg, 0.1))
    lean_fss = jnp.arcsin(jnp.clip(ranges.fss_Nm / mgd, 1e-3, 0.99))
    f = ranges.cmd_fuse
    return 1.0 / ((1.0 - f) / lean_imu + f / lean_fss)


def init_rider(profile: RiderProfile, course) -> RiderState:
    """At rest at the course start, progress = the start's projection onto the route."""
    r = route.from_course(course)
    start = jnp.asarray(course.start, jnp.float32)[:2]
    s0 = route.project(r, start, jnp.float32(0.0), route.length(r) + 1e3)
    z2 = jnp.zeros(2, jnp.float32)
    room_s, room = plan_room(course)
    cut = plan_corner_cuts(course)
    return RiderState(progress=jnp.asarray(s0, jnp.float32), lag=jnp.zeros((N_LAG, 2), jnp.float32),
                      noise=z2, twist=jnp.float32(0.0), intent=z2, target_speed=jnp.float32(0.0),
                      desired_lean=z2, room_s=room_s, room=room, route=r, corners=_corners(r, cut),
                      seen_dist=jnp.float32(PERCEPTION_RANGE), seen_origin=z2, seen_dir=z2)


class Plan(NamedTuple):
    """What the rider decides once per look (:func:`plan`) and acts on every tick (:func:`tick`)."""

    desired_world: Any  # (2,) m/s world frame: the undelayed velocity the rider wants
    along: Any          # (2,) unit world direction of the route there: the speed the rider feels for
    heading_dir: Any    # (2,) unit world direction the rider wants the robot to face
    lean_gain: Any      # (2,) rad of desired lean per m/s of command (full lean / max_speed)
    lean_max: Any       # (2,) rad: the desired lean's soft limit (LEAN_ROM_FRACTION of half the ROM)
    kp: Any             # Nm/rad: torso PD toward the desired lean
    kd: Any             # Nm s/rad
    stiffness: Any      # Nm/rad: the trunk model's passive stiffness (held against)
    topple: Any         # Nm: m g d of the torso
    max_moment: Any     # (2,) Nm (sagittal, frontal): the torque's soft limit
    yaw_ranges: Any     # (2,) deg: the TES twist ranges (left, right)


def plan(profile: RiderProfile, rs: RiderState, obs, course, max_speed=DEFAULT_MAX_SPEED,
         ranges: TesRanges | None = None, look=None):
    """The rider's decisions (steps 1-3 and 6's heading point): (new RiderState, :class:`Plan`).

    ``look``: None or True, the rider looks for the box ahead (:func:`_box_ahead`); False,
    they hold what they saw, less the distance travelled along the direction they looked
    since (clipped to [0, 7 m]; nothing ahead stays nothing ahead); a traced bool (not
    batched in a vmap) chooses between the two with a ``lax.cond``.
    The closed loop plans once per scan period (20 Hz; a rider perceives and decides at tens
    of Hz, not at the node's 200 Hz) and acts on the plan every tick (:func:`tick`).
    """
    if ranges is None:
        ranges = tes_ranges(profile)
    pos = jnp.asarray(obs.pos, jnp.float32)
    yaw = jnp.asarray(obs.yaw, jnp.float32)
    vel = jnp.asarray(obs.vel, jnp.float32)
    speed = _norm(vel)

    # 1-2. progress and steering: follow the rounded route's tangent, correcting sideways
    r, corners = rs.route, rs.corners
    s = jnp.maximum(route.project(r, pos, rs.progress, rs.progress + PROGRESS_WINDOW), rs.progress)
    lookahead = CARROT_MIN + profile.preview * speed
    # anticipation: the rider steers from where the robot will be once the correction
    # takes effect (pos + vel * t_ant, at progress s + speed * t_ant), a lead that damps
    # the delayed lateral loop
    t_ant = profile.reaction_delay + profile.anticipation
    s_ant = s + t_ant * speed
    ref, tangent = _reference(r, corners, s_ant)
    normal = jnp.stack([-tangent[1], tangent[0]])
    cross = reductions.sum((pos + t_ant * vel - ref) * normal)
    v_lat = -LATERAL_MAX * softsat(profile.steering_gain * profile.lateral_gain * cross / LATERAL_MAX)
    dvec = profile.preferred_speed * tangent + v_lat * normal
    d = dvec / _norm(dvec)

    # 3. speed
    v_turn = _corner_limits(r, corners, s, lookahead, profile)

    def looked():
        return tuple(jnp.asarray(x, jnp.float32) for x in (_box_ahead(course, pos, d), pos, d))

    def held():
        gone = jnp.clip(rs.seen_dist - reductions.sum((pos - rs.seen_origin) * rs.seen_dir), 0.0, PERCEPTION_RANGE)
        seen = jnp.where(rs.seen_dist >= PERCEPTION_RANGE, PERCEPTION_RANGE, gone)
        return tuple(jnp.asarray(x, jnp.float32) for x in (seen, rs.seen_origin, rs.seen_dir))

    if look is None or isinstance(look, bool):   # known now: no cond traced
        seen, seen_origin, seen_dir = looked() if look in (None, True) else held()
    else:
        seen, seen_origin, seen_dir = jax.lax.cond(look, looked, held)
    gap = seen - STOP_MARGIN
    # boxes beyond the next turn are the wall where the path turns, not something in the
    # way: the corner's own speed limit handles them (else a rider held up at a corner
    # brakes for the outer wall and never goes round)
    next_turn = jnp.min(jnp.where((corners.half > 0) & (corners.vertex_s > s), corners.vertex_s - s, 1e3))
    gap = jnp.where(gap + STOP_MARGIN > next_turn + PERCEPTION_HALF_WIDTH, PERCEPTION_RANGE, gap)
    # signed smooth sqrt: ~sqrt(2 a gap / bj) ahead of the stop point, negative (back off) past it
    # near the stop point the approach gain is APPROACH_CROSSOVER / reaction_delay (a rider
    # adapts the gain to the delay, as in the crossover model), so the stop does not ring
    k2 = 2.0 * profile.decel / profile.brake_judgement
    eps = jnp.clip(k2 * (profile.reaction_delay / APPROACH_CROSSOVER) ** 2, 0.01, 1.0)
    v_obs = jnp.sqrt(k2) * gap / jnp.sqrt(jnp.abs(gap) + eps)
    # facing: the rider drives along the robot's heading, slowing while it still points away
    align = reductions.sum(jnp.stack([jnp.cos(yaw), jnp.sin(yaw)]) * d)
    v_align = profile.preferred_speed * _relu_s((align - ALIGN_COS) / (1.0 - ALIGN_COS), 0.05)
    limits = jnp.concatenate([jnp.stack([profile.preferred_speed, v_obs, v_align]), v_turn,
                              _room_limits(rs, s, profile)])
    v_target = _relu_s(_softmin(limits, SPEED_SOFTMIN) + MAX_BACK_OFF) - MAX_BACK_OFF
    desired_world = v_target * tangent + v_lat * normal

    # 6. heading: face the route ahead, a point beyond the lookahead at the speed the rider
    # means to ride (not the speed the node has slowed them to: else the point collapses
    # onto the robot where shared control slows it at a corner, and the robot stops turning)
    heading_speed = jnp.maximum(speed, v_target)
    carrot_h, _ = _reference(r, corners, s + CARROT_MIN + profile.preview * heading_speed + profile.heading_lead)
    hv = carrot_h - pos
    heading_dir = hv / _norm(hv)

    # the torso's control constants (the rider's own body, the TES ranges in use)
    tm = trunk_model(profile)
    rom_half = jnp.deg2rad(0.5 * jnp.stack([profile.rom_sagittal_deg, profile.rom_frontal_deg]))
    pl = Plan(desired_world=desired_world, along=tangent, heading_dir=heading_dir,
              lean_gain=full_lean(profile, ranges) / jnp.asarray(max_speed, jnp.float32) * jnp.ones(2),
              lean_max=LEAN_ROM_FRACTION * rom_half,
              kp=tm.inertia * profile.torso_wn ** 2,
              kd=jnp.maximum(2.0 * TORSO_DAMPING * tm.inertia * profile.torso_wn - tm.damping, 0.0),
              stiffness=tm.stiffness, topple=tm.topple,
              max_moment=jnp.stack([profile.moment_sagittal_Nm, profile.moment_frontal_Nm]),
              yaw_ranges=jnp.stack([ranges.yaw_left_deg, ranges.yaw_right_deg]))
    new = rs._replace(progress=s, target_speed=v_target, seen_dist=seen, seen_origin=seen_origin,
                      seen_dir=seen_dir)
    return new, pl


def tick(profile: RiderProfile, rs: RiderState, pl: Plan, obs, draw, dt):
    """One control tick of the rider acting on ``pl`` (steps 4-6): (new RiderState, RiderAction).

    ``draw``: (2,) standard normal numbers for the torso noise of this tick.
    """
    dt = jnp.asarray(dt, jnp.float32)
    yaw = jnp.asarray(obs.yaw, jnp.float32)

    # 4. reaction delay (Erlang cascade)
    alpha = 1.0 - jnp.exp(-dt * N_LAG / jnp.maximum(profile.reaction_delay, 1e-3))
    stages, prev = [], pl.desired_world
    for k in range(N_LAG):
        prev = rs.lag[k] + alpha * (prev - rs.lag[k])
        stages.append(prev)
    lag = jnp.stack(stages)
    intent = _rot(-yaw, lag[-1])

    # 5. lean and torso torque
    vel_robot = jnp.asarray(obs.vel_robot, jnp.float32)
    # the rider's speed feedback acts along the route: sideways they steer by where the robot
    # goes (the plan's cross-track correction), not by a second loop on sideways velocity,
    # which with the node's lateral cascade made the lean loop weave (docs/calibration.md)
    along = _rot(-yaw, pl.along)
    err = reductions.sum((intent - vel_robot) * along) * along
    # slower than intended (err along intent): only the non-compliant share leans harder;
    # faster than intended: every rider corrects (smooth split, 0.05 m/s scale)
    slower = jax.nn.sigmoid(err * intent / FEEDBACK_SPLIT ** 2)
    cmd = intent + (1.0 - profile.compliance * slower) * profile.feedback_gain * err
    lean_d = pl.lean_max * softsat(cmd * pl.lean_gain / pl.lean_max)

    a_n = jnp.exp(-dt / NOISE_TAU)
    noise = a_n * rs.noise + profile.jitter * jnp.sqrt(1.0 - a_n * a_n) * jnp.asarray(draw, jnp.float32)

    torso = jnp.asarray(obs.torso, jnp.float32)
    torso_rate = jnp.asarray(obs.torso_rate, jnp.float32)
    tilt = jnp.asarray(obs.tilt, jnp.float32)
    hold = pl.stiffness * torso - pl.topple * jnp.sin(tilt + torso)   # holds the current lean
    tau = hold + pl.kp * (lean_d - torso) - pl.kd * torso_rate + noise
    tau = pl.max_moment * softsat(tau / pl.max_moment)

    # 6. heading: twist toward the planned heading, easing off as the robot already turns
    h = jnp.stack([jnp.cos(yaw), jnp.sin(yaw)])
    hd = pl.heading_dir
    e = jnp.arctan2(h[0] * hd[1] - h[1] * hd[0], reductions.sum(h * hd))
    az = softsat(profile.yaw_gain * e - profile.yaw_damping * jnp.asarray(obs.yaw_rate, jnp.float32))
    twist_target = -az * jnp.where(az > 0, pl.yaw_ranges[0], pl.yaw_ranges[1])
    beta = 1.0 - jnp.exp(-dt / (TWIST_LAG_DELAY * profile.reaction_delay + TWIST_LAG_EXTRA))
    twist = rs.twist + beta * (twist_target - rs.twist)

    new = rs._replace(lag=lag, noise=noise, twist=twist, intent=intent, desired_lean=lean_d)
    return new, RiderAction(torso_torque=tau, twist_deg=twist)


def act(profile: RiderProfile, rs: RiderState, obs, course, key, dt,
        max_speed=DEFAULT_MAX_SPEED, ranges: TesRanges | None = None, fresh=None):
    """One control tick of the rider that plans on this very tick: :func:`plan` then :func:`tick`.

    ``max_speed`` (m/s) is the node's max_speed the rider learned the lean scale under
    (default the node's 1.0); ``ranges`` the TES ranges in use (default tes_ranges(profile)).
    ``fresh``: :func:`plan`'s ``look`` (None: look every tick). The torso noise is drawn
    from ``key``. The closed loop (pure_jax.sim) plans once per scan period instead.
    """
    rs, pl = plan(profile, rs, obs, course, max_speed, ranges, look=fresh)
    k_noise, _ = jax.random.split(key)
    return tick(profile, rs, pl, obs, jax.random.normal(k_noise, (2,)), dt)
