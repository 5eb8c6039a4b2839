"""The onboard controller, tick by tick: worked examples from onboard.md, by hand.

Unless said otherwise the examples use ball_radius = 0.1 m and max_speed = 1 m/s, so
M = max_speed / ball_radius = 10 rad/s and odom (m/s) becomes v = 10 * odom (rad/s);
with odom = 0: s_norm = 0 and thr = dist_thre_upper * (0 + 0.5) = 2 * 0.5 = 1.0 m.
Every scan is padded with NaN beams to 8 beams (one compiled function for all examples;
NaN beams take no part, so this also checks they change nothing).
"""
import functools
import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from pure_jax.papf import ControllerState, init_state, prepare_scan, tick, tick_prepared
from pure_jax.params import controller_params

N_BEAMS = 8
P = controller_params({"ball_radius": 0.1})  # M = 10 rad/s
M = 10.0

TICK = jax.jit(tick)                                             # everything traced (T too)
TICK_HARD = jax.jit(functools.partial(tick, temperature=0.0))    # static exact branch
TICK_VMAP = jax.jit(jax.vmap(tick, in_axes=(None, 0, 0, 0, 0, 0, 0, 0, 0)))


def scan(*beams, n=N_BEAMS):
    """(angle, range) beams, NaN-padded to n beams."""
    r = np.full(n, np.nan, np.float32)
    a = np.linspace(-3.0, 3.0, n).astype(np.float32)
    for i, (ang, rng) in enumerate(beams):
        a[i], r[i] = ang, rng
    return r, a


def run(beams, usr, odom=(0.0, 0.0), mode=3, params=P, old=(0.0, 0.0), override=False, temperature=0.0):
    r, a = scan(*beams)
    st, out = TICK(params, ControllerState(jnp.asarray(old, jnp.float32)), r, a, jnp.asarray(usr, jnp.float32),
                   jnp.asarray(odom, jnp.float32), mode, override, temperature)
    return np.asarray(st.old, np.float64), {k: np.asarray(v, np.float64) for k, v in out._asdict().items()}


def close(a, b, tol=1e-5):
    np.testing.assert_allclose(np.asarray(a, np.float64), np.asarray(b, np.float64), rtol=tol, atol=tol)


FAR = (3.1, 7.0)  # a beam straight behind at the maximum range: keeps the scan non-empty, no force


# --------------------------------------------------------------------------- steps 1-5

def test_single_front_beam_and_the_plus_one():
    # beam at 0 rad, raw r = 1.2: ry = 0 -> |ry| <= 0.2, c = 1 >= 0 -> padded r = 1.2 - (0.2 + 0.1) = 0.9
    # 0.9 <= thr = 1.0: m = eta * (1/0.9 - 1/1)^2 = 5 * (1/9)^2 = 5/81
    # front strip (|ry| = 0 <= 0.15, c * ux = 5 > 0): fx = 1 * (-0.25 * 5/81), nx = 1
    # average with the +1: fx / (1 + 1) = -1.25/162
    # ix = ux + fx * |ux| = 5 * (1 - 1.25/162) = 4.961419753
    # cascade at vx = 0: vx * ix = 0, not > 0 -> zx = 0.25 * 1 stays: cx = ix - 0.25 * (0 - ix) = 1.25 ix
    # low-pass from old = 0: sx = cx - 0.96 * (cx - 0) = 0.04 cx
    old, out = run([(0.0, 1.2)], (5.0, 0.0, 0.0))
    ix = 5 * (1 - 1.25 / 162)
    close(out["force_ideal"], [ix, 0.0])
    close(out["force_corrected"], [1.25 * ix, 0.0])
    close(out["force_smoothed"], [0.04 * 1.25 * ix, 0.0])
    close(out["vel_cmd"], [0.04 * 1.25 * ix, 0.0, 0.0])
    close(old, [0.04 * 1.25 * ix, 0.0])


def test_threshold_just_inside_and_outside():
    # second beam at a = 0.1 rad: c = cos 0.1, s = sin 0.1; raw r = 1.29 -> ry = 0.1288 (<= 0.15, <= 0.2)
    # padded r = 1.29 - 0.3 = 0.99 <= thr = 1 -> takes part: m2 = 5 * (1/0.99 - 1)^2, nx = 2
    # fx = (-0.25 * 5/81 + c * (-0.25 * m2)) / (2 + 1)
    c = math.cos(0.1)
    m1, m2 = 5 / 81, 5 * (1 / 0.99 - 1) ** 2
    fx_in = (-0.25 * m1 + c * (-0.25 * m2)) / 3
    _, out = run([(0.0, 1.2), (0.1, 1.29)], (5.0, 0.0, 0.0))
    close(out["force_ideal"][0], 5 + fx_in * 5)
    # raw r = 1.31 -> padded 1.01 > thr: left out, the first beam alone (fx = -0.25 * m1 / 2)
    _, out = run([(0.0, 1.2), (0.1, 1.31)], (5.0, 0.0, 0.0))
    close(out["force_ideal"][0], 5 + (-0.25 * m1 / 2) * 5)


def test_threshold_grows_with_speed():
    # odom (0.3, 0.4) m/s -> v = (3, 4) rad/s, |v| = 5, s_norm = 5 / 10 = 0.5 -> thr = 2 * (0.5 + 0.5) = 2.0
    # beam at 0 rad, raw 2.0 -> padded 1.7 <= 2: m = 5 * (1/1.7 - 1/2)^2 (out of range at odom 0: 1.7 > 1)
    # ux = 5: fx = -0.25 m / 2; ix = 5 + 5 fx. vx = 3, ix > 3: same way and slower -> zx = 0: cx = ix
    m = 5 * (1 / 1.7 - 0.5) ** 2
    ix = 5 + 5 * (-0.25 * m / 2)
    _, out = run([(0.0, 2.0)], (5.0, 0.0, 0.0), odom=(0.3, 0.4))
    close(out["force_ideal"][0], ix)
    close(out["force_corrected"][0], ix)
    _, out = run([(0.0, 2.0)], (5.0, 0.0, 0.0), odom=(0.0, 0.0))
    close(out["force_ideal"][0], 5.0)


def test_support_by_hand_and_beams_beyond_it_change_nothing():
    # P: dist_thre_upper 2, padding 0.2, max_speed 1 m/s, spin_thre_upper 0, alarm_thre_upper 0.33.
    # at 0.5 m/s: thr = 2 * (0.5 / 1 + 0.5) = 2.0; pad = 0.2 + 0.1 = 0.3; force reach 2.3 m;
    # spin reach sqrt(0.4^2 + 0^2) = 0.4 m; alarm reach 5 * 0.33 + 0.3 = 1.95 m
    from pure_jax.papf import support

    sup = support(P, 0.5)
    close([sup.thr, sup.pad, sup.force, sup.spin, sup.alarm], [2.0, 0.3, 2.3, 0.4, 1.95])
    assert (sup.fb_half, sup.lr_half) == (0.15, 0.5)
    close(support(P, 0.0).thr, 1.0)
    close(support(P._replace(spin_thre_upper=jnp.float32(0.3)), 0.0).spin, 0.5)   # sqrt(0.16 + 0.09)
    # at odom (0.5, 0) m/s a front beam (0 rad) just inside the force reach takes part (padded
    # 2.29 - 0.3 = 1.99 <= 2), one just beyond it does not (padded 2.01)
    usr = (5.0, 0.0, 0.0)
    _, ref = run([FAR], usr, odom=(0.5, 0.0))
    _, inside = run([(0.0, 2.29), FAR], usr, odom=(0.5, 0.0))
    _, beyond = run([(0.0, 2.31), FAR], usr, odom=(0.5, 0.0))
    assert abs(inside["force_ideal"][0] - ref["force_ideal"][0]) > 1e-6
    close(beyond["force_ideal"], ref["force_ideal"], tol=0.0)


def test_front_strip_edge():
    # eta = 1. beam at a = 0.2: c = cos 0.2 = 0.980067, s = sin 0.2 = 0.198669
    # inside: r = 0.14 / s -> ry = 0.14 <= 0.15, rx = 0.6906 (> 0.5: not in the side strip)
    #   padded r = r - 0.3 (|ry| <= 0.2, c >= 0); m = (1/(r - 0.3) - 1)^2; fx = c * (-0.25 m) / 2
    # outside: r = 0.16 / s -> ry = 0.16 > 0.15: takes part (padded 0.505 <= 1) but in no strip: fx = 0
    p = P._replace(eta=1.0)
    c, s = math.cos(0.2), math.sin(0.2)
    r = 0.14 / s
    m = (1 / (r - 0.3) - 1) ** 2
    _, out = run([(0.2, r)], (5.0, 0.0, 0.0), params=p)
    close(out["force_ideal"][0], 5 + 5 * (c * (-0.25 * m) / 2))
    _, out = run([(0.2, 0.16 / s)], (5.0, 0.0, 0.0), params=p)
    close(out["force_ideal"][0], 5.0)


def test_side_strip_edge_and_braking_cascade():
    # odom (0.5, 0) -> vx = 5, s_norm = 0.5 -> thr = 2.0. usr = (0, 2, 0).
    # beam at a = 1.2: c = 0.362358, s = 0.932039. inside: rx = 0.49 -> r = 0.49 / c = 1.35226,
    #   ry = 1.2604 (> 0.2: no padding, > 0.15: not front), s * uy > 0: m = 5 * (1/r - 1/2)^2,
    #   fy = s * (-1.0 * m) / (1 + 1); iy = 2 + 2 fy; cascade y: vy = 0 -> zy = 1 * 1: cy = 2 iy
    # x: ux = 0 -> ix = 0; vx * ix = 0 -> zx = 0.25 stays: cx = 0 - 0.25 * (5 - 0) = -1.25
    c, s = math.cos(1.2), math.sin(1.2)
    r = 0.49 / c
    m = 5 * (1 / r - 0.5) ** 2
    iy = 2 + 2 * (s * (-m) / 2)
    _, out = run([(1.2, r)], (0.0, 2.0, 0.0), odom=(0.5, 0.0))
    close(out["force_ideal"], [0.0, iy])
    close(out["force_corrected"], [-1.25, 2 * iy])
    # outside: rx = 0.51 -> no force: iy = 2
    _, out = run([(1.2, 0.51 / c)], (0.0, 2.0, 0.0), odom=(0.5, 0.0))
    close(out["force_ideal"], [0.0, 2.0])
    # the sign gate: uy = -2 (away from the point) -> no force
    _, out = run([(1.2, r)], (0.0, -2.0, 0.0), odom=(0.5, 0.0))
    close(out["force_ideal"], [0.0, -2.0])


def test_padding_front_and_back():
    # front: a = 0, r = 0.8 -> padded 0.8 - (0.2 + 0.1) = 0.5: m = 5 (2 - 1)^2 = 5; fx = -0.25*5/2 = -0.625
    #   ix = 5 + (-0.625) * 5 = 1.875
    _, out = run([(0.0, 0.8)], (5.0, 0.0, 0.0))
    close(out["force_ideal"][0], 1.875)
    # back: a = pi, r = 0.8, ux = -5: c = -1 < 0 -> padded 0.8 - 0.2 = 0.6: m = 5 (1/0.6 - 1)^2 = 20/9
    #   c * ux = 5 > 0: fx = -1 * (-0.25 * 20/9) / 2 = 5/18; ix = -5 + (5/18) * 5 = -3.6111
    _, out = run([(math.pi, 0.8)], (-5.0, 0.0, 0.0))
    close(out["force_ideal"][0], -5 + 25 / 18)
    # the point behind never slows forward motion (c * ux < 0)
    _, out = run([(math.pi, 0.8)], (5.0, 0.0, 0.0))
    close(out["force_ideal"][0], 5.0)


def test_saturation_and_average_of_two():
    # a = 0, r = 0.5 -> padded 0.2: m = 5 (5 - 1)^2 = 80; fx = -0.25 * 80 / 2 = -10 -> clip -1 -> ix = 5 - 5 = 0
    _, out = run([(0.0, 0.5)], (5.0, 0.0, 0.0))
    close(out["force_ideal"][0], 0.0)
    # two beams at 0.8 (a = 0 and a = 0.05, ry = 0.04 -> both padded 0.5): each c * (-1.25); / (2 + 1)
    c = math.cos(0.05)
    _, out = run([(0.0, 0.8), (0.05, 0.8)], (5.0, 0.0, 0.0))
    close(out["force_ideal"][0], 5 + 5 * ((-1.25 - c * 1.25) / 3))


def test_zero_and_negative_padded_range():
    # a = 0, raw r = 0.1 -> padded -0.2: the node computes m = 5 (1/(-0.2) - 1)^2 = 180 > 0: saturates
    _, out = run([(0.0, 0.1)], (5.0, 0.0, 0.0))
    close(out["force_ideal"][0], 0.0)
    # raw r = 0: padded -0.3, m = 5 (-10/3 - 1)^2 = 93.9: saturates too; all finite
    _, out = run([(0.0, 0.0), (0.0, -1.0)], (5.0, 0.0, 0.0))
    close(out["force_ideal"][0], 0.0)
    for v in out.values():
        assert np.all(np.isfinite(v))


# --------------------------------------------------------------------------- step 6

@pytest.mark.parametrize("odom_x, cx", [
    (0.2, 5.0),                  # vx = 2: same way, slower -> zx = 0: cx = ix = 5
    (0.8, 5 - 0.25 * (8 - 5)),   # vx = 8: faster -> zx = 0.25: cx = 5 - 0.25 (8 - 5) = 4.25
    (-0.2, 5 - 0.25 * (-2 - 5)),  # vx = -2: opposite -> cx = 5 - 0.25 (-2 - 5) = 6.75
    (0.0, 5 - 0.25 * (0 - 5)),   # vx = 0: product 0, gate stays open, loop applies: 6.25
    (0.5, 5.0),                  # vx = 5 = ix: not slower -> zx = 0.25: 5 - 0.25 * 0 = 5
])
def test_cascade_gate(odom_x, cx):
    _, out = run([FAR], (5.0, 0.0, 0.0), odom=(odom_x, 0.0))
    close(out["force_ideal"][0], 5.0)
    close(out["force_corrected"][0], cx)


# --------------------------------------------------------------------------- step 7

def test_filter_memory_over_ticks():
    # constant cx = 6.25 (ux = 5, vx = 0, no obstacle): sx_k = cx - 0.96 (cx - sx_{k-1}) = cx (1 - 0.96^k)
    old = (0.0, 0.0)
    for k in range(1, 6):
        old, out = run([FAR], (5.0, 0.0, 0.0), old=old)
        close(out["force_smoothed"][0], 6.25 * (1 - 0.96 ** k))
        close(old[0], 6.25 * (1 - 0.96 ** k))
    # from old = (2, -1): sx = 6.25 - 0.96 (6.25 - 2); sy: uy = 0 -> cy = 0: sy = 0 - 0.96 (0 - (-1)) = -0.96
    old, out = run([FAR], (5.0, 0.0, 0.0), old=(2.0, -1.0))
    close(out["vel_cmd"][:2], [6.25 - 0.96 * 4.25, -0.96])
    close(old, [6.25 - 0.96 * 4.25, -0.96])


# --------------------------------------------------------------------------- modes

def test_modes():
    # usr = (5, 2, -3); front beam a = 0, r = 0.8: padded 0.5 -> ix = 1.875 (as above), rx = 0.8 > 0.5: iy = 2
    # assisted: cx = 1.25 * 1.875 (vx = 0, loop applies), cy = 2 - 1 * (0 - 2) = 4; sx = 0.04 cx, sy = 0.04 * 4
    # spin: |uz| = 3 > 0.05 * 10, d_cw = 7 (no sample) > spin_thre_upper = 0: unscaled -3
    # alarm: dc = 0.5, ac = 0, |sin 0 * dc| = 0 <= 0.15, cos 0 * ux > 0: up = 0.33 (|5/10| + 1.2) = 0.561
    #   volume = clip((0.561 - 0.5) / (0.561 - 0.25), 0, 1) = 0.061 / 0.311 = 0.19614 > 0.05: sounds
    usr = (5.0, 2.0, -3.0)
    vol = (0.561 - 0.5) / (0.561 - 0.25)
    assisted = [0.04 * 1.25 * 1.875, 0.04 * 4.0, -3.0]
    for mode, vel, alarm in [(0, list(usr), 0.0), (1, list(usr), vol), (2, assisted, 0.0), (3, assisted, vol)]:
        old, out = run([(0.0, 0.8)], usr, mode=mode)
        close(out["vel_cmd"], vel)
        close(out["alarm"], alarm)
        if mode < 2:  # pass-through: the three stages are usr's x, y, and so is the memory
            for k in ("force_ideal", "force_corrected", "force_smoothed"):
                close(out[k], usr[:2])
            close(old, usr[:2])
        else:
            close(out["force_ideal"], [1.875, 2.0])
            close(out["force_corrected"], [1.25 * 1.875, 4.0])


def test_override_passes_usr_and_keeps_the_alarm():
    usr = (5.0, 2.0, -3.0)
    old, out = run([(0.0, 0.8)], usr, mode=3, override=True)
    close(out["vel_cmd"], usr)
    close(out["force_smoothed"], usr[:2])
    close(old, usr[:2])
    close(out["alarm"], (0.561 - 0.5) / (0.561 - 0.25))


def test_modes_batch_under_vmap():
    r, a = scan((0.0, 0.8))
    modes = jnp.arange(4, dtype=jnp.int32)
    b = lambda x: jnp.broadcast_to(jnp.asarray(x, jnp.float32), (4,) + np.shape(x))
    st, out = TICK_VMAP(P, ControllerState(b([0.0, 0.0])), b(r), b(a), b([5.0, 2.0, -3.0]), b([0.0, 0.0]),
                        modes, jnp.zeros(4, bool), jnp.zeros(4))
    for m in range(4):
        _, single = run([(0.0, 0.8)], (5.0, 2.0, -3.0), mode=m)
        close(out.vel_cmd[m], single["vel_cmd"])
        close(out.alarm[m], single["alarm"])


# --------------------------------------------------------------------------- NaN, inf, empty

def test_nan_and_inf_beams_add_nothing():
    _, ref = run([(0.0, 1.2)], (5.0, 2.0, 0.0))
    _, out = run([(0.0, 1.2), (0.05, np.nan), (-0.05, np.inf), (0.0, np.inf), (1.57, np.inf), (1.2, np.nan)],
                 (5.0, 2.0, 0.0))
    for k in ref:
        close(out[k], ref[k])


def test_minus_inf_beam_makes_no_force_but_is_the_critical_point():
    # -inf passes r <= thr but its end point is infinite: in no strip. As the critical point
    # dc = -inf: (up - dc) / (up - lo) = +inf -> clipped to alarm_volume = 1.
    _, ref = run([(0.0, 1.2)], (5.0, 2.0, 0.0), mode=2)
    _, out = run([(0.0, 1.2), (0.0, -np.inf), (1.0, -np.inf)], (5.0, 2.0, 0.0), mode=3)
    for k in ("vel_cmd", "force_ideal", "force_corrected", "force_smoothed"):
        close(out[k], ref[k])
    close(out["alarm"], 1.0)


def test_empty_scan_passes_usr():
    usr = (5.0, -2.0, 1.5)
    old, out = run([], usr, mode=3)        # all 8 beams NaN: an empty scan
    close(out["vel_cmd"], usr)
    close(out["force_ideal"], usr[:2])
    close(old, usr[:2])
    close(out["alarm"], 0.0)  # dc = 7: (0.33 - 7) / 0.08 < 0
    # a scan of length 0
    st, o = tick(P, init_state(), jnp.zeros((0,)), jnp.zeros((0,)), jnp.asarray(usr), jnp.zeros(2), 3)
    close(o.vel_cmd, usr)
    # only +inf beams is not empty: assisted (cx = 1.25 * 5 at vx = 0, sx = 0.04 cx)
    _, out = run([(0.0, np.inf)], (5.0, 0.0, 0.0))
    close(out["vel_cmd"], [0.04 * 6.25, 0.0, 0.0])


def test_nan_output_components_sent_as_zero():
    old, out = run([(0.0, 1.2)], (np.nan, 2.0, np.nan), mode=0)
    close(out["vel_cmd"], [0.0, 2.0, 0.0])
    assert np.all(np.isfinite(old))
    old, out = run([(0.0, 1.2)], (5.0, 2.0, 0.0), odom=(np.nan, 0.0), mode=3)
    assert np.all(np.isfinite(out["vel_cmd"])) and np.all(np.isfinite(old))


# --------------------------------------------------------------------------- spin

PS = P._replace(spin_thre_upper=0.5, spin_thre_lower=0.1)


@pytest.mark.parametrize("angle, r, uz, expected", [
    # front-right a = -0.5: rx = 0.35 cos 0.5 = 0.3072 in (0.1, 0.4), s < 0: clockwise sample
    #   |ry| = 0.35 sin 0.5 = 0.16780 <= upper 0.5 (padded 0.35 - 0.3 = 0.05 < 7)
    #   uz = -5 (clockwise, |uz| > 0.5): scale = (0.16780 - 0.1) / (0.5 - 0.1)
    (-0.5, 0.35, -5.0, -5.0 * (0.35 * math.sin(0.5) - 0.1) / 0.4),
    (-0.5, 0.35, 5.0, 5.0),     # counter-clockwise: no ccw sample, d = 7 > 0.5: unscaled
    (-0.5, 0.35, -0.4, -0.4),   # |uz| = 0.4 <= 0.05 * M = 0.5: unscaled
    (0.5, 0.35, 5.0, 5.0 * (0.35 * math.sin(0.5) - 0.1) / 0.4),   # mirrored: front-left, ccw
    (0.5, 0.35, -5.0, -5.0),
    # back-left a = pi - 0.5: rx = -0.3072 in (-0.4, -0.1), s > 0: clockwise
    (math.pi - 0.5, 0.35, -5.0, -5.0 * (0.35 * math.sin(0.5) - 0.1) / 0.4),
    # a = -1.35, r = 1: rx = 0.219, |ry| = 0.9757 > upper: unscaled
    (-1.35, 1.0, -5.0, -5.0),
    # a = -0.2, r = 0.32: |ry| = 0.0636 < lower 0.1: clip -> 0, clockwise spin stopped
    (-0.2, 0.32, -5.0, 0.0),
])
def test_spin_scaling(angle, r, uz, expected):
    _, out = run([(angle, r)], (0.0, 0.0, uz), params=PS)
    close(out["vel_cmd"][2], expected)


def test_spin_defaults_unscaled_and_degenerate_thresholds_finite():
    _, out = run([(-0.5, 0.35)], (0.0, 0.0, -5.0))
    close(out["vel_cmd"][2], -5.0)
    p = P._replace(spin_thre_upper=0.3, spin_thre_lower=0.3)  # d = 0.1678 <= 0.3, (d - lo) / 0 -> 0
    _, out = run([(-0.5, 0.35)], (0.0, 0.0, -5.0), params=p)
    close(out["vel_cmd"][2], 0.0)


# --------------------------------------------------------------------------- alarm

def test_alarm_front_widened_threshold():
    # dc = 0.5 (a = 0, raw 0.8), ux = 5: up = 0.33 (0.5 + 1.2) = 0.561: volume 0.061 / 0.311
    _, out = run([(0.0, 0.8)], (5.0, 0.0, 0.0), mode=1)
    close(out["alarm"], 0.061 / 0.311)
    # ux = 0 or backwards: up stays 0.33 < dc: silent
    for ux in (0.0, -5.0):
        _, out = run([(0.0, 0.8)], (ux, 0.0, 0.0), mode=1)
        close(out["alarm"], 0.0)
    # volume 0.03 <= 0.05: silent. dc = 0.561 - 0.03 * 0.311 -> raw r = dc + 0.3
    _, out = run([(0.0, 0.561 - 0.03 * 0.311 + 0.3)], (5.0, 0.0, 0.0), mode=1)
    close(out["alarm"], 0.0)
    # volume above alarm_volume = 0.5 is clipped: raw 0.5 -> dc = 0.2: (0.561 - 0.2) / 0.311 = 1.16 -> 0.5
    _, out = run([(0.0, 0.5)], (5.0, 0.0, 0.0), mode=1, params=P._replace(alarm_volume=0.5))
    close(out["alarm"], 0.5)


def test_alarm_side_widened_threshold():
    # a = pi/2, r = 0.5: ry = 0.5 (> 0.2: no padding) -> dc = 0.5; |sin * dc| = 0.5 > 0.15;
    # |cos * dc| ~ 0 <= 0.5 and sin * uy > 0 (uy = 5): up = 0.33 (4 * 0.5 + 1) = 0.99
    # volume = (0.99 - 0.5) / (0.99 - 0.25) = 0.49 / 0.74
    _, out = run([(math.pi / 2, 0.5)], (0.0, 5.0, 0.0), mode=3)
    close(out["alarm"], 0.49 / 0.74)
    _, out = run([(math.pi / 2, 0.5)], (0.0, -5.0, 0.0), mode=3)
    close(out["alarm"], 0.0)
    # the critical point is the smallest *padded* range: a front beam at 0.75 (padded 0.45) beats the
    # side beam at 0.5: dc = 0.45, ac = 0, ux = 0 and uy = 5: |cos 0 * 0.45| <= 0.5 but sin 0 * uy = 0: up = 0.33
    _, out = run([(math.pi / 2, 0.5), (0.0, 0.75)], (0.0, 5.0, 0.0), mode=3)
    close(out["alarm"], 0.0)


# --------------------------------------------------------------------------- structure

def random_scans(key, n_cases, n_beams=48):
    k1, k2, k3, k4, k5 = jax.random.split(key, 5)
    pool = jnp.array([np.nan, np.inf, -np.inf, 0.0, -0.0, -0.5, 0.3, 0.2, 1e-8, 7.0], jnp.float32)
    r = jax.random.uniform(k1, (n_cases, n_beams), minval=0.05, maxval=3.0)
    special = jax.random.choice(k2, pool, (n_cases, n_beams))
    r = jnp.where(jax.random.uniform(k3, (n_cases, n_beams)) < 0.3, special, r)
    a = jnp.broadcast_to(jnp.linspace(-np.pi, np.pi, n_beams, endpoint=False), (n_cases, n_beams))
    usr = jax.random.uniform(k4, (n_cases, 3), minval=-10, maxval=10)
    odom = jax.random.uniform(k5, (n_cases, 2), minval=-1.2, maxval=1.2)
    return r, a, usr, odom


@pytest.mark.slow
def test_split_equals_tick_and_static_equals_traced():
    r, a, usr, odom = random_scans(jax.random.PRNGKey(0), 64)
    st = ControllerState(jnp.ones((64, 2)))
    modes = jnp.full((64,), 3, jnp.int32)
    f_t = jax.jit(jax.vmap(lambda *x: tick(P, *x, temperature=jnp.float32(0.0))))
    f_h = jax.jit(jax.vmap(lambda *x: tick(P, *x)))
    f_split = jax.jit(jax.vmap(lambda s, r, a, u, o, m: tick_prepared(P, s, prepare_scan(P, r, a), u, o, m)))
    s1, o1 = f_t(st, r, a, usr, odom, modes)
    s2, o2 = f_h(st, r, a, usr, odom, modes)
    s3, o3 = f_split(st, r, a, usr, odom, modes)
    for x, y, z in zip(jax.tree.leaves((s1, o1)), jax.tree.leaves((s2, o2)), jax.tree.leaves((s3, o3))):
        np.testing.assert_array_equal(np.asarray(x), np.asarray(y))   # bit for bit at T = 0
        np.testing.assert_array_equal(np.asarray(y), np.asarray(z))


@pytest.mark.parametrize("temperature", [0.0, 0.05])
@pytest.mark.slow
def test_never_nan_whatever_the_scan(temperature):
    n = 256
    r, a, usr, odom = random_scans(jax.random.PRNGKey(1), n)
    key = jax.random.PRNGKey(2)
    u = jax.random.uniform(key, (n, 6))
    # degenerate parameters too: eta = 0, FB_coef = 0, equal alarm and spin thresholds
    params = P._replace(eta=jnp.where(u[:, 0] < 0.2, 0.0, 10 * u[:, 0]), FB_coef=jnp.where(u[:, 1] < 0.2, 0.0, 2 * u[:, 1]),
                        LR_coef=2 * u[:, 2], alarm_thre_upper=jnp.where(u[:, 3] < 0.3, 0.25, u[:, 3]),
                        spin_thre_upper=jnp.where(u[:, 4] < 0.3, 0.2, u[:, 4]), spin_thre_lower=0.2 * jnp.ones(n),
                        zeta=jnp.ones(n), epsilon=u[:, 5])
    params = jax.tree.map(lambda x: jnp.broadcast_to(jnp.asarray(x, jnp.float32), (n,)), params)
    modes = jnp.arange(n, dtype=jnp.int32) % 4

    def loss(p, r, a, u, o, m):
        # a traced temperature: both the exact and the smooth tick are computed (and differentiated)
        st, out = tick(p, init_state(), r, a, u, o, m, False, jnp.float32(temperature))
        return jnp.sum(out.vel_cmd) + jnp.sum(st.old), out

    f = jax.jit(jax.vmap(jax.value_and_grad(loss, has_aux=True), in_axes=(0, 0, 0, 0, 0, 0)))
    (val, out), g = f(params, r, a, usr, odom, modes)
    for leaf in jax.tree.leaves((val, out)):
        assert np.all(np.isfinite(np.asarray(leaf)))
    for name in ("eta", "zeta", "epsilon", "FB_coef", "LR_coef"):
        assert np.all(np.isfinite(np.asarray(getattr(g, name)))), name


def test_smooth_agrees_with_exact_at_small_temperature():
    """At T = 1e-4 the smooth tick equals the exact one up to the relaxations' own error.

    Scans are kept >= 5 mm (50 T * 1 m) from every hard edge (r = thr, |ry| = 0.15 and 0.2,
    |rx| = 0.5), sign and cascade margins >= 100 T in their units, so each logistic gate is within
    e^-50 of 0 or 1. What is left: the smooth |ux| is within T M of |ux| (ix error <= |fx| T M), the
    soft clip within 2 T ln 2 of the clip (ix error <= |ux| 2 T ln 2 <= 1.4 T M); the cascade multiplies
    by at most 1 + zx = 1.25 and the filter by at most 1: |error| <= 1.25 * 2.4 T M = 3 T M
    (= 2.6e-3 rad/s at M = 8.75), plus float32 rounding (1e-4).
    """
    T = 1e-4
    p = controller_params()
    Mp = p.max_speed / p.ball_radius
    rng = np.random.default_rng(3)
    n, nb = 400, 64
    a = (-np.pi + (np.arange(nb) + 0.5) * 2 * np.pi / nb).astype(np.float32)  # |cos a| >= 0.049
    c, s = np.cos(a), np.sin(a)
    odom = rng.uniform(-0.8, 0.8, (n, 2))
    thr = 2.0 * (np.hypot(*(odom / p.ball_radius).T) / Mp + 0.5)
    r = rng.uniform(0.8, 4.0, (n, nb))
    for _ in range(50):  # resample beams near an edge
        rx, ry = c * r, s * r
        rp = np.where(np.abs(ry) <= 0.2, r - np.where(c >= 0, 0.3, 0.2), r)
        near = ((np.abs(np.abs(ry) - 0.15) < 5e-3) | (np.abs(np.abs(ry) - 0.2) < 5e-3)
                | (np.abs(np.abs(rx) - 0.5) < 5e-3) | (np.abs(rp - thr[:, None]) < 5e-3) | (rp < 0.05))
        r = np.where(near, rng.uniform(0.8, 4.0, r.shape), r)
    usr = rng.uniform(0.2, 1.0, (n, 3)) * rng.choice([-1, 1], (n, 3)) * Mp
    usr[:, 2] = 0.0
    state = ControllerState(jnp.asarray(rng.uniform(-3, 3, (n, 2)), jnp.float32))
    args = (state, jnp.asarray(r, jnp.float32), jnp.broadcast_to(a, (n, nb)), jnp.asarray(usr, jnp.float32),
            jnp.asarray(odom, jnp.float32), jnp.full((n,), 3, jnp.int32), jnp.zeros(n, bool))
    f = jax.jit(jax.vmap(tick, in_axes=(None, 0, 0, 0, 0, 0, 0, 0, None)))
    _, exact = f(p, *args, 0.0)
    _, smooth = f(p, *args, T)
    # keep cases whose cascade is >= 100 T from its edges (margins computed from the exact ix)
    ix = np.asarray(exact.force_ideal, np.float64)
    v = odom / p.ball_radius
    ok = np.all((np.abs(v * ix) > 100 * T * Mp * Mp) & (np.abs(np.abs(v) - np.abs(ix)) > 100 * T * Mp), axis=1)
    assert ok.sum() > 0.3 * n, ok.sum()
    err = np.abs(np.asarray(smooth.vel_cmd) - np.asarray(exact.vel_cmd))[ok]
    assert err.max() <= 3 * T * Mp + 1e-4, err.max()
    # and the relaxation is not trivially the exact form: at T = 0.05 they differ
    _, soft = f(p, *args, 0.05)
    assert np.abs(np.asarray(soft.vel_cmd) - np.asarray(exact.vel_cmd)).max() > 1e-2


@pytest.mark.slow
def test_split_strip_sums_are_the_reference_within_rounding():
    """The exact fast path (controller.strip_sums_split) against the reference form
    (controller.strip_sums_reference, beam by beam) on scans as the closed loop sees them, at
    influence radii from the floor (1 m, the split's bound) to 3.5 m and commands of either
    sign and zero: the counts equal, the sums within 1e-5 of the sum of |w| d^2 over the beams
    taking part (float32 rounding of the moments' expansion, whose terms are of that size).
    Through the whole tick, with the loop's defaults, the outputs agree within 1e-5 (relative,
    1 + |x|)."""
    from pure_jax.papf import controller as C
    from pure_jax.world import scan as world_scan

    n = 96
    params = controller_params()
    angles = world_scan.beam_angles(360)[2]
    split = C.strip_split(np.asarray(angles))
    r, usr, odom = _closed_loop_scans(jax.random.PRNGKey(11), n)
    thr = jnp.linspace(1.0, 3.5, n)
    hard = C._Relax(None)
    m = params.max_speed / params.ball_radius

    def sums(rr, t, u):
        feat = prepare_scan(params, rr, angles, None, split)
        ref = C.strip_sums_reference(params, feat, t, u[0], u[1], m, hard)
        fast = C.strip_sums_split(feat.split, t, u[0], u[1])
        # the size of the terms: sum |c| d^2 over the beams that take part with either sign
        pos = C.strip_sums_reference(params, feat, t, 1.0, 1.0, m, hard)
        neg = C.strip_sums_reference(params, feat, t, -1.0, -1.0, m, hard)
        return ref, fast, (pos[0] - neg[0], pos[2] - neg[2]), feat.split.ok

    ref, fast, scale, ok = jax.jit(jax.vmap(sums))(r, thr, usr)
    assert bool(np.all(np.asarray(ok)))
    np.testing.assert_array_equal(np.asarray(fast[1]), np.asarray(ref[1]))
    np.testing.assert_array_equal(np.asarray(fast[3]), np.asarray(ref[3]))
    for i, sc in ((0, scale[0]), (2, scale[1])):
        err = np.abs(np.asarray(fast[i], np.float64) - np.asarray(ref[i], np.float64))
        assert np.all(err <= 1e-5 * np.asarray(sc) + 1e-6), (i, float(np.max(err / (np.asarray(sc) + 1e-6))))
    assert np.count_nonzero(np.asarray(ref[1])) > n // 2 and np.count_nonzero(np.asarray(ref[3])) > n // 2

    st = ControllerState(jnp.asarray(np.random.default_rng(1).uniform(-3, 3, (n, 2)), jnp.float32))

    def ticks(s, rr, u, o, sp):
        return tick_prepared(params, s, prepare_scan(params, rr, angles, None, sp), u, o, 3)

    by_split = jax.jit(jax.vmap(lambda *a: ticks(*a, split)))(st, r, usr, odom)
    by_beam = jax.jit(jax.vmap(lambda *a: ticks(*a, None)))(st, r, usr, odom)
    for x, y in zip(jax.tree.leaves(by_split), jax.tree.leaves(by_beam)):
        x, y = np.asarray(x, np.float64), np.asarray(y, np.float64)
        assert np.all(np.abs(x - y) <= 1e-5 * (1.0 + np.abs(y)))


@pytest.mark.slow
def test_smooth_terms_once_per_scan_and_smooth_only_equal_the_per_tick_form():
    """prepare_scan(..., temperature) computes the smooth form's scan-only terms once; the
    ticks from it equal the ticks that compute them themselves, at a static and a traced
    temperature, and ``smooth_only`` (a traced T > 0, smooth branch alone) equals the
    select-both form, values and gradients."""
    n = 64
    r, a, usr, odom = random_scans(jax.random.PRNGKey(7), n)
    st = ControllerState(jnp.ones((n, 2)))
    T = jnp.float32(0.03)

    def outs(s, r, a, u, o):
        per_tick = tick_prepared(P, s, prepare_scan(P, r, a), u, o, 3, False, 0.03)
        per_scan = tick_prepared(P, s, prepare_scan(P, r, a, 0.03), u, o, 3, False, 0.03)
        traced = tick_prepared(P, s, prepare_scan(P, r, a, T), u, o, 3, False, T)
        alone = tick_prepared(P, s, prepare_scan(P, r, a, T), u, o, 3, False, T, smooth_only=True)
        return per_tick, per_scan, traced, alone

    per_tick, per_scan, traced, alone = jax.jit(jax.vmap(outs))(st, r, a, usr, odom)
    for x, y, z, w in zip(*(jax.tree.leaves(o) for o in (per_tick, per_scan, traced, alone))):
        np.testing.assert_allclose(np.asarray(y), np.asarray(x), rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(np.asarray(z), np.asarray(x), rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(np.asarray(w), np.asarray(x), rtol=1e-6, atol=1e-6)

    near = jax.random.uniform(jax.random.PRNGKey(8), (n, a.shape[1]), minval=0.4, maxval=1.5)  # forces act

    def loss(eta, smooth_only):
        p = P._replace(eta=eta)
        f = lambda s, r, a, u, o: tick_prepared(p, s, prepare_scan(p, r, a, T), u, o, 3, False, T, smooth_only)[1]
        return jnp.sum(jax.vmap(f)(st, near, a, usr, odom).vel_cmd)

    g_both = jax.jit(jax.grad(lambda e: loss(e, False)))(jnp.float32(5.0))
    g_alone = jax.jit(jax.grad(lambda e: loss(e, True)))(jnp.float32(5.0))
    np.testing.assert_allclose(float(g_alone), float(g_both), rtol=1e-5)
    assert float(g_both) != 0.0


def _closed_loop_scans(key, n_cases, n_beams=360):
    """Scans as the closed loop sees them: its beam angles, most beams near (0.05 to 3.5 m,
    both sides of the 1 m split), some NaN, +-inf, 0, negative and tiny ranges."""
    k1, k2, k3, k4, k5 = jax.random.split(key, 5)
    pool = jnp.array([np.nan, np.inf, -np.inf, 0.0, -0.5, 0.3, 1e-8, 1.0, 0.999], jnp.float32)
    r = jax.random.uniform(k1, (n_cases, n_beams), minval=0.05, maxval=3.5)
    r = jnp.where(jax.random.uniform(k3, (n_cases, n_beams)) < 0.1, jax.random.choice(k2, pool, (n_cases, n_beams)), r)
    usr = jax.random.uniform(k4, (n_cases, 3), minval=-8.75, maxval=8.75)
    usr = usr.at[:4, 0].set(0.0).at[4:8, 1].set(0.0)   # a zero command axis gates its strip off
    odom = jax.random.uniform(k5, (n_cases, 2), minval=-1.2, maxval=1.2)
    return r, usr, odom


@pytest.mark.slow
def test_strip_split_matches_the_reference_node_and_falls_back_per_beam():
    """The closed loop's split strip sums (papf.controller.strip_split: far beams per tick,
    near ones from per-scan moments) against the reference node (float64, beam by beam,
    tests/reference_node.py), with the node's defaults; and with dist_thre_upper = 1.5 m,
    where the influence radius can fall below the 1 m split, the ticks fall back to the
    per-beam sums (and still match the node, concrete or traced parameters: lax.cond),
    while the split forced on would not."""
    from pure_jax.papf import controller
    from pure_jax.world import scan as world_scan
    import reference_node

    n, n_beams = 48, 360
    amin, inc, angles = world_scan.beam_angles(n_beams)
    split = controller.strip_split(np.asarray(angles))
    # geometry: 34 beams within 8.6 deg of the x axis can meet the front/back strip beyond 1 m,
    # 122 within 30 deg of the y axis the left/right one
    assert (len(split.fb_far), len(split.lr_far)) == (34, 122)
    r, usr, odom = _closed_loop_scans(jax.random.PRNGKey(7), n)
    # case 0, by hand: one beam at 59 deg, raw r = 0.97: rx = 0.4996 (left/right strip), a
    # near beam (|cos a| = 0.515 > 0.5); at rest thr = 1.5 * 0.5 = 0.75 < 0.97: no force (the
    # split forced on would add m = 5 (1/0.97 - 1/0.75)^2 = 0.46 to the left/right sum)
    assert np.isclose(float(angles[239]), math.radians(59.0), atol=1e-6) and split.lr_near[239]
    r = r.at[0].set(jnp.nan).at[0, 239].set(0.97)
    usr, odom = usr.at[0].set(jnp.array([0.0, 5.0, 0.0])), odom.at[0].set(0.0)
    old = jnp.asarray(np.random.default_rng(0).uniform(-3, 3, (n, 2)), jnp.float32)

    def ticks(params, force_split=False):
        def one(q, o, rr, u, od):
            feat = prepare_scan(q, rr, angles, None, split)
            if force_split:
                feat = feat._replace(split=feat.split._replace(ok=jnp.bool_(True)))
            return tick_prepared(q, ControllerState(o), feat, u, od, 3)
        return jax.jit(jax.vmap(one, in_axes=(None, 0, 0, 0, 0)))(params, old, r, usr, odom)

    def error(params, out, node_params):
        st, o = out
        worst = 0.0
        for i in range(n):
            ref_old, ref_vel, *_ = reference_node.node_tick(node_params, np.asarray(old[i], np.float64), np.asarray(r[i]),
                                                            amin, inc, np.asarray(usr[i]), np.asarray(odom[i]), 3)
            got = np.concatenate([np.asarray(o.vel_cmd[i], np.float64), np.asarray(st.old[i], np.float64)])
            want = np.concatenate([ref_vel, ref_old])
            worst = max(worst, float(np.max(np.abs(got - want) / (1.0 + np.abs(want)))))
        return worst

    assert error(controller_params(), ticks(controller_params()), {}) < 2e-5
    low = controller_params()._replace(dist_thre_upper=jnp.float32(1.5))   # a start-up parameter
    assert error(low, ticks(low), {"dist_thre_upper": 1.5}) < 2e-5
    assert error(low, ticks(low, force_split=True), {"dist_thre_upper": 1.5}) > 1e-2
    with pytest.raises(ValueError, match="strip split for 360 beams"):
        prepare_scan(controller_params(), r[0, :100], angles[:100], None, split)
