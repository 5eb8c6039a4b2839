"""Contact between the robot and the boxes, and the study's collision accounting.

Footprint: a disc of radius ``ROBOT_RADIUS`` = 0.30 m about the robot centre ``pos``.

Contact force (:func:`contact`)
-------------------------------
Per box, ``depth = max(R - sd, 0)`` with ``sd`` the signed distance from the centre to the
oriented rectangle, along the box's outward normal ``n`` at the nearest point. The box pushes
with ``f = max(K depth + C ramp(depth) v_in, 0)`` along ``n`` (only pushing, never pulling),
``v_in = -vel . n`` the approach speed and ``ramp = min(depth / 5 mm, 1)`` (the damper
engages over the first 5 mm, so the force starts from 0 at first touch). K = 1e5 N/m,
C = 3000 N s/m: for a ~90 kg robot with rider the contact's natural frequency is
33 rad/s (omega * dt = 0.17 at the 200 Hz control period, well inside what explicit
integration handles) with damping ratio ~0.5 (C dt / m = 0.17); arriving at 1.2 m/s it stops
within 1.2 / 33 = 3.6 cm (2.0 cm with the damping; it rebounds at ~0.3 of its speed), and a
lean pushing with 500 N holds 5 mm into the box. The boxes stay where they are: a "moved" box is bookkeeping, not geometry.

Collision classes (:func:`update_collisions`)
---------------------------------------------
A contact episode with a box starts when the disc first overlaps it (depth > 0) and ends when
the disc has stayed clear of it for ``T_SEPARATE`` = 0.2 s (so a bounce of a few ms inside
one collision is not a second collision). Only a box's FIRST episode is classified; every
later one counts nothing. During the first episode the class can only rise:

- touch (1): any contact that stays below every "move" threshold: light, slow, short.
- move (2), the box is knocked or shoved out of place, when any of
  - approach speed ``v_in`` >= ``V_MOVE`` = 0.25 m/s (an empty cardboard box of ~1-2 kg hit by
    a 90 kg robot at a quarter metre per second is knocked away; slower drifts into a wall,
    what a rider correcting late produces, only graze it),
  - penetration >= ``D_MOVE`` = 10 mm (the disc is 1 cm into where the face was: with the
    stiffness above that is ~1000 N held, or an impact at ~0.55 m/s),
  - pushing time >= ``T_MOVE`` = 0.5 s, where pushing means a normal force above
    ``F_PUSH`` = 100 N (ten times what slides a 2 kg box on a floor, mu ~ 0.5): a sustained push or
    a firm scrape along the box displaces it, a brush with a few tens of newtons does not.
- failure (3), a disruption that stops the course (the wall knocked down or the robot stuck
  pushing into it), when any of
  - approach speed >= ``V_FAIL`` = 0.8 m/s (ramming the wall near full study speed),
  - penetration >= ``D_FAIL`` = 30 mm (~3000 N: beyond any impact up to 1.2 m/s, which stops
    within 2 cm; a guard against driving through a wall),
  - pushing time >= ``T_FAIL`` = 2.0 s (riding into the wall for two seconds).

``cs.failed`` is latched when any box reaches failure: the trial ends there.
``ci(cs) = touches + 3 moves + 9 failures``.

For gradients, :func:`soft_penetration` is a smooth penalty (a softplus of the penetration
with a 1 cm length scale) and :func:`soft_counts` a smooth relaxation of the class counts.
Everything here is unbatched, branch-free and jit/vmap-able.
"""
from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp

from pure_jax import reductions

ROBOT_RADIUS = 0.30

CONTACT_STIFFNESS = 1.0e5     # N/m
CONTACT_DAMPING = 3.0e3       # N s/m
DAMPING_RAMP = 0.005          # m

T_SEPARATE = 0.2              # s clear of a box that ends a contact episode
F_PUSH = 100.0                # N, normal force that counts as pushing
V_MOVE, D_MOVE, T_MOVE = 0.25, 0.010, 0.5
V_FAIL, D_FAIL, T_FAIL = 0.8, 0.030, 2.0

NONE, TOUCH, MOVE, FAILURE = 0, 1, 2, 3
_FAR = 1.0e3


class CollisionState(NamedTuple):
    """Per box (B,): the class of its first contact and that episode's running figures."""
    klass: jax.Array       # (B,) int32: 0 none yet, 1 touch, 2 move, 3 failure (first episode only)
    in_contact: jax.Array  # (B,) bool: the disc overlaps the box now
    closed: jax.Array      # (B,) bool: the first episode is over (later contacts count nothing)
    clear_time: jax.Array  # (B,) s since the disc last overlapped the box (first episode)
    peak_depth: jax.Array  # (B,) m, first episode
    peak_speed: jax.Array  # (B,) m/s approach speed, first episode
    push_time: jax.Array   # (B,) s with normal force > F_PUSH, first episode
    failed: jax.Array      # () bool, latched


def init_collisions(course) -> CollisionState:
    b = course.box_mask.shape[-1]
    z = jnp.zeros(b, jnp.float32)
    f = jnp.zeros(b, bool)
    return CollisionState(klass=jnp.zeros(b, jnp.int32), in_contact=f, closed=f, clear_time=z,
                          peak_depth=z, peak_speed=z, push_time=z, failed=jnp.zeros((), bool))


def box_distance(course, pos):
    """(signed distance (B,) from ``pos`` to each box, negative inside; unit outward normals
    (B, 2) in the world frame at the nearest point). Masked boxes: distance 1000 m."""
    return box_distance_trig(course.box_center, course.box_half, jnp.cos(course.box_yaw), jnp.sin(course.box_yaw),
                             course.box_mask, pos)


def box_distance_trig(center, half, c, s, mask, pos):
    """:func:`box_distance` from the boxes' centres, half sizes, cos and sin of their yaw and
    mask (the closed loop computes the trigonometry once per rollout)."""
    sd, nx, ny = box_distance_xy(center, half, c, s, mask, pos)
    return sd, jnp.stack([nx, ny], -1)


def box_distance_xy(center, half, c, s, mask, pos):
    """:func:`box_distance_trig` with the normals as their x and y components (B,) each: the
    closed loop's form. A (B, 2) normal and its product with the velocity cost a layout copy a
    tick under forward mode (the stack sets the 5 tangents inside it): without them the forward
    gradient ran 14 % faster and the loop 4 % (``python -m pure_jax.bench.ab``)."""
    pos = jnp.asarray(pos, jnp.float32)
    rx = pos[0] - center[:, 0]
    ry = pos[1] - center[:, 1]
    px = c * rx + s * ry
    py = -s * rx + c * ry
    hx, hy = half[:, 0], half[:, 1]
    sx, sy = jnp.where(px >= 0, 1.0, -1.0), jnp.where(py >= 0, 1.0, -1.0)
    qx, qy = jnp.abs(px) - hx, jnp.abs(py) - hy
    ox, oy = jnp.maximum(qx, 0.0), jnp.maximum(qy, 0.0)
    o2 = ox * ox + oy * oy
    outside = o2 > 0
    on = jnp.sqrt(jnp.where(outside, o2, 1.0))          # safe norm: no NaN in value or gradient
    inside_d = jnp.minimum(jnp.maximum(qx, qy), 0.0)
    sd = jnp.where(outside, on, inside_d)
    x_face = qx >= qy
    nlx = jnp.where(outside, sx * ox / on, jnp.where(x_face, sx, 0.0))
    nly = jnp.where(outside, sy * oy / on, jnp.where(x_face, 0.0, sy))
    sd = jnp.where(mask, sd, _FAR)
    return sd, c * nlx - s * nly, s * nlx + c * nly


def _contact_terms(course, pos, vel):
    sd, n = box_distance(course, pos)
    return contact_terms_from(sd, n, course.box_mask, vel)


def contact_terms_from(sd, n, mask, vel):
    """(depth, n, v_in, fn) per box from the signed distances and normals of :func:`box_distance`."""
    depth, v_in, fn = contact_terms_xy(sd, n[:, 0], n[:, 1], mask, vel)
    return depth, n, v_in, fn


def contact_terms_xy(sd, nx, ny, mask, vel):
    """(depth, v_in, fn) per box from :func:`box_distance_xy`."""
    depth = jnp.where(mask, jnp.maximum(ROBOT_RADIUS - sd, 0.0), 0.0)
    vel = jnp.asarray(vel, jnp.float32)
    v_in = -(nx * vel[0] + ny * vel[1])                              # approach speed (B,)
    ramp = jnp.minimum(depth / DAMPING_RAMP, 1.0)
    fn = jnp.where(depth > 0, jnp.maximum(CONTACT_STIFFNESS * depth + CONTACT_DAMPING * ramp * v_in, 0.0), 0.0)
    return depth, v_in, fn


def contact(course, pos, vel):
    """(force (2,) N in the world frame that the boxes exert on the robot, depth (B,) m)."""
    depth, n, _, fn = _contact_terms(course, pos, vel)
    return reductions.sum(fn[:, None] * n, axis=0), depth


def classify(peak_depth, peak_speed, push_time):
    """Class (int32) of a contact from its peak penetration, approach speed and pushing time."""
    fail = (peak_speed >= V_FAIL) | (peak_depth >= D_FAIL) | (push_time >= T_FAIL)
    move = (peak_speed >= V_MOVE) | (peak_depth >= D_MOVE) | (push_time >= T_MOVE)
    return jnp.where(fail, FAILURE, jnp.where(move, MOVE, TOUCH)).astype(jnp.int32)


def update_collisions(cs: CollisionState, course, pos, vel, dt) -> CollisionState:
    """Advances the accounting by one step of ``dt`` s at robot centre ``pos`` and velocity ``vel``."""
    depth, _, v_in, fn = _contact_terms(course, pos, vel)
    return update_from_terms(cs, depth, v_in, fn, dt)


def update_from_terms(cs: CollisionState, depth, v_in, fn, dt) -> CollisionState:
    """:func:`update_collisions` from the contact terms of :func:`contact_terms_from`."""
    touching = depth > 0
    started = cs.klass > NONE
    active = touching & ~cs.closed                      # inside the first episode (or starting it)
    peak_depth = jnp.where(active, jnp.maximum(cs.peak_depth, depth), cs.peak_depth)
    peak_speed = jnp.where(active, jnp.maximum(cs.peak_speed, v_in), cs.peak_speed)
    push_time = jnp.where(active & (fn > F_PUSH), cs.push_time + dt, cs.push_time)
    klass = jnp.where(active, jnp.maximum(cs.klass, classify(peak_depth, peak_speed, push_time)), cs.klass)
    clear_time = jnp.where(touching, 0.0, jnp.where(started, cs.clear_time + dt, 0.0))
    closed = cs.closed | (started & ~touching & (clear_time >= T_SEPARATE))
    failed = cs.failed | jnp.any(klass == FAILURE)
    return CollisionState(klass=klass, in_contact=touching, closed=closed, clear_time=clear_time,
                          peak_depth=peak_depth, peak_speed=peak_speed, push_time=push_time, failed=failed)


def counts(cs: CollisionState):
    """(touches, moves, failures) as int32 scalars."""
    k = cs.klass
    return (jnp.sum(k == TOUCH).astype(jnp.int32), jnp.sum(k == MOVE).astype(jnp.int32),
            jnp.sum(k == FAILURE).astype(jnp.int32))


def ci(cs: CollisionState):
    """Collision index: touches + 3 moves + 9 failures (int32)."""
    t, m, f = counts(cs)
    return t + 3 * m + 9 * f


def crossed_finish(course, prev_pos, pos):
    """True when the step from ``prev_pos`` to ``pos`` crosses (or reaches) the finish segment."""
    f0, f1 = course.finish[0], course.finish[1]
    p0, p1 = jnp.asarray(prev_pos, jnp.float32), jnp.asarray(pos, jnp.float32)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    d1, d2 = cross(f0, f1, p0), cross(f0, f1, p1)
    d3, d4 = cross(p0, p1, f0), cross(p0, p1, f1)
    return (d1 * d2 <= 0) & (d3 * d4 <= 0) & ~((d1 == 0) & (d2 == 0))


def soft_penetration(course, pos, scale: float = 0.01):
    """Smooth penalty (m): sum over boxes of scale * softplus((R - sd) / scale); ~ the penetration
    depth when in contact, decaying to 0 within a few cm outside. Masked boxes add nothing."""
    sd, _ = box_distance(course, pos)
    return soft_penetration_from(sd, course.box_mask, scale)


def soft_penetration_from(sd, mask, scale: float = 0.01):
    """:func:`soft_penetration` from the signed distances of :func:`box_distance`."""
    pen = scale * jax.nn.softplus((ROBOT_RADIUS - sd) / scale)
    return reductions.sum(jnp.where(mask, pen, 0.0))


def soft_counts(cs: CollisionState, scale: float = 0.05):
    """Smooth (touches, moves, failures) surrogates from the episode figures (sigmoids of the
    margins to the thresholds, relative width ``scale``), for gradient-based tuning; they
    depend on the trajectory only through peak depth, approach speed and pushing time."""
    def above(x, thr):
        return jax.nn.sigmoid((x - thr) / (scale * thr))
    hit = cs.klass > NONE
    p_move = 1 - (1 - above(cs.peak_speed, V_MOVE)) * (1 - above(cs.peak_depth, D_MOVE)) * (1 - above(cs.push_time, T_MOVE))
    p_fail = 1 - (1 - above(cs.peak_speed, V_FAIL)) * (1 - above(cs.peak_depth, D_FAIL)) * (1 - above(cs.push_time, T_FAIL))
    p_move = jnp.maximum(p_move, p_fail)
    w = jnp.where(hit, 1.0, 0.0)
    return reductions.sums(w * (1 - p_move), w * (p_move - p_fail), w * p_fail)
