"""The rider as a driver, closed around toy robots written here.

Observation / Course are built as NamedTuples with the contract's fields
(docs/ARCHITECTURE.md), so the tests do not depend on dynamics or world.
"""
from functools import partial
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from pure_jax.rider import (TABLE_I, RiderProfile, act, init_rider, lean_to_command,
                            sample_population, tes_ranges, trunk_model)
from pure_jax.rider import calibration
from pure_jax.rider.profile import BEHAVIOUR_CONSTANTS, TRAIT_MODEL

DT = 1.0 / 200.0
BALL = 0.1143
R_PTS, N_BOX = 6, 2


class Obs(NamedTuple):
    pos: Any
    yaw: Any
    vel: Any
    vel_robot: Any
    yaw_rate: Any
    tilt: Any
    torso: Any
    torso_rate: Any
    seat_moment: Any
    fallen: Any


class Course(NamedTuple):
    box_center: Any
    box_half: Any
    box_yaw: Any
    box_mask: Any
    start: Any
    finish: Any
    route: Any
    route_len: Any


def make_course(route, boxes=()):
    route = np.asarray(route, np.float32)
    pts = np.concatenate([route, np.repeat(route[-1:], R_PTS - len(route), 0)])
    c = np.zeros((N_BOX, 2), np.float32); h = np.ones((N_BOX, 2), np.float32) * 0.1
    yaw = np.zeros(N_BOX, np.float32); mask = np.zeros(N_BOX, bool)
    for i, (cx, cy, sx, sy, by) in enumerate(boxes):
        c[i] = (cx, cy); h[i] = (sx / 2, sy / 2); yaw[i] = by; mask[i] = True
    return Course(jnp.asarray(c), jnp.asarray(h), jnp.asarray(yaw), jnp.asarray(mask),
                  jnp.array([*route[0], 0.0], jnp.float32), jnp.zeros((2, 2), jnp.float32),
                  jnp.asarray(pts), jnp.int32(len(route)))


def make_profile(**over):
    """A mean ABU with every trait at its base value, deterministic."""
    f = {k: jnp.float32(v[0]) for k, v in TABLE_I["abu"].items()}
    base = calibration.active().values
    f.update({k: jnp.float32(getattr(base, k)) for k in TRAIT_MODEL})
    f.update({k: jnp.float32(getattr(base, k)) for k in BEHAVIOUR_CONSTANTS})
    f["compliance"] = jnp.float32(0.6)
    f["jitter"] = jnp.float32(0.0)
    f.update({k: jnp.float32(v) for k, v in over.items()})
    return RiderProfile(group=jnp.int32(0), **f)


def obs_at(pos, vel, yaw=0.0, torso=jnp.zeros(2), torso_rate=jnp.zeros(2), seat=jnp.zeros(2)):
    c, s = jnp.cos(yaw), jnp.sin(yaw)
    vr = jnp.stack([c * vel[0] + s * vel[1], -s * vel[0] + c * vel[1]])
    return Obs(pos, jnp.float32(yaw), vel, vr, jnp.float32(0.0), jnp.zeros(2), torso, torso_rate,
               seat, jnp.bool_(False))


MAX_YAW_RATE = 1.2  # rad/s at full twist, as pure_jax.sim


@partial(jax.jit, static_argnums=(2,))
def kinematic_rollout(profile, course, steps):
    """A point robot that moves exactly at the rider's intent (robot frame) and turns at the
    yaw rate of the rider's twist (full twist = MAX_YAW_RATE; starts facing +x)."""
    ranges = tes_ranges(profile)

    def body(carry, key):
        rs, pos, vel, yaw = carry
        rs, a = act(profile, rs, obs_at(pos, vel, yaw), course, key, DT)
        c, s = jnp.cos(yaw), jnp.sin(yaw)
        vel = jnp.stack([c * rs.intent[0] - s * rs.intent[1], s * rs.intent[0] + c * rs.intent[1]])
        rng = jnp.where(a.twist_deg >= 0, ranges.yaw_right_deg, ranges.yaw_left_deg)
        yaw = yaw - DT * MAX_YAW_RATE * jnp.clip(a.twist_deg / rng, -1.0, 1.0)  # twist right = clockwise
        pos = pos + vel * DT
        return (rs, pos, vel, yaw), (pos, rs.intent, rs.target_speed, rs.progress, a.torso_torque)
    rs = init_rider(profile, course)
    keys = jax.random.split(jax.random.PRNGKey(0), steps)
    _, out = jax.lax.scan(body, (rs, course.start[:2], jnp.zeros(2), jnp.float32(0.0)), keys)
    return out


@partial(jax.jit, static_argnums=(2,))
def full_chain_rollout(profile, course, steps):
    """Rider -> torso (the physics' trunk model) on a level seat -> TES mapping -> robot at usr."""
    ranges = tes_ranges(profile)
    tm = trunk_model(profile)

    def body(carry, key):
        rs, pos, vel, yaw, th, om, seat = carry
        o = obs_at(pos, vel, yaw, th, om, seat)
        rs, a = act(profile, rs, o, course, key, DT)
        om = om + DT * (tm.topple * jnp.sin(th) - tm.stiffness * th - tm.damping * om + a.torso_torque) / tm.inertia
        th = th + DT * om
        seat = tm.stiffness * th + tm.damping * om - a.torso_torque
        usr = lean_to_command(1.0, BALL, ranges, o._replace(torso=th, seat_moment=seat), a.twist_deg)
        v_robot = usr[:2] * BALL
        c, s = jnp.cos(yaw), jnp.sin(yaw)
        vel = jnp.stack([c * v_robot[0] - s * v_robot[1], s * v_robot[0] + c * v_robot[1]])
        yaw = yaw + DT * usr[2] * BALL  # spin: some yaw rate in the direction of usr_z
        pos = pos + vel * DT
        return (rs, pos, vel, yaw, th, om, seat), (pos, vel, yaw, th, a.torso_torque, a.twist_deg)
    rs = init_rider(profile, course)
    keys = jax.random.split(jax.random.PRNGKey(1), steps)
    z = jnp.zeros(2)
    _, out = jax.lax.scan(body, (rs, course.start[:2], z, jnp.float32(0.0), z, z, z), keys)
    return out


STRAIGHT = make_course([[0, 0], [12, 0]])


def test_straight_route_at_preferred_speed():
    p = make_profile()
    pos, intent, target, progress, tau = map(np.asarray, kinematic_rollout(p, STRAIGHT, 1200))
    v = float(p.preferred_speed)
    np.testing.assert_allclose(intent[-200:, 0], v, rtol=0.03)
    assert np.max(np.abs(intent[-200:, 1])) < 0.01
    assert np.max(np.abs(pos[:, 1])) < 0.01
    assert np.all(np.diff(progress) >= 0)
    assert progress[-1] == pytest.approx(pos[-1, 0], abs=0.01)


@pytest.mark.slow
def test_slows_before_a_sharp_turn():
    p = make_profile()
    course = make_course([[0, 0], [4, 0], [4, 4]])
    pos, intent, target, progress, _ = map(np.asarray, kinematic_rollout(p, course, 2400))
    v = float(p.preferred_speed)
    before = (pos[:, 0] > 1.0) & (pos[:, 0] < 2.0)
    assert np.all(target[before] > 0.95 * v)
    near = (progress > 3.0) & (progress < 4.2)
    assert near.any() and target[near].min() < 0.7 * v
    # it turns the corner and goes on up the second leg, speeding up again
    assert pos[-1, 1] > 2.0 and abs(pos[-1, 0] - 4.0) < 0.2
    assert target[-1] > 0.95 * v
    assert np.all(np.diff(progress) >= 0)


BOXED = make_course([[0, 0], [12, 0]], boxes=[(3.0, 0.0, 0.4, 1.0, 0.3), (1.5, 1.0, 0.4, 0.4, 0.0)])


@pytest.mark.slow
def test_box_ahead_slows_and_stops_short():
    p = make_profile()
    free = np.asarray(kinematic_rollout(p, STRAIGHT, 1600)[2])
    pos, intent, target, _, _ = map(np.asarray, kinematic_rollout(p, BOXED, 1600))
    assert abs(target[-1]) < 0.01 and np.abs(intent[-1]).max() < 0.01
    # the box's near face is at x ~ 2.70 (yawed 0.3 rad): the robot (radius 0.3) stops short
    assert 1.8 < pos[-1, 0] < 2.70 - 0.3
    # a box beside the route (the second) does not slow the rider
    i = np.argmax(pos[:, 0] > 1.5)
    assert target[i] > 0.9 * free[i]
    assert np.all(target[pos[:, 0] < 1.0] > 0.95 * float(p.preferred_speed))


def test_brake_judgement_brakes_late():
    late = kinematic_rollout(make_profile(brake_judgement=0.5), BOXED, 1600)
    early = kinematic_rollout(make_profile(brake_judgement=1.3), BOXED, 1600)
    def speed_at(out, x):
        pos, intent = np.asarray(out[0]), np.asarray(out[1])
        return intent[np.argmax(pos[:, 0] > x), 0]
    assert speed_at(late, 2.05) > speed_at(early, 2.05) + 0.05


@pytest.mark.slow
def test_reaction_delay_lags_the_response():
    def t50(delay):
        p = make_profile(reaction_delay=delay)
        intent = np.asarray(kinematic_rollout(p, STRAIGHT, 400)[1])
        return np.argmax(intent[:, 0] > 0.5 * float(p.preferred_speed)) * DT
    fast, slow = t50(0.1), t50(0.5)
    assert 0.25 < slow - fast < 0.5
    assert 0.7 * 0.5 < slow < 1.2 * 0.5


@pytest.mark.slow
def test_full_chain_rides_the_route():
    p = make_profile()
    course = make_course([[0, 0], [5, 0], [8, 2]])
    pos, vel, yaw, th, tau, twist = map(np.asarray, full_chain_rollout(p, course, 3200))
    speed = np.linalg.norm(vel, axis=1)
    straight = (pos[:, 0] > 1.5) & (pos[:, 0] < 3.5)
    np.testing.assert_allclose(speed[straight].mean(), float(p.preferred_speed), rtol=0.1)
    assert np.max(np.abs(pos[pos[:, 0] < 4.0, 1])) < 0.1
    assert pos[-1, 0] > 7.0 and pos[-1, 1] > 1.0          # took the bend
    assert yaw[-1] > 0.2                                   # and turned toward it (left)
    assert np.all(np.abs(tau) <= np.array([p.moment_sagittal_Nm, p.moment_frontal_Nm]))
    assert np.all(np.abs(th) < np.deg2rad(0.5 * float(p.rom_sagittal_deg)))


@pytest.mark.slow
def test_torque_bounded_and_finite_for_random_observations():
    pop = sample_population(jax.random.PRNGKey(5), "all", 64)
    pop = pop._replace(jitter=pop.jitter * 10.0)
    course = make_course([[0, 0], [2, 0], [2, 2], [0, 2]], boxes=[(1.0, 0.0, 0.4, 0.4, 0.5)])
    k = jax.random.split(jax.random.PRNGKey(6), 8)
    n = 64
    obs = Obs(pos=jax.random.uniform(k[0], (n, 2), minval=-3, maxval=5),
              yaw=jax.random.uniform(k[1], (n,), minval=-7, maxval=7),
              vel=jax.random.normal(k[2], (n, 2)) * 3, vel_robot=jax.random.normal(k[3], (n, 2)) * 3,
              yaw_rate=jnp.zeros(n), tilt=jax.random.normal(k[4], (n, 2)) * 0.3,
              torso=jax.random.normal(k[5], (n, 2)) * 1.0, torso_rate=jax.random.normal(k[6], (n, 2)) * 10,
              seat_moment=jax.random.normal(k[7], (n, 2)) * 100, fallen=jnp.zeros(n, bool))
    obs = jax.tree.map(lambda x: x.at[0].set(jnp.zeros_like(x[0])), obs)   # all at rest at zero
    obs = obs._replace(torso_rate=obs.torso_rate.at[1].set(1e12))           # absurd: still bounded
    keys = jax.random.split(jax.random.PRNGKey(7), n)

    def one(p, o, key):
        k1, k2, k3 = jax.random.split(key, 3)
        rs = init_rider(p, course)
        rs = rs._replace(progress=jax.random.uniform(k1, (), maxval=7.0),
                         lag=jax.random.normal(k2, rs.lag.shape) * 2.0,
                         noise=jax.random.normal(k3, (2,)) * p.jitter)
        return act(p, rs, o, course, key, DT)
    rs, a = jax.jit(jax.vmap(one, in_axes=(0, 0, 0)))(pop, obs, keys)
    for leaf in jax.tree.leaves((rs, a)):
        assert np.all(np.isfinite(np.asarray(leaf)))
    max_m = np.stack([np.asarray(pop.moment_sagittal_Nm), np.asarray(pop.moment_frontal_Nm)], 1)
    assert np.all(np.abs(np.asarray(a.torso_torque)) <= max_m)

    # gradients w.r.t. the profile's traits and the observation are finite too
    def loss(p, o):
        _, a = one(p, o, keys[0])
        return jnp.sum(a.torso_torque) + a.twist_deg
    g = jax.jit(jax.vmap(jax.grad(loss, argnums=(0, 1), allow_int=True)))(pop, obs)
    for leaf in jax.tree.leaves(g):
        if jnp.issubdtype(leaf.dtype, jnp.floating):
            assert np.all(np.isfinite(np.asarray(leaf)))


@pytest.mark.slow
def test_heading_point_lies_where_the_rider_means_to_ride_not_where_the_node_slowed_them():
    """Slowed to 0.1 m/s on the approach to a left turn (as shared control slows a robot that
    nears a wall), the rider still places the heading point by the speed they mean to ride
    (behaviour step 6), so the robot keeps turning into the corner instead of facing the
    straight it is about to leave."""
    from pure_jax.rider import behaviour as B
    course = make_course([[0, 0], [3, 0], [3, 3]])
    p = make_profile(heading_lead=0.5, preview=1.0)   # the geometry below, whatever the calibration
    # jitted: op by op, the planning compiled each of its ~240 operations apart (20 s)
    rs = jax.jit(init_rider)(p, course)._replace(progress=jnp.float32(1.9))
    new, pl = jax.jit(B.plan)(p, rs, obs_at(jnp.array([1.9, 0.0], jnp.float32), jnp.array([0.1, 0.0], jnp.float32)),
                              course)
    v_target = float(new.target_speed)
    assert 0.6 < v_target <= float(p.preferred_speed) + 1e-6   # nothing near limits the rider yet
    # no boxes: the corner is cut by CORNER_CUT_MAX = 0.08 m, an arc of radius and tangent
    # length 0.08 / (sec 45 deg - 1) = 0.1931 m, so it ends at s = 3.1931 on the leg x = 3
    arc_half = B.CORNER_CUT_MAX / (np.sqrt(2.0) - 1.0)
    s_h = 1.9 + B.CARROT_MIN + float(p.preview) * v_target + float(p.heading_lead)
    assert s_h > 3.0 + arc_half
    want = np.array([3.0 - 1.9, s_h - 3.0])
    np.testing.assert_allclose(np.asarray(pl.heading_dir), want / np.linalg.norm(want), atol=1e-5)
    # placed by the robot's own 0.1 m/s the point would lie on the straight, dead ahead
    assert 1.9 + B.CARROT_MIN + float(p.preview) * 0.1 + float(p.heading_lead) < 3.0 - arc_half
