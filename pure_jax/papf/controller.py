"""The onboard shared controller (``shared/spec/onboard.md``), in pure JAX.

One control tick of the robot's shared-control node, step for step, with the node's
parameter names and meanings:

* :func:`tick` -- the whole tick, ``(state, output)``.
* :func:`prepare_scan` + :func:`tick_prepared` -- the same tick split in two: everything
  that depends only on the scan (beam directions, end points, padding, strip membership,
  spin samples, the alarm's critical point) is computed once per scan update (20 Hz in
  the closed loop) and reused by every control tick (200 Hz).
* :func:`support` -- where a tick can read the scan at a given speed (the largest influence
  radius, the strips, the spin samples' and the alarm's reach): the closed loop's cull of
  the course's boxes is built on it.

One implementation of each step: the exact form is the smooth one's tests taken hard
(:class:`_Relax`). Step 3's strip sums have one reference, :func:`strip_sums_reference`
(beam by beam, exact or smooth), and one fast path for the exact form,
:func:`strip_sums_split`: given a :func:`strip_split` of the scan's (fixed) beam angles it
tests per tick only the beams that can hit a strip beyond 1 m and takes the others' share
from per-scan moments (tests/test_papf_controller.py holds it to the reference and to the
node).

Everything is unbatched, jit/vmap-able, vectorised over beams, and never emits NaN.

Temperature (the smooth relaxation)
-----------------------------------
``temperature == 0`` is the node's exact, piecewise form. With ``temperature = T > 0`` the
hard tests are replaced by logistic gates ``sigmoid(margin / (T * unit))``, ``clip`` by a
soft clip and ``abs`` by a smooth absolute value, with one dimensionless ``T`` and a unit
per quantity:

=====================================================  ==============================
test                                                   softness (``T * unit``)
=====================================================  ==============================
``r <= thr``, ``|ry| <= 0.15``, ``|rx| <= 0.5``,      ``T * 1 m``
padding zone ``|ry| <= 0.2``
front/back padding side ``c >= 0``                     ``T`` (direction cosine)
sign gates ``c * ux > 0``, ``s * uy > 0``              ``T * M`` (rad/s, M = max_speed /
                                                       ball_radius)
``|ux|``, ``|uy|`` in step 5, ``|vx| < |ix|``          ``T * M``
cascade ``vx * ix > 0``                                ``T * M**2``
``clip(f, -1, 1)`` (f dimensionless)                   ``T``
=====================================================  ==============================

so ``T = 0.01`` softens lengths over about 1 cm and velocities over 1 % of the top speed.
The counts ``nx``, ``ny`` become sums of the same gates. The smooth form is
differentiable in eta, zeta, epsilon, FB_coef, LR_coef, in the state, usr, odom and the
ranges. Spin scaling and the alarm are not relaxed (they do not depend on the tuned
parameters; the alarm carries no gradient at all).

A Python-number temperature selects one form when tracing (no cost for the other); a
traced temperature computes the exact tick and the smooth tick (at a safe temperature 1
when ``T == 0``) and selects with ``jnp.where(T > 0, smooth, exact)``, so the result at
``T == 0`` is the exact computation itself and its gradient is finite (the exact form's).

Interpretations of onboard.md (documented choices)
--------------------------------------------------
* Empty scan: a scan of length 0, or one in which every beam is NaN. Then the output is
  usr (as with the override). A scan with any non-NaN beam (even only +inf) is not empty.
* Pass-through (modes 0 and 1, empty scan, override): the three stages (ideal, corrected,
  smoothed) all equal usr's (x, y) (formats.md), the spin is not scaled, and the node's
  memory ``old`` takes usr's (x, y) -- the last smoothed command is usr -- so the filter
  resumes without a jump when assistance resumes.
* The alarm depends only on the mode (1 and 3), the scan and usr; the override does not
  silence it. ``alarm`` is the volume when it exceeds 0.05, else 0.
* Non-finite beams never contribute a force: NaN and +inf fail ``r <= thr``; -inf passes it
  but its end point is infinite (or NaN), so it lies in no strip. A -inf beam can still be
  the alarm's critical point (``dc = -inf``: full volume when ``alarm_thre_upper >
  alarm_thre_lower``), exactly as the node's comparisons give.
* Finite outputs where the node's IEEE arithmetic would give NaN or inf: ``1/r`` is
  capped at ``1e6`` (``|padded r| < 1 um``; the node gets inf), so ``eta = 0`` or
  ``FB_coef = 0`` with such a beam gives no force instead of ``0 * inf = NaN``, and a
  huge force saturates the clip as the node's inf does. Spin scaling with
  ``spin_thre_upper == spin_thre_lower`` and ``d <= upper`` scales by 0 (the node divides
  by zero: -inf clips to 0, 0/0 gives NaN and is sent as 0). An alarm volume that is NaN
  (0/0) is silent, as the node's ``> 0.05`` test is false for NaN.
* The memory is stored with non-finite components replaced by 0 (only reachable with
  non-finite usr or odom; the node would hold NaN and send 0 until restarted).
* A mode outside 0..3 passes usr through and is silent.
"""
from __future__ import annotations

from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from pure_jax import reductions

Array = Any

#: The strips, padding zone and critical geometry of onboard.md (m).
FB_STRIP = 0.15        # |ry| <= 0.15: front/back strip
LR_STRIP = 0.5         # |rx| <= 0.5: left/right strip
PAD_ZONE = 0.2         # |ry| <= 0.2: padded beams
PAD_FRONT_EXTRA = 0.1  # front beams are padded by dist_thre_padding + 0.1
NO_POINT = 7.0         # the "none" distance of the spin samples and the critical point
SPIN_RX = (0.1, 0.4)   # the spin samples' |rx| window
SPIN_GATE = 0.05       # spin scaling acts when |uz| > 0.05 * M
ALARM_SOUNDS = 0.05    # the alarm sounds when the volume exceeds this
#: The alarm's threshold grows to alarm_thre_upper * (a |u / M| + b): front (a, b), side (a, b).
ALARM_FRONT = (1.0, 1.2)
ALARM_SIDE = (4.0, 1.0)
#: Cap of 1/r (1/m): |padded r| below 1 um counts as 1 um, keeping every sum finite.
INV_R_MAX = 1e6


class ControllerState(NamedTuple):
    old: Array  # (2,) the last smoothed command, rad/s of the ball


class TickOutput(NamedTuple):
    vel_cmd: Array          # (3,) rad/s of the ball: (sx, sy, uz * scale_spin), NaN sent as 0
    force_ideal: Array      # (2,) ix, iy (step 5; usr x, y in pass-through)
    force_corrected: Array  # (2,) cx, cy (step 6)
    force_smoothed: Array   # (2,) sx, sy (step 7)
    alarm: Array            # () the alarm volume, 0 when silent


class ScanFeatures(NamedTuple):
    """Everything one tick needs that depends only on the scan (and the padding)."""

    c: Array          # (N,) cos a_i
    s: Array          # (N,) sin a_i
    r: Array          # (N,) raw range, non-finite beams replaced by NO_POINT (see valid)
    rx: Array         # (N,) c * r (raw, sanitised)
    ry: Array         # (N,) s * r
    valid: Array      # (N,) bool: raw range finite (only these can make a force)
    r_pad: Array      # (N,) padded range (exact padding, sanitised)
    inv_r_pad: Array  # (N,) 1 / r_pad, capped at INV_R_MAX
    c_fb: Array       # (N,) c on the beams of the front/back strip, 0 elsewhere
    s_lr: Array       # (N,) s on the beams of the left/right strip, 0 elsewhere
    fb_strip: Array   # (N,) bool: valid and |ry| <= 0.15
    lr_strip: Array   # (N,) bool: valid and |rx| <= 0.5
    empty: Array      # () bool: no beam at all, or every beam NaN
    spin_d_cw: Array  # () smallest clockwise spin sample |ry| (7.0 if none)
    spin_d_ccw: Array  # () smallest counter-clockwise sample (7.0 if none)
    crit_d: Array     # () the critical point's padded range (7.0 if none; may be -inf)
    crit_a: Array     # () its angle (0 if none)
    soft: Any = None  # StripTerms at the scan's temperature, or None (computed per tick then)
    split: Any = None  # SplitFeatures (the exact strip sums' per-scan part), or None (per beam)


class StripTerms(NamedTuple):
    """Step 2's padding and step 3's strip membership of a set of beams (:func:`_strip_terms`),
    exact (membership 0 or 1) or smooth (at a temperature)."""

    r_pad: Array      # (N,) padded range
    inv_r_pad: Array  # (N,) 1 / r_pad, capped at INV_R_MAX
    in_fb: Array      # (N,) |ry| <= 0.15 (the front/back strip)
    in_lr: Array      # (N,) |rx| <= 0.5 (the left/right strip)


#: The exact strip sums split their beams at this raw range (m): see :func:`strip_split`.
SPLIT_RANGE = 1.0


class StripSplit(NamedTuple):
    """Which beams of a fixed set of beam angles can hit inside a strip beyond SPLIT_RANGE.

    A beam with ``|sin a| > FB_STRIP / SPLIT_RANGE`` lies in the front/back strip
    (``|s r| <= 0.15``) only at a raw range below SPLIT_RANGE, and one with ``|cos a| >
    LR_STRIP / SPLIT_RANGE`` in the left/right strip only there. The influence radius never
    falls below ``dist_thre_upper / 2`` (1 m by default), so such a beam, when it is in its
    strip, takes part in every tick of the scan: its share of the strip sums is a quadratic
    in ``1 / thr`` fixed by three per-scan moments. Only the other beams (34 of 360 beams for
    the front/back sum, 122 for the left/right one) need the per-tick test. Static (numpy):
    built once from the beam angles, outside any trace.
    """

    fb_far: np.ndarray   # (Kx,) int: beams that can be in the front/back strip beyond SPLIT_RANGE
    lr_far: np.ndarray   # (Ky,) int: the same for the left/right strip
    fb_near: np.ndarray  # (N,) bool: the others (in the front/back strip only within SPLIT_RANGE)
    lr_near: np.ndarray  # (N,) bool


class SplitFeatures(NamedTuple):
    """The per-scan part of the split exact strip sums (:func:`prepare_scan` with a split)."""

    fb_r_pad: Array   # (ceil(Kx/8), 8) padded range of the far front/back beams (reductions.lanes)
    fb_inv: Array     # (ceil(Kx/8), 8) their 1 / r_pad
    fb_c: Array       # (ceil(Kx/8), 8) their c_fb (0 in the pads: no pad takes part)
    lr_r_pad: Array   # (ceil(Ky/8), 8)
    lr_inv: Array     # (ceil(Ky/8), 8)
    lr_s: Array       # (ceil(Ky/8), 8) their s_lr
    fb_pos: Array     # (4,) near front/back beams with c > 0: sum c/r^2, sum c/r, sum c, count
    fb_neg: Array     # (4,) the same with c < 0 (used when ux < 0)
    lr_pos: Array     # (4,) near left/right beams with s > 0
    lr_neg: Array     # (4,)
    floor: Array      # () dist_thre_upper / 2: the smallest influence radius
    ok: Any           # bool: every near beam's padded range is within the floor (params only;
                      # a Python bool when the parameters are known when tracing, else traced)


def strip_split(angles) -> StripSplit:
    """The static beam split of the exact strip sums for these (concrete) beam angles."""
    a = np.asarray(angles, np.float64)
    # a small margin: the float32 cos and sin of the traced angles round differently
    fb_far = np.abs(np.sin(a)) <= FB_STRIP / SPLIT_RANGE * (1.0 + 1e-3)
    lr_far = np.abs(np.cos(a)) <= LR_STRIP / SPLIT_RANGE * (1.0 + 1e-3)
    return StripSplit(np.nonzero(fb_far)[0].astype(np.int32), np.nonzero(lr_far)[0].astype(np.int32), ~fb_far, ~lr_far)


class _Beams(NamedTuple):
    """Step 2-3's per-beam terms of raw ranges (:func:`_beams`)."""

    valid: Array
    r: Array
    rx: Array
    ry: Array
    r_pad: Array
    inv_r_pad: Array
    fb_strip: Array
    lr_strip: Array
    c_fb: Array       # c in the front/back strip, else 0
    s_lr: Array       # s in the left/right strip, else 0


def _beams(params, ranges, c, s) -> _Beams:
    """The exact per-beam arithmetic of :func:`prepare_scan` (steps 2-3) for raw ``ranges`` and
    their beams' cos and sin, whatever the shape: all beams, or the far beams' lanes."""
    valid = jnp.isfinite(ranges)
    r = jnp.where(valid, ranges, NO_POINT)
    rx = c * r
    ry = s * r
    t = _strip_terms(params, r, rx, ry, c, _Relax(None))
    fb_strip = valid & (t.in_fb > 0)
    lr_strip = valid & (t.in_lr > 0)
    return _Beams(valid, r, rx, ry, t.r_pad, t.inv_r_pad, fb_strip, lr_strip,
                  jnp.where(fb_strip, c, 0.0), jnp.where(lr_strip, s, 0.0))


def _far_lanes(params, ranges, c, s, idx, strip: str):
    """One strip's far beams (``idx``) in rows of 8 lanes (reductions.lanes): their padded
    range, its inverse and w (c in the front/back strip, s in the left/right one, else 0),
    by :func:`_beams` on their raw ranges, gathered once (their c and s are constants of the
    beam angles). The pads are beams that never take part (NaN ranges: w = 0). The rows let
    :func:`strip_sums_split` add them by ``reductions.lane_sums``, in an order fixed by the
    shape whatever the batch."""
    b = _beams(params, reductions.lanes(ranges[idx], jnp.nan)[0], reductions.lanes(c[idx], 0.0)[0],
               reductions.lanes(s[idx], 0.0)[0])
    return b.r_pad, b.inv_r_pad, b.c_fb if strip == "fb" else b.s_lr


def _split_features(params, split: StripSplit, ranges, c, s, r_pad, inv_r_pad, c_fb, s_lr) -> SplitFeatures:
    # The near beams' moments of each class (front/back by the sign of c, left/right by that
    # of s) as one product with a beam-by-class indicator: one pass over the beams. c and s
    # come from the beam angles alone, so under vmap the indicator is shared by the batch.
    classes = jnp.stack([split.fb_near & (c > 0), split.fb_near & (c < 0),
                         split.lr_near & (s > 0), split.lr_near & (s < 0)], axis=-1).astype(r_pad.dtype)
    inv2 = inv_r_pad * inv_r_pad

    def terms(w):   # (4, N): c/r^2, c/r, c, in-strip count, with w = c_fb (or s_lr), 0 off the strip
        return jnp.stack([w * inv2, w * inv_r_pad, w, (w != 0).astype(w.dtype)])

    hi = jax.lax.Precision.HIGHEST
    mx = jnp.dot(terms(c_fb), classes[:, :2], precision=hi)   # (4, 2): front, back
    my = jnp.dot(terms(s_lr), classes[:, 2:], precision=hi)   # (4, 2): left, right
    floor = influence_radius(params, 0.0)
    # near beams in a strip have raw r < SPLIT_RANGE; padding shortens a range unless negative
    dtu, pad = params.dist_thre_upper, params.dist_thre_padding
    if any(isinstance(x, jax.core.Tracer) for x in (dtu, pad)):
        ok = SPLIT_RANGE - jnp.minimum(_f(pad), 0.0) <= floor
    else:   # known when tracing (a Python bool): the ticks trace one form of the sums
        ok = bool(np.all(SPLIT_RANGE - np.minimum(np.asarray(pad, np.float64), 0.0)
                         <= 0.5 * np.asarray(dtu, np.float64)))
    # the far beams in rows of 8 lanes, for the ticks' sums (reductions.lane_sums)
    fb = _far_lanes(params, ranges, c, s, split.fb_far, "fb")
    lr = _far_lanes(params, ranges, c, s, split.lr_far, "lr")
    return SplitFeatures(fb_r_pad=fb[0], fb_inv=fb[1], fb_c=fb[2], lr_r_pad=lr[0], lr_inv=lr[1], lr_s=lr[2],
                         fb_pos=mx[:, 0], fb_neg=mx[:, 1], lr_pos=my[:, 0], lr_neg=my[:, 1], floor=floor, ok=ok)


def influence_radius(params, s_norm):
    """Step 1's influence radius ``thr = dist_thre_upper * (s_norm + 0.5)`` (m), ``s_norm`` the
    speed over max_speed (``|(vx, vy)| / M``)."""
    return _f(params.dist_thre_upper) * (s_norm + 0.5)


class Support(NamedTuple):
    """Where a tick can read the scan (:func:`support`): a beam whose end point lies outside
    every region below changes neither the forces, the spin scaling nor the alarm."""

    thr: Array        # () the influence radius at the speed (m)
    pad: Array        # () the most that padding takes off a range (m): max(dist_thre_padding, 0) + 0.1
    force: Array      # () raw range beyond which no beam makes a force (m): max(thr, 0) + pad
    spin: Array       # () radius within which the spin samples that can scale lie (m)
    alarm: Array      # () raw range beyond which the critical point cannot sound the alarm (m)
    fb_half: float    # the front/back strip's half width, |ry| <= fb_half (m)
    lr_half: float    # the left/right strip's half width, |rx| <= lr_half (m)


def support(params, speed) -> Support:
    """The tick's support at a robot speed (m/s): the largest influence radius there, the strips,
    the spin samples' reach and the alarm's.

    * Forces (steps 2-3): a beam takes part only where its padded range is within ``thr``,
      and padding takes off at most ``pad``; it lies in a strip only within the strip's half
      width of the robot's axis.
    * Spin: a sample changes the scaling only where ``|ry| <= spin_thre_upper``, with
      ``|rx| < 0.4``.
    * Alarm: with ``|usr| <= M`` the threshold is at most ``alarm_thre_upper`` times
      ``max(a + b)`` of :data:`ALARM_FRONT` and :data:`ALARM_SIDE` (5), and while
      ``alarm_thre_upper >= alarm_thre_lower`` the volume is 0 where the critical point's
      padded range is at or beyond it.

    Each region holds the robot's centre and is convex (a strip cut by a disc), so the segment
    from the robot to any point in it lies inside it too (the culled scan relies on it,
    ``pure_jax.sim._scan_boxes``).
    """
    thr = influence_radius(params, speed / _f(params.max_speed))
    pad = jnp.maximum(_f(params.dist_thre_padding), 0.0) + PAD_FRONT_EXTRA
    spin = jnp.sqrt(SPIN_RX[1] ** 2 + jnp.maximum(_f(params.spin_thre_upper), 0.0) ** 2)
    grow = max(a + b for a, b in (ALARM_FRONT, ALARM_SIDE))
    alarm = grow * jnp.maximum(_f(params.alarm_thre_upper), 0.0) + pad
    return Support(thr=thr, pad=pad, force=jnp.maximum(thr, 0.0) + pad, spin=spin, alarm=alarm,
                   fb_half=FB_STRIP, lr_half=LR_STRIP)


def init_state() -> ControllerState:
    """The node's memory at start-up: ``old = (0, 0)``."""
    return ControllerState(old=jnp.zeros((2,), dtype=_dtype()))


# --------------------------------------------------------------------------- helpers

def _dtype():
    return jnp.result_type(float)  # float32, or float64 under jax.enable_x64


def _f(x):
    return jnp.asarray(x, dtype=_dtype())


def _static_temperature(temperature):
    """The temperature as a Python float when it is known at trace time, else None."""
    if isinstance(temperature, (bool, int, float, np.integer, np.floating)):
        return float(temperature)
    if isinstance(temperature, np.ndarray) and temperature.shape == ():
        return float(temperature)
    return None


class _Relax:
    """Hard (``t is None``) or smooth (temperature ``t > 0``) versions of the node's tests."""

    def __init__(self, t=None):
        self.kind = "hard" if t is None else "soft"
        self.t = None if t is None else _f(t)

    def _select(self, soft_fn, hard_fn):
        return hard_fn() if self.kind == "hard" else soft_fn()

    def gate(self, hard, margin, unit):
        """1 where the test holds (``margin > 0`` inside), 0 outside; logistic when smooth."""
        return self._select(lambda: jax.nn.sigmoid(margin / (self.t * unit)),
                            lambda: hard.astype(margin.dtype))

    def band(self, x, half, unit):
        """``|x| <= half``: a product of two logistic edges when smooth."""
        def soft():
            w = self.t * unit
            return jax.nn.sigmoid((half - x) / w) * jax.nn.sigmoid((half + x) / w)
        return self._select(soft, lambda: (jnp.abs(x) <= half).astype(x.dtype))

    def abs(self, x, unit):
        def soft():
            w = self.t * unit
            return jnp.sqrt(x * x + w * w) - w  # 0 at 0, within w of |x|
        return self._select(soft, lambda: jnp.abs(x))

    def clip1(self, x):
        """``clip(x, -1, 1)``; smooth: soft min with 1 then soft max with -1 (stable for huge x)."""
        def soft():
            t = self.t
            y = 1.0 - t * jax.nn.softplus((1.0 - x) / t)
            return -1.0 + t * jax.nn.softplus((y + 1.0) / t)
        return self._select(soft, lambda: jnp.clip(x, -1.0, 1.0))


def _safe_inv(r):
    """``1/r`` with ``|r| < 1/INV_R_MAX`` treated as ``+-1/INV_R_MAX`` (``r == 0`` -> +cap)."""
    small = jnp.abs(r) < 1.0 / INV_R_MAX
    r_safe = jnp.where(small, 1.0, r)
    return jnp.where(small, jnp.where(r < 0, -INV_R_MAX, INV_R_MAX), 1.0 / r_safe)


def _safe_norm2(x, y):
    """``sqrt(x^2 + y^2)`` with a finite (zero) derivative at the origin."""
    n2 = x * x + y * y
    pos = n2 > 0
    return jnp.where(pos, jnp.sqrt(jnp.where(pos, n2, 1.0)), 0.0)


def _pad(params, r, rx, ry, c, relax):
    """Step 2's padding of raw ranges ``r`` (end points ``rx``, ``ry``, direction cosine ``c``):
    ``r - zone * (dist_thre_padding + 0.1 * front)``, with the zone ``|ry| <= 0.2`` and the side
    ``c >= 0`` each 0 or 1 when exact (the node's three cases), logistic when smooth."""
    pad = _f(params.dist_thre_padding)
    zone = relax.band(ry, PAD_ZONE, 1.0)
    front = relax.gate(c >= 0, c, 1.0)
    return r - zone * (pad + PAD_FRONT_EXTRA * front)


def _strip_terms(params, r, rx, ry, c, relax) -> StripTerms:
    """Steps 2-3's scan-only terms of beams: padded range, its capped inverse, strip membership."""
    r_pad = _pad(params, r, rx, ry, c, relax)
    return StripTerms(r_pad=r_pad, inv_r_pad=_safe_inv(r_pad), in_fb=relax.band(ry, FB_STRIP, 1.0),
                      in_lr=relax.band(rx, LR_STRIP, 1.0))


# --------------------------------------------------------------------------- the scan

def prepare_scan(params, ranges, angles, temperature=None, split: StripSplit | None = None) -> ScanFeatures:
    """Everything of one tick that depends only on the scan (onboard.md steps 2-3, spin, alarm).

    Args:
      params: :class:`pure_jax.params.ControllerParams` (only ``dist_thre_padding`` is read).
      ranges: (N,) m, raw; NaN, +-inf, 0 and negative values allowed.
      angles: (N,) rad, robot frame.
      temperature: None, or the temperature the ticks of this scan will run at (a Python
        number or traced): then the smooth form's scan-only terms are computed here once
        (``soft``), not in every tick. A tick must then be given the same temperature.
    """
    ranges = _f(ranges)
    angles = _f(angles)
    if ranges.shape[-1] == 0:  # no beam at all: one NaN beam is the same empty scan
        ranges = jnp.full((1,), jnp.nan, ranges.dtype)
        angles = jnp.zeros((1,), angles.dtype)
    c = jnp.cos(angles)
    s = jnp.sin(angles)

    valid, r, rx, ry, r_pad, inv_r_pad, fb_strip, lr_strip, c_fb, s_lr = _beams(params, ranges, c, s)
    # the NaN count over rows of 8 lanes (the pads count as NaN): XLA's own vector loop with the
    # test fused in, where jnp.all wrote the test out, (batch, N), for YNNPACK
    nan_rows = reductions.lanes(jnp.isnan(ranges).astype(ranges.dtype), 1.0)[0]
    empty = reductions.lane_sum(nan_rows) == nan_rows.size

    # Spin samples: |ry| of beams with 0.1 < rx < 0.4 or -0.4 < rx < -0.1 and padded r < 7.
    lo, hi = SPIN_RX
    ok = valid & (r_pad < NO_POINT)
    ahead = (rx > lo) & (rx < hi)
    behind = (rx > -hi) & (rx < -lo)
    cw = ok & ((ahead & (s < 0)) | (behind & (s > 0)))    # front-right, back-left
    ccw = ok & ((ahead & (s > 0)) | (behind & (s < 0)))   # the mirrored pairs
    ary = jnp.abs(ry)
    spin_d_cw = jnp.min(jnp.where(cw, ary, NO_POINT))
    spin_d_ccw = jnp.min(jnp.where(ccw, ary, NO_POINT))

    # The alarm's critical point: smallest padded range over the raw beams (IEEE, as the
    # node: NaN never compares smaller, +inf is not below 7, -inf is). No gradient.
    raw = jax.lax.stop_gradient(ranges)
    raw_pad = _pad(params, raw, c * raw, s * raw, c, _Relax(None))
    cand = jnp.where(jnp.isnan(raw_pad), jnp.inf, raw_pad)
    i = jnp.argmin(cand)
    has = cand[i] < NO_POINT
    crit_d = jnp.where(has, cand[i], NO_POINT)
    crit_a = jnp.where(has, jax.lax.stop_gradient(angles)[i], 0.0)

    feat = ScanFeatures(c=c, s=s, r=r, rx=rx, ry=ry, valid=valid, r_pad=r_pad, inv_r_pad=inv_r_pad,
                        c_fb=c_fb, s_lr=s_lr,
                        fb_strip=fb_strip, lr_strip=lr_strip, empty=empty,
                        spin_d_cw=spin_d_cw, spin_d_ccw=spin_d_ccw, crit_d=crit_d, crit_a=crit_a)
    if split is not None:
        if len(split.fb_near) != ranges.shape[-1]:
            raise ValueError(f"strip split for {len(split.fb_near)} beams given a scan of {ranges.shape[-1]}")
        feat = feat._replace(split=_split_features(params, split, ranges, c, s, r_pad, inv_r_pad, c_fb, s_lr))
    static = _static_temperature(temperature)
    if temperature is None or (static is not None and static <= 0.0):
        return feat
    t = _f(static) if static is not None else jnp.where(_f(temperature) > 0, _f(temperature), 1.0)
    return feat._replace(soft=_strip_terms(params, feat.r, feat.rx, feat.ry, feat.c, _Relax(t)))


# --------------------------------------------------------------------------- one tick

def _spin_scale(params, feat, uz, M):
    up = _f(params.spin_thre_upper)
    lo = _f(params.spin_thre_lower)
    den = up - lo
    degenerate = den == 0
    den_safe = jnp.where(degenerate, 1.0, den)

    def scale(d):
        ratio = jnp.where(degenerate, 0.0, jnp.clip((d - lo) / den_safe, 0.0, 1.0))
        return jnp.where(d <= up, ratio, 1.0)

    big = jnp.abs(uz) > SPIN_GATE * M
    return jnp.where(big & (uz < 0), scale(feat.spin_d_cw),
                     jnp.where(big & (uz > 0), scale(feat.spin_d_ccw), 1.0))


def _alarm(params, feat, ux, uy, M):
    """The alarm volume (0 when silent); exact, carries no gradient."""
    sg = jax.lax.stop_gradient
    ux, uy, M = sg(ux), sg(uy), sg(M)
    up = sg(_f(params.alarm_thre_upper))
    lo = sg(_f(params.alarm_thre_lower))
    vmax = sg(_f(params.alarm_volume))
    dc, ac = feat.crit_d, feat.crit_a
    front = (jnp.abs(jnp.sin(ac) * dc) <= FB_STRIP) & (jnp.cos(ac) * ux > 0)
    side = (jnp.abs(jnp.cos(ac) * dc) <= LR_STRIP) & (jnp.sin(ac) * uy > 0)
    (fa, fb), (sa, sb) = ALARM_FRONT, ALARM_SIDE
    up = jnp.where(front, up * (fa * jnp.abs(ux / M) + fb), jnp.where(side, up * (sa * jnp.abs(uy / M) + sb), up))
    vol = jnp.clip((up - dc) / (up - lo), 0.0, vmax)  # +-inf clip to the ends; NaN stays NaN
    return jnp.where(vol > ALARM_SOUNDS, vol, 0.0)    # NaN > 0.05 is false: silent


def tick_prepared(params, state: ControllerState, features: ScanFeatures, usr, odom, mode,
                  override=False, temperature=0.0, smooth_only=False):
    """One control tick from a prepared scan; see :func:`tick`.

    A Python-number temperature traces one form only (exact at 0, smooth above). A traced
    temperature traces both and selects with ``jnp.where(T > 0, smooth, exact)``: the exact
    branch is the very computation of the static ``T == 0`` path, and the smooth one runs
    at a safe temperature (1) when unused, so gradients at ``T == 0`` are finite. With
    ``smooth_only`` a traced temperature traces the smooth form alone (it must then be > 0:
    a tuner's schedule that never reaches the exact form), at about half the cost.
    """
    static = _static_temperature(temperature)
    if static is not None:
        relax = _Relax(None if static <= 0.0 else static)
        return _tick(params, state, features, usr, odom, mode, override, relax)
    t = _f(temperature)
    if smooth_only:
        return _tick(params, state, features, usr, odom, mode, override, _Relax(t))
    on = t > 0
    hard = _tick(params, state, features, usr, odom, mode, override, _Relax(None))
    soft = _tick(params, state, features, usr, odom, mode, override, _Relax(jnp.where(on, t, 1.0)))
    return jax.tree.map(lambda a, b: jnp.where(on, a, b), soft, hard)


def strip_sums_reference(params, feat: ScanFeatures, thr, ux, uy, M, relax):
    """Step 3's sums, the reference form: beam by beam, exact or smooth (``relax``).

    Returns ``(sum_x, nx, sum_y, ny)``: ``sum_x = sum c d^2`` and ``nx`` the count over the beams
    taking part in the front/back strip with ``c * ux > 0``, likewise ``sum_y = sum s d^2`` and
    ``ny`` for the left/right strip with ``s * uy > 0``; ``d = 1/r_pad - 1/thr`` (the magnitude
    is ``eta * d^2``). A beam takes part when it is valid and ``r_pad <= thr``. Smooth, every
    test is its logistic gate and the counts are sums of gates. Exact, a beam that does not
    take part adds 0 even where ``d`` is not finite (``thr`` NaN or 0), as the node skips it.
    """
    if relax.kind == "hard":
        r_pad, inv_r = feat.r_pad, feat.inv_r_pad
        in_fb, in_lr = feat.fb_strip.astype(r_pad.dtype), feat.lr_strip.astype(r_pad.dtype)
    else:   # the scan's smooth terms, from prepare_scan when it was given the temperature
        soft = feat.soft if feat.soft is not None else _strip_terms(params, feat.r, feat.rx, feat.ry, feat.c, relax)
        r_pad, inv_r, in_fb, in_lr = soft
    valid = feat.valid.astype(r_pad.dtype)
    part = valid * relax.gate(r_pad <= thr, thr - r_pad, 1.0)
    d = inv_r - 1.0 / thr
    d2 = d * d
    cux = feat.c * ux
    suy = feat.s * uy
    gx = part * in_fb * relax.gate(cux > 0, cux, M)
    gy = part * in_lr * relax.gate(suy > 0, suy, M)
    tx = gx * feat.c * d2
    ty = gy * feat.s * d2
    if relax.kind == "hard":
        tx = jnp.where(gx > 0, tx, 0.0)
        ty = jnp.where(gy > 0, ty, 0.0)
    return jnp.sum(tx), jnp.sum(gx), jnp.sum(ty), jnp.sum(gy)


def strip_sums_split(sp: SplitFeatures, thr, ux, uy):
    """The exact form of :func:`strip_sums_reference` by the beam split of :class:`StripSplit`
    (valid while ``sp.ok``): the far beams tested one by one, the near ones from their
    per-scan moments, since over them sum c (1/r - 1/thr)^2 = sum c/r^2 - (2/thr) sum c/r +
    (1/thr^2) sum c (every near beam in its strip takes part while ``thr >= sp.floor``). The
    far beams come in rows of 8 lanes and add up by ``reductions.lane_sums``, in an order fixed
    by the shape alone, whatever the batch."""
    it = 1.0 / thr

    def far(r_pad, inv, w, u):
        g = (r_pad <= thr) & (w * u > 0)
        d = inv - it
        return reductions.lane_sums(jnp.where(g, w * (d * d), 0.0), g.astype(d.dtype))

    def near(pos, neg, u):
        m = jnp.where(u > 0, pos, jnp.where(u < 0, neg, jnp.zeros_like(pos)))
        m = jnp.where(thr >= sp.floor, m, jnp.zeros_like(m))   # NaN thr: no beam takes part
        return m[0] - it * (2.0 * m[1] - it * m[2]), m[3]

    fx, nx = far(sp.fb_r_pad, sp.fb_inv, sp.fb_c, ux)
    fy, ny = far(sp.lr_r_pad, sp.lr_inv, sp.lr_s, uy)
    gx, mx = near(sp.fb_pos, sp.fb_neg, ux)
    gy, my = near(sp.lr_pos, sp.lr_neg, uy)
    return fx + gx, nx + mx, fy + gy, ny + my


def _strip_sums(params, feat: ScanFeatures, thr, ux, uy, M, relax):
    """Step 3's sums as the tick computes them: exact by the beam split (:func:`strip_sums_split`)
    when the scan was prepared with one and the parameters allow it, else
    :func:`strip_sums_reference`."""
    if relax.kind != "hard" or feat.split is None:
        return strip_sums_reference(params, feat, thr, ux, uy, M, relax)
    ok = feat.split.ok
    reference = lambda a: strip_sums_reference(params, feat, *a, M, relax)
    if isinstance(ok, bool):
        return strip_sums_split(feat.split, thr, ux, uy) if ok else reference((thr, ux, uy))
    # the parameters are traced: a real branch while they are shared by the batch (a select
    # of both where vmap batches them)
    return jax.lax.cond(ok, lambda a: strip_sums_split(feat.split, *a), reference, (thr, ux, uy))


def _tick(params, state, features, usr, odom, mode, override, relax):
    feat = features
    usr = _f(usr)
    odom = _f(odom)
    ux, uy, uz = usr[0], usr[1], usr[2]
    br = _f(params.ball_radius)
    M = _f(params.max_speed) / br
    vx = odom[0] / br
    vy = odom[1] / br
    eta = _f(params.eta)
    zeta = _f(params.zeta)
    eps = _f(params.epsilon)
    fb = _f(params.FB_coef)
    lr = _f(params.LR_coef)
    old = _f(state.old)

    # 1. speed-scaled influence radius
    thr = influence_radius(params, _safe_norm2(vx, vy) / M)

    # 2-3. padded range, participation, strips, magnitudes: fx = sum c * (-FB_coef * m),
    # m = eta * d2, d = 1/r - 1/thr, over the beams taking part in each strip
    sum_x, nx, sum_y, ny = _strip_sums(params, feat, thr, ux, uy, M, relax)
    fx = -fb * eta * sum_x
    fy = -lr * eta * sum_y

    # 4. average (N + 1) and saturate
    fx = relax.clip1(fx / (nx + 1.0))
    fy = relax.clip1(fy / (ny + 1.0))

    # 5. ideal command
    ix = ux + fx * relax.abs(ux, M)
    iy = uy + fy * relax.abs(uy, M)

    # 6. speed-tracking cascade: never accelerate
    def cascade(z, v, i):
        same = relax.gate(v * i > 0, v * i, M * M)
        slower = relax.gate(jnp.abs(v) < jnp.abs(i), relax.abs(i, M) - relax.abs(v, M), M)
        z_eff = z * (1.0 - same * slower)
        return i - z_eff * (v - i)

    cx = cascade(fb * zeta, vx, ix)
    cy = cascade(lr * zeta, vy, iy)

    # 7. low-pass
    sx = cx - eps * (cx - old[0])
    sy = cy - eps * (cy - old[1])

    # 8. spin
    uz_out = uz * _spin_scale(params, feat, uz, M)

    # modes, empty scan, override
    mode = jnp.asarray(mode)
    assist = (mode == 2) | (mode == 3)
    passthru = (~assist) | feat.empty | jnp.asarray(override, dtype=bool)
    u2 = jnp.stack([ux, uy])
    ideal = jnp.where(passthru, u2, jnp.stack([ix, iy]))
    corrected = jnp.where(passthru, u2, jnp.stack([cx, cy]))
    smoothed = jnp.where(passthru, u2, jnp.stack([sx, sy]))
    vel = jnp.where(passthru, usr, jnp.stack([sx, sy, uz_out]))
    alarm_on = (mode == 1) | (mode == 3)
    alarm = jnp.where(alarm_on, _alarm(params, feat, ux, uy, M), 0.0)

    def no_nan(x):
        return jnp.where(jnp.isnan(x), 0.0, x)

    new_old = jnp.where(jnp.isfinite(smoothed), smoothed, 0.0)
    out = TickOutput(vel_cmd=no_nan(vel), force_ideal=no_nan(ideal), force_corrected=no_nan(corrected),
                     force_smoothed=no_nan(smoothed), alarm=no_nan(alarm))
    return ControllerState(old=new_old), out


def tick(params, state: ControllerState, ranges, angles, usr, odom, mode, override=False,
         temperature=0.0):
    """One control tick of the node (onboard.md), ``= tick_prepared(prepare_scan(...))``.

    Args:
      params: :class:`pure_jax.params.ControllerParams` (scalars, or traced).
      state: :class:`ControllerState` (the node's memory).
      ranges, angles: (N,) the latest scan (m, rad, robot frame); NaN/inf beams allowed.
      usr: (3,) the rider's command (ux, uy, uz), rad/s of the ball.
      odom: (2,) measured velocity, m/s, robot frame (divided by ball_radius inside).
      mode: smc_mode 0..3 (int, may be traced).
      override: the rider's override held (bool, may be traced).
      temperature: 0 for the exact node, > 0 for the smooth relaxation (may be traced).

    Returns:
      ``(new_state, TickOutput)``.
    """
    feat = prepare_scan(params, ranges, angles)
    return tick_prepared(params, state, feat, usr, odom, mode, override, temperature)
