"""The JAX scan against MuJoCo's own ray casting on the same boxes; noise; batching."""
import math

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from pure_jax.world.course import BUILTIN_COURSES, generate_course, load_course, stack_courses, to_course
from pure_jax.world.scan import (MAX_RANGE, add_noise, apply_noise, beam_angles, noise_draws, scan, scan_local,
                                 scan_ordered)

N_BEAMS = 360
ANGLE_MIN, INC, ANGLES = beam_angles(N_BEAMS)
Z = 0.25  # box half height and ray height
_scan = jax.jit(jax.vmap(scan, in_axes=(None, 0, None)))  # poses batched


def mujoco_model(spec):
    geoms = ['<geom name="floor" type="plane" size="50 50 0.1" group="1"/>']
    for i, (cx, cy, sx, sy, yaw) in enumerate(spec.boxes.tolist()):
        geoms.append(f'<geom name="box{i}" type="box" group="0" pos="{cx!r} {cy!r} {Z}" '
                     f'size="{sx / 2!r} {sy / 2!r} {Z}" euler="0 0 {yaw!r}"/>')
    xml = ('<mujoco><compiler angle="radian"/><worldbody>' + "".join(geoms) + "</worldbody></mujoco>")
    return mujoco.MjModel.from_xml_string(xml)


def mj_scan(model, data, pose):
    group = np.array([1, 0, 0, 0, 0, 0], np.uint8)  # group 0 only: the floor (group 1) is never hit
    gid = np.zeros(1, np.int32)
    out = []
    for a in np.asarray(ANGLES, np.float64):
        th = pose[2] + a
        d = mujoco.mj_ray(model, data, np.array([pose[0], pose[1], Z]), np.array([math.cos(th), math.sin(th), 0.0]),
                          group, 1, -1, gid)
        out.append(d)
    return np.array(out)


def poses_on(spec, rng, n=6):
    """Poses along the route (a little off it, random heading; one with heading 0 exactly)."""
    r = spec.route
    seg = rng.integers(0, len(r) - 1, n)
    t = rng.uniform(0, 1, n)
    p = r[seg] + t[:, None] * (r[seg + 1] - r[seg]) + rng.uniform(-0.04, 0.04, (n, 2))
    yaw = rng.uniform(-math.pi, math.pi, n)
    yaw[0] = 0.0
    return np.concatenate([p, yaw[:, None]], 1)


SPECS = [load_course(n) for n in BUILTIN_COURSES] + [generate_course(3, "turns"), generate_course(5, "obstacle")]


@pytest.mark.parametrize("spec", SPECS, ids=[s.name for s in SPECS])
def test_scan_matches_mujoco(spec):
    rng = np.random.default_rng(len(spec.name))
    poses = poses_on(spec, rng)
    model = mujoco_model(spec)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    ours = np.asarray(_scan(to_course(spec, 80, 12), jnp.asarray(poses, jnp.float32), ANGLES), np.float64)
    n_hit = 0
    for pose, r in zip(poses, ours):
        ref = mj_scan(model, data, pose)
        hit = (ref >= 0) & (ref < MAX_RANGE)
        n_hit += hit.sum()
        np.testing.assert_allclose(r[hit], ref[hit], atol=1e-3, rtol=0)
        assert np.all(r[~hit] == MAX_RANGE)
        assert np.all(r[hit] < MAX_RANGE)
    assert n_hit > 0.5 * len(poses) * N_BEAMS  # the comparison is mostly about hits


def test_beam_angles_and_cli_convention():
    a0, inc, ang = beam_angles(4)
    assert a0 == -math.pi and inc == pytest.approx(math.pi / 2)
    np.testing.assert_allclose(np.asarray(ang), [-math.pi, -math.pi / 2, 0, math.pi / 2], atol=1e-6)


def test_scan_simple_geometry_and_mask():
    spec = load_course("training")
    c = to_course(spec, 64, 8)
    # from the start (0, 0, 0): the walls are at y = +-0.5 (faces)
    r = np.asarray(_scan(c, jnp.zeros((1, 3)), ANGLES))[0]
    assert r[270] == pytest.approx(0.5, abs=1e-5)      # +90 deg: left wall face
    assert r[90] == pytest.approx(0.5, abs=1e-5)       # -90 deg: right wall face
    assert r[0] == MAX_RANGE                           # straight back: open corridor end
    # with every box masked out nothing is seen
    none = c._replace(box_mask=jnp.zeros_like(c.box_mask))
    assert np.all(np.asarray(_scan(none, jnp.zeros((1, 3)), ANGLES)) == MAX_RANGE)
    assert np.all(np.isfinite(r))


@pytest.mark.slow
def test_scan_vmaps_over_courses():
    specs = [load_course("st_wide"), load_course("zz_narrow"), generate_course(1, "doorway")]
    stacked = stack_courses(specs)
    poses = jnp.asarray([s.start for s in specs], jnp.float32)
    batched = jax.jit(jax.vmap(scan, in_axes=(0, 0, None)))(stacked, poses, ANGLES)
    for i, s in enumerate(specs):
        one = _scan(to_course(s, 80, 12), poses[i:i + 1], ANGLES)[0]
        np.testing.assert_allclose(np.asarray(batched[i]), np.asarray(one), atol=1e-6)


def test_add_noise():
    ranges = jnp.concatenate([jnp.full(5000, 2.0), jnp.full(5000, MAX_RANGE)])
    noisy = np.asarray(jax.jit(add_noise)(jax.random.PRNGKey(0), ranges, 0.02, 0.1))
    nan = np.isnan(noisy)
    assert 0.08 < nan.mean() < 0.12
    hit = noisy[:5000][~nan[:5000]]
    assert abs(hit.std() - 0.02) < 0.003 and abs(hit.mean() - 2.0) < 0.003
    assert np.all(noisy[5000:][~nan[5000:]] == MAX_RANGE)
    clean = np.asarray(add_noise(jax.random.PRNGKey(1), ranges, 0.0, 0.0))
    np.testing.assert_array_equal(clean, np.asarray(ranges))


def test_all_pairs_helper_agrees():
    from pure_jax.world.scan import ray_box_distances
    spec = load_course("zz_narrow")
    c = to_course(spec, 80, 12)
    pose = jnp.asarray(spec.start, jnp.float32)
    a = pose[2] + ANGLES
    t = jax.jit(ray_box_distances)(c, pose[:2], jnp.stack([jnp.cos(a), jnp.sin(a)], -1))
    np.testing.assert_allclose(np.minimum(np.asarray(t).min(1), MAX_RANGE),
                               np.asarray(_scan(c, pose[None], ANGLES))[0], atol=1e-6)


_scan_local = jax.jit(jax.vmap(scan_local, in_axes=(None, 0, None, None)), static_argnums=3)


@pytest.mark.slow
def test_scan_local_exact_below_its_radius():
    spec = load_course("st_narrow")
    c = to_course(spec, 80, 12)
    poses = jnp.asarray(poses_on(spec, np.random.default_rng(0), 8), jnp.float32)
    full = np.asarray(_scan(c, poses, ANGLES))
    local, radius = (np.asarray(x) for x in _scan_local(c, poses, ANGLES, 24))
    assert np.all(radius > 0.8)                     # 24 boxes reach beyond the controller's range
    for f, l, r in zip(full, local, radius):
        near = f < r
        np.testing.assert_array_equal(l[near], f[near])
        assert np.all(l[~near] == MAX_RANGE)
    all_boxes, rad = _scan_local(c, poses, ANGLES, 80)
    np.testing.assert_array_equal(np.asarray(all_boxes), full)
    assert np.all(np.isinf(np.asarray(rad)))


def _boxes(c):
    return c.box_center, c.box_half, jnp.cos(c.box_yaw), jnp.sin(c.box_yaw), c.box_mask


@jax.jit
def _scan_ordered_stopping_at(c, poses, stops):
    """scan_ordered of each pose with ``more`` = fewer than its stop boxes scanned, and of
    each pose's first stop boxes in full."""
    def one(pose, stop):
        ranges, n = scan_ordered(*_boxes(c), pose, ANGLES, lambda r, n: n < stop)
        first = c._replace(box_mask=c.box_mask & (jnp.arange(c.box_mask.shape[0]) < n))
        return ranges, n, scan(first, pose, ANGLES)
    return jax.vmap(one)(poses, stops)


@pytest.mark.slow
def test_scan_ordered_scans_whole_chunks_until_told_to_stop():
    """Under vmap each scan stops on its own: a stop of s boxes scans the first 8 ceil(s / 8)
    (whole chunks, at most all 80), with exactly the ranges of the scan of those boxes (in the
    same program); a stop past the last box is the full scan."""
    spec = load_course("zz_narrow")
    c = to_course(spec, 80, 12)
    poses = jnp.asarray(poses_on(spec, np.random.default_rng(1), 6), jnp.float32)
    stops = jnp.asarray([0, 1, 8, 9, 30, 200], jnp.int32)
    ranges, n, first = (np.asarray(x) for x in _scan_ordered_stopping_at(c, poses, stops))
    np.testing.assert_array_equal(n, [0, 8, 8, 16, 32, 80])
    np.testing.assert_array_equal(ranges, first)
    assert np.all(ranges[0] == MAX_RANGE)
    # another program: XLA may contract the arithmetic otherwise (an ulp or so)
    np.testing.assert_allclose(ranges[5], np.asarray(_scan(c, poses[5:], ANGLES))[0], atol=1e-6)


def test_noise_is_its_draws_applied():
    """add_noise is apply_noise of noise_draws of the same key, and a noisy range does not
    fall as its range grows (what the closed loop's scan of what matters relies on)."""
    key = jax.random.PRNGKey(3)
    ranges = jnp.linspace(0.0, MAX_RANGE, 720)
    draws = noise_draws(key, ranges.shape, jnp.float32, 0.05, 0.2)
    np.testing.assert_array_equal(np.asarray(add_noise(key, ranges, 0.05, 0.2)),
                                  np.asarray(apply_noise(draws, ranges)))
    lower = apply_noise(draws, ranges - 0.03)
    live = ~np.asarray(draws.drop)
    assert np.all(np.asarray(lower)[live] <= np.asarray(apply_noise(draws, ranges))[live])
    assert np.all(np.isnan(np.asarray(lower)[~live]))


def test_scan_gradient_is_finite():
    c = to_course(load_course("zz_wide"), 80, 12)
    g = jax.jit(jax.grad(lambda p: jnp.sum(scan(c, p, ANGLES))))(jnp.array([0.3, 0.05, 0.2]))
    assert np.all(np.isfinite(np.asarray(g))) and np.any(np.asarray(g) != 0)


@pytest.mark.slow
def test_scan_pose_derivative_by_hand():
    """A wall face at x = 1 seen from the origin: beam a reads t = 1 / cos(yaw + a), so
    dt/dx = -1 / cos a, dt/dy = 0 and dt/dyaw = sin a / cos^2 a (yaw = 0); the closed-form
    derivative gives these, the boxes' other faces and the beams that miss give 0."""
    import dataclasses
    spec = load_course("training")
    wall = np.array([[1.5, 0.0, 1.0, 4.0, 0.0]])          # faces at x = 1 and 2, y in [-2, 2]
    spec = dataclasses.replace(spec, boxes=wall)
    c = to_course(spec, 8, 8)
    a = np.asarray(ANGLES, np.float64)
    jac = np.asarray(jax.jit(jax.jacfwd(lambda p: scan(c, p, ANGLES)))(jnp.zeros(3)))   # (N, 3)
    ahead = np.abs(a) < math.atan(2.0) - 0.01          # beams that hit the face at x = 1
    np.testing.assert_allclose(jac[ahead, 0], -1.0 / np.cos(a[ahead]), rtol=1e-5)
    np.testing.assert_allclose(jac[ahead, 1], 0.0, atol=1e-6)
    np.testing.assert_allclose(jac[ahead, 2], np.sin(a[ahead]) / np.cos(a[ahead]) ** 2, rtol=1e-5, atol=1e-6)
    behind = np.abs(a) > math.pi / 2                   # these miss: no derivative
    assert np.all(jac[behind] == 0)
    # the same as differentiating the slab arithmetic itself, on a real course
    from pure_jax.world import scan as world_scan
    cz = to_course(load_course("zz_narrow"), 80, 12)
    pose, dp = jnp.array([1.2, 0.4, 0.7]), jnp.array([0.3, -0.8, 0.5])
    plain = lambda p: world_scan._scan_arrays(p, cz.box_center, cz.box_half, jnp.cos(cz.box_yaw), jnp.sin(cz.box_yaw),
                                              cz.box_mask, ANGLES)
    r0, t0 = jax.jvp(plain, (pose,), (dp,))
    r1, t1 = jax.jvp(lambda p: scan(cz, p, ANGLES), (pose,), (dp,))
    np.testing.assert_array_equal(np.asarray(r0), np.asarray(r1))
    np.testing.assert_allclose(np.asarray(t1), np.asarray(t0), rtol=1e-5, atol=1e-5)
