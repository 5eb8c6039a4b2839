"""The robot's fused near-360-degree obstacle scan, simulated exactly against a course's boxes.

``scan(course, pose, angles)`` casts one horizontal ray per beam from the robot centre, at
``pose[2] + angles[i]`` in the world frame (beam angles are in the robot frame, as a laser scan
message's), against every box (an oriented rectangle: the slab method in the box's frame) and
returns the distance to the nearest box face. A beam that hits nothing within ``MAX_RANGE``
reads ``MAX_RANGE`` (as ``pure-jax scan`` reports it). Padding boxes (``box_mask`` False) are
ignored. A beam from a centre inside a box reads 0.

It is branch-free with static shapes, jits and vmaps over riders and courses: the boxes are
streamed in chunks of 8 (a loop of fused elementwise passes over the beams, a running min),
with the slab test cross-multiplied so each beam-box pair costs one division and ~25 flops.
float32 agrees with MuJoCo's float64 ``mj_ray`` to a few tens of micrometres at worst (beams
grazing a face), typically under 1 micrometre. On 2 CPU cores a batch of 1024 scans of 360
beams against 72 boxes takes ~10 ms (~100k scans/s).

Inside the closed loop a faster scan may skip what cannot change the controller's output
(``formats.md``): the loop picks the boxes that can (``pure_jax.sim._scan_boxes``) and, for
the exact controller, scans them in order only as far as they matter (:func:`scan_ordered`).
:func:`scan_local` is the simple form of the same idea: only the k boxes nearest the robot,
exact below a returned radius.

``beam_angles(n)`` follows the laser-scan convention: angle_min = -pi, angle_increment =
2 pi / n, so beam i points at -pi + 2 pi i / n (beam n/2 straight ahead); the n beams cover
the circle once without duplicating -pi and +pi.
"""
from __future__ import annotations

import math
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from pure_jax.errors import InputError

MAX_RANGE = 7.0
_TINY = 1e-9     # smallest direction component in a box frame
_CHUNK = 8       # boxes per fused pass in scan


def beam_angles(n_beams: int):
    """(angle_min, angle_increment, angles (N,) float32) of an n-beam full-circle scan."""
    angle_min, inc, angles = beam_angles_numpy(n_beams)
    return angle_min, inc, jnp.asarray(angles)


def beam_angles_numpy(n_beams: int):
    """:func:`beam_angles` with the angles as a numpy array: concrete inside a trace too."""
    n = int(n_beams)
    if n < 1:
        raise ValueError("n_beams must be >= 1")
    angle_min, inc = -math.pi, 2.0 * math.pi / n
    return angle_min, inc, (angle_min + inc * np.arange(n)).astype(np.float32)


def ray_box_distances(course, origin, dirs):
    """(N, B) distance along each unit direction ``dirs`` (N, 2) from ``origin`` (2,) to each
    box, ``inf`` on a miss or a masked box, 0 when the origin is inside the box. (All pairs at
    once: for inspection and tests; :func:`scan` streams over the boxes instead.)"""
    cb, sb, ox, oy = box_frames(course, origin)
    t = slab_entry(dirs[:, 0:1], dirs[:, 1:2], cb, sb, ox, oy, course.box_half[:, 0], course.box_half[:, 1],
              course.box_mask)
    return jnp.where(t < jnp.inf, t, jnp.inf)


def box_frames(course, origin):
    """cos, sin of each box's yaw and the ray origin in each box's frame (B,) each: the
    arguments :func:`slab_entry` takes with the rays and the boxes' half sizes."""
    return _frames(course.box_center, course.box_yaw, origin)


def _frames(center, yaw, origin):
    return _frames_trig(center, jnp.cos(yaw), jnp.sin(yaw), origin)


def _frames_trig(center, cb, sb, origin):
    rel = origin[None, :] - center
    return cb, sb, cb * rel[:, 0] + sb * rel[:, 1], -sb * rel[:, 0] + cb * rel[:, 1]


def slab_entry(dx, dy, cb, sb, ox, oy, hx, hy, mask, miss=jnp.inf):
    """Entry distance of rays (dx, dy) into boxes (origin ox, oy in the box frame, half sizes
    hx, hy; :func:`box_frames`), 0 from inside a box, ``miss`` on a miss or a masked box.

    The slab method with one division: with s the sign and a the size of the direction in the
    box frame, the x slab is entered at nx / ax and left at fx / ax (nx = -hx - s ox,
    fx = hx - s ox), likewise y; the ray hits when both exits lie ahead and each entry comes
    before the other slab's exit, compared cross-multiplied (a > 0), and the hit distance is
    the later entry, divided out once at the end.
    """
    lx = dx * cb + dy * sb
    ly = dy * cb - dx * sb   # (as -dx * sb + dy * cb, XLA wrote -dx out for every period)
    sx = jnp.where(lx < 0, -1.0, 1.0)
    sy = jnp.where(ly < 0, -1.0, 1.0)
    ax = jnp.maximum(jnp.abs(lx), _TINY)   # a direction parallel to a slab: a tiny size, never 0
    ay = jnp.maximum(jnp.abs(ly), _TINY)
    nx, fx = -hx - sx * ox, hx - sx * ox
    ny, fy = -hy - sy * oy, hy - sy * oy
    later_x = nx * ay >= ny * ax
    hit = (nx * ay <= fy * ax) & (ny * ax <= fx * ay) & (fx >= 0) & (fy >= 0) & mask
    t = jnp.maximum(jnp.where(later_x, nx, ny), 0.0) / jnp.where(later_x, ax, ay)
    return jnp.where(hit, t, miss)


def _chunked(nb, arrays_fills):
    """Pads each (B,) array to whole chunks of _CHUNK boxes and reshapes it (chunks, _CHUNK)."""
    nc = -(-nb // _CHUNK)
    pad = nc * _CHUNK - nb
    return nc, [jnp.concatenate([x, jnp.full((pad,), fill, x.dtype)]).reshape(nc, _CHUNK) for x, fill in arrays_fills]


def _chunk_passes(dx, dy, cb, sb, ox, oy, hx, hy, mask):
    """The boxes padded to whole chunks of _CHUNK: (the number of chunks, ``body(i, ranges)``,
    the running minimum of the slab distance over chunk i, one fused elementwise pass over the
    beams)."""
    nc, (cb, sb, ox, oy, hx, hy, mask) = _chunked(cb.shape[0], [
        (cb, 1.0), (sb, 0.0), (ox, 0.0), (oy, 0.0), (hx, 0.0), (hy, 0.0), (mask, False)])

    def body(i, acc):
        for j in range(_CHUNK):
            acc = jnp.minimum(acc, slab_entry(dx, dy, cb[i, j], sb[i, j], ox[i, j], oy[i, j], hx[i, j], hy[i, j],
                                         mask[i, j], MAX_RANGE))
        return acc

    return nc, body


def _stream_min(dx, dy, cb, sb, ox, oy, hx, hy, mask):
    """min over boxes of the slab distance (MAX_RANGE on a miss), streaming: a loop over chunks
    of _CHUNK boxes (:func:`_chunk_passes`). (An all-pairs (N, B) array and a reduce is several
    times slower on CPU: XLA materialises the array.)"""
    nc, body = _chunk_passes(dx, dy, cb, sb, ox, oy, hx, hy, mask)
    return jax.lax.fori_loop(0, nc, body, jnp.full(dx.shape, MAX_RANGE, jnp.float32))


def _face_bits(n_boxes: int) -> int:
    """Low bits of a float32 pattern that :func:`_stream_face` gives to the face id (box index
    * 2 + an x face) of ``n_boxes`` boxes, padded to whole chunks (7 for 56 boxes)."""
    n_ids = 2 * _CHUNK * -(-n_boxes // _CHUNK)
    return max(1, (n_ids - 1).bit_length())


def _stream_face(dx, dy, t, cb, sb, ox, oy, hx, hy, mask):
    """Per beam, the face its nearest hit (at range ``t``) lies on, as (box index, an x face):
    (N,) int32 and (N,) bool. The pose derivative of a range needs that face (:func:`_scan_pose_jvp`).

    The hit point in each box's frame, o + t d, lies on the box's outline for the box the beam
    enters: |max(|px| - hx, |py| - hy)| is 0 up to rounding (about 1e-6 m), and the larger of
    the two terms names the face. One running minimum of an int32 key per beam takes the box
    where that is least: the term's float32 bit pattern (non-negative floats order as their
    patterns do) with its lowest bits replaced by the face id (box index * 2 + x face;
    :func:`_face_bits`). Only faces through the hit point come that close: a corner's two
    faces, or abutting boxes' faces in one line (the same axis: the same derivative).

    Why this form (measured at batch 128, 56 boxes): carrying the range and the
    face's normal through the slab loop (three arrays, selects) took 4.2 ms against the plain
    scan's 1.1 ms, since XLA:CPU runs a loop of several accumulators as separate passes; one
    key through the slab arithmetic 1.5 ms; this test of the hit point, about 17 flops a box
    against the slab's 40, 0.5 ms less. Beams that hit nothing get some face; their range
    (``MAX_RANGE``) has no derivative."""
    nb = cb.shape[0]
    bits = _face_bits(nb)
    nc, (cb, sb, ox, oy, hx, hy, mask) = _chunked(nb, [
        (cb, 1.0), (sb, 0.0), (ox, 0.0), (oy, 0.0), (hx, 0.0), (hy, 0.0), (mask, False)])
    high = jnp.int32(~((1 << bits) - 1))

    def body(i, key):
        for j in range(_CHUNK):
            c, s = cb[i, j], sb[i, j]
            qx = jnp.abs(ox[i, j] + t * (dx * c + dy * s)) - hx[i, j]
            qy = jnp.abs(oy[i, j] + t * (dy * c - dx * s)) - hy[i, j]
            off = jnp.where(mask[i, j], jnp.abs(jnp.maximum(qx, qy)), jnp.inf)
            fid = (i * _CHUNK + j) * 2 + (qx >= qy).astype(jnp.int32)
            key = jnp.minimum(key, (jax.lax.bitcast_convert_type(off, jnp.int32) & high) | fid)
        return key

    key = jax.lax.fori_loop(0, nc, body, jnp.full(dx.shape, jnp.iinfo(jnp.int32).max, jnp.int32))
    fid = key & ((1 << bits) - 1)
    return fid >> 1, (fid & 1) == 1


def _dirs(pose, angles):
    """World-frame beam directions (cos, sin of yaw + angle) by the angle-sum rule: the beams'
    own cos and sin do not depend on the pose (XLA folds them), so a scan costs two
    multiply-adds per beam here instead of a cos and a sin."""
    angles = jnp.asarray(angles, jnp.float32)
    ca, sa = jnp.cos(angles), jnp.sin(angles)
    cy, sy = jnp.cos(pose[2]), jnp.sin(pose[2])
    return cy * ca - sy * sa, sy * ca + cy * sa


def _scan_arrays(pose, center, half, cos_yaw, sin_yaw, mask, angles, face=False):
    """The scan from the boxes' arrays (their yaw as its cos and sin): ranges (N,); with
    ``face`` also the world-frame normal axis (nx, ny) of the face each beam's nearest hit
    enters (the box's x axis (cb, sb) or its y axis (-sb, cb), :func:`_stream_face`) and the
    beams' world directions (dx, dy)."""
    dx, dy = _dirs(pose, angles)
    cb, sb, ox, oy = _frames_trig(center, cos_yaw, sin_yaw, pose[:2])
    args = (dx, dy, cb, sb, ox, oy, half[:, 0], half[:, 1], mask)
    t = _stream_min(*args)
    if not face:
        return t
    box, x_face = _stream_face(dx, dy, t, *args[2:])
    c, s = cb[box], sb[box]
    return t, (jnp.where(x_face, c, -s), jnp.where(x_face, s, c)), (dx, dy)


@jax.custom_jvp
def _scan_pose(pose, center, half, cos_yaw, sin_yaw, mask, angles):
    return _scan_arrays(pose, center, half, cos_yaw, sin_yaw, mask, angles)


@_scan_pose.defjvp
def _scan_pose_jvp(primals, tangents):
    """The ranges' derivative with respect to the pose, in closed form from the face each beam
    enters: with the hit h = p + t d on a face of normal axis n (world), n . h is fixed, so
    dt = -(n . dp + t (n . d_perp) dyaw) / (n . d), d_perp = (-d_y, d_x). Beams that miss (or
    read from inside a box, t = 0) have no derivative. The same values as differentiating the
    slab arithmetic (tests/test_world_scan.py), at the cost of one more pass over the boxes that finds the
    faces (:func:`_stream_face`) whatever the number of tangents (forward mode over 5
    parameters carried 5 scans' worth).
    The boxes and beam angles are constants here: their tangents are not used (scan stops them)."""
    dpose = tangents[0]
    t, (nx, ny), (dx, dy) = _scan_arrays(*primals, face=True)
    nd = nx * dx + ny * dy
    live = (t > 0) & (t < MAX_RANGE) & (jnp.abs(nd) > _TINY)
    inv = jnp.where(live, 1.0 / jnp.where(live, nd, 1.0), 0.0)
    n_perp = ny * dx - nx * dy               # n . d_perp
    dt = -(nx * dpose[0] + ny * dpose[1] + t * n_perp * dpose[2]) * inv
    return t, dt.astype(t.dtype)


def scan(course, pose, angles):
    """Ranges (N,) from the robot at ``pose`` (x, y, yaw) along beam ``angles`` (N,, robot frame):
    the exact distance to the nearest box, ``MAX_RANGE`` where nothing lies within it.

    Differentiable in ``pose`` (a closed-form derivative, :func:`_scan_pose_jvp`); the course
    and the beam angles are held constant (no derivative with respect to the boxes)."""
    return scan_trig(course.box_center, course.box_half, jnp.cos(course.box_yaw), jnp.sin(course.box_yaw),
                     course.box_mask, pose, angles)


def scan_trig(center, half, cos_yaw, sin_yaw, mask, pose, angles):
    """:func:`scan` from the boxes' arrays, their yaw given as its cos and sin (B,) each: the
    closed loop computes those once per rollout instead of once per scan (each box's cos and
    sin were about 6 % of the loop's time)."""
    pose = jnp.asarray(pose, jnp.float32)
    sg = jax.lax.stop_gradient
    return _scan_pose(pose, sg(center), sg(half), sg(cos_yaw), sg(sin_yaw), sg(mask),
                      sg(jnp.asarray(angles, jnp.float32)))


def scan_ordered(center, half, cos_yaw, sin_yaw, mask, pose, angles, more):
    """The scan of boxes given in an order of priority, as much of it as matters: (ranges (N,),
    the boxes scanned ()).

    The boxes (:func:`scan_trig`'s arrays) are scanned in their order, _CHUNK at a time, for as
    long as ``more(ranges, n)`` (a bool ()) holds, ``ranges`` (N,) the scan of the first ``n``
    boxes. A caller that knows which boxes cannot change what it reads stops there
    (the closed loop: ``sim._scan_boxes``' boxes that meet the controller's regions come first,
    then the nearest, and the loop stops once the next box lies beyond what the controller's
    critical point can see). Every range is the minimum over the boxes scanned, so a range a
    box left out cannot lower is exactly :func:`scan`'s. Under ``vmap`` the loop runs until
    every scan in the batch is done, and each scan keeps its own ranges. No derivative (the
    exact closed loop's scan: the inputs are held constant)."""
    sg = jax.lax.stop_gradient
    pose = sg(jnp.asarray(pose, jnp.float32))
    dx, dy = _dirs(pose, sg(jnp.asarray(angles, jnp.float32)))
    cb, sb, ox, oy = _frames_trig(sg(center), sg(cos_yaw), sg(sin_yaw), pose[:2])
    half = sg(half)
    nb = cb.shape[0]
    nc, body = _chunk_passes(dx, dy, cb, sb, ox, oy, half[:, 0], half[:, 1], sg(mask))
    done = lambda i: jnp.minimum(i * _CHUNK, nb)
    go = lambda c: (c[0] < nc) & more(c[1], done(c[0]))
    start = (jnp.int32(0), jnp.full(dx.shape, MAX_RANGE, jnp.float32))
    i, ranges = jax.lax.while_loop(go, lambda c: (c[0] + 1, body(c[0], c[1])), start)
    return ranges, done(i)


def scan_local(course, pose, angles, k: int):
    """The scan against only the ``k`` boxes nearest the robot: (ranges (N,), radius ()).

    Every box left out lies at least ``radius`` from the robot centre (radius = the distance
    to the nearest box left out; inf when the course has at most k boxes), so every range
    below ``radius`` is exactly what :func:`scan` gives, and beams that would read ``radius``
    or more read ``MAX_RANGE``. For a consumer that ignores obstacles beyond an influence
    radius r (the onboard controller does), ``radius >= r`` makes its output identical to
    the full scan's; the cost is k boxes instead of all B.
    """
    from pure_jax.world.collisions import box_distance  # noqa: PLC0415

    pose = jnp.asarray(pose, jnp.float32)
    nb = course.box_mask.shape[0]
    if k >= nb:
        return scan(course, pose, angles), jnp.asarray(jnp.inf, jnp.float32)
    dist, _ = box_distance(course, pose[:2])          # masked boxes: 1000 m
    neg, idx = jax.lax.top_k(-dist, k + 1)
    radius = jnp.where(course.box_mask[idx[k]], -neg[k], jnp.inf)
    idx = idx[:k]
    sub = course._replace(box_center=course.box_center[idx], box_half=course.box_half[idx],
                          box_yaw=course.box_yaw[idx], box_mask=course.box_mask[idx])
    r = scan(sub, pose, angles)
    return jnp.where(r < radius, r, MAX_RANGE), radius


def add_noise(key, ranges, sigma, dropout):
    """Gaussian range noise of std ``sigma`` (m) on beams that returned (< MAX_RANGE), kept in
    [0, MAX_RANGE], and each beam independently dropped (NaN) with probability ``dropout``."""
    return apply_noise(noise_draws(key, ranges.shape, ranges.dtype, sigma, dropout), ranges)


class NoiseDraws(NamedTuple):
    """One scan's noise, drawn before its ranges are known (:func:`noise_draws`)."""

    offset: Any   # (N,) m, added to beams that returned
    drop: Any     # (N,) bool, beams that read NaN


def noise_draws(key, shape, dtype, sigma, dropout) -> NoiseDraws:
    """:func:`add_noise`'s random draws (the same for the same key)."""
    k1, k2 = jax.random.split(key)
    return NoiseDraws(sigma * jax.random.normal(k1, shape, dtype), jax.random.uniform(k2, shape) < dropout)


def apply_noise(draws: NoiseDraws, ranges):
    """:func:`add_noise` with its draws given. Each beam's noisy range is a non-decreasing
    function of its range (or NaN whatever its range)."""
    noisy = jnp.where(ranges < MAX_RANGE, jnp.clip(ranges + draws.offset, 0.0, MAX_RANGE), ranges)
    return jnp.where(draws.drop, jnp.nan, noisy)


_scan_jit = jax.jit(scan)


def main(args) -> int:
    """``pure-jax scan --course C --pose X Y YAW [--beams N] --json OUT.json`` (noise off)."""
    from pure_jax.fileio import write_json
    from pure_jax.world.course import load_course, to_course

    beams = int(args.beams)
    if beams < 1 or beams > 100_000:
        raise InputError("--beams", "", f"must be between 1 and 100000, got {beams}")
    pose = [float(v) for v in args.pose]
    if not all(math.isfinite(v) for v in pose):
        raise InputError("--pose", "", f"must be three finite numbers, got {args.pose}")
    course = to_course(load_course(args.course))
    angle_min, inc, angles = beam_angles(beams)
    ranges = np.asarray(_scan_jit(course, jnp.asarray(pose, jnp.float32), angles), dtype=np.float64)
    write_json(args.json, {"angle_min": angle_min, "angle_increment": inc,
                           "ranges": [float(r) for r in ranges]})
    hits = int(np.sum(ranges < MAX_RANGE))
    print(f"wrote {args.json}: {beams} beams, {hits} within {MAX_RANGE:g} m, nearest {ranges.min():.3f} m")
    return 0
