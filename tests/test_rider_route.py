"""The rider's plan of a course: rounded corners and the room along the route, against
numbers worked out by hand from the built-in courses' geometry (build_courses.py: the
0.70 m S-turn path has walls 0.35 m either side of the centre line, 90 degree turns)."""
import collections
import math

import jax.numpy as jnp
import numpy as np
import pytest

from pure_jax.rider import behaviour as B
from pure_jax.world import course as world_course, route


@pytest.fixture(scope="module")
def st_narrow():
    return world_course.to_course(world_course.load_course("st_narrow"))


def test_corner_cut_from_the_room_at_the_inside_corner(st_narrow):
    # inside corner of a 90 degree turn in a 0.70 m path: 0.35 * sqrt(2) = 0.495 m from the vertex
    cut = np.asarray(B.plan_corner_cuts(st_narrow))[:4]
    expect = min(0.35 * math.sqrt(2) - 0.30 - B.CORNER_MARGIN, B.CORNER_CUT_MAX)
    np.testing.assert_allclose(cut, expect, atol=1e-3)


def test_reference_arc_passes_cut_inside_the_vertex_and_joins_the_legs_smoothly(st_narrow):
    r = route.from_course(st_narrow)
    cut = jnp.full(r.a.shape[0] - 1, 0.08, jnp.float32)
    k = B._corners(r, cut)
    v_s = float(k.vertex_s[0])                       # first corner: (3, 0), left turn to +y
    half = float(k.half[0])
    rho = 0.08 / (1.0 / math.cos(math.pi / 4) - 1.0)
    assert half == pytest.approx(rho * math.tan(math.pi / 4), rel=1e-4)
    mid, t_mid = B._reference(r, k, jnp.float32(v_s))
    # the arc midpoint lies on the inside bisector, 0.08 m from the vertex
    np.testing.assert_allclose(np.asarray(mid), [3.0 - 0.08 / math.sqrt(2), 0.08 / math.sqrt(2)], atol=1e-4)
    np.testing.assert_allclose(np.asarray(t_mid), [math.sqrt(0.5), math.sqrt(0.5)], atol=1e-4)
    # continuous in position and tangent where the arc meets the straight legs
    for s_edge, tangent in ((v_s - half, [1.0, 0.0]), (v_s + half, [0.0, 1.0])):
        p_in, t_in = B._reference(r, k, jnp.float32(s_edge - 1e-3))
        p_out, t_out = B._reference(r, k, jnp.float32(s_edge + 1e-3))
        assert np.linalg.norm(np.asarray(p_in) - np.asarray(p_out)) < 3e-3
        np.testing.assert_allclose(np.asarray(t_in), tangent, atol=2e-2)
        np.testing.assert_allclose(np.asarray(t_out), tangent, atol=2e-2)


def test_room_along_the_route(st_narrow):
    s, room = (np.asarray(a) for a in B.plan_room(st_narrow))
    assert s.shape == room.shape == (B.ROOM_SAMPLES,)
    # the centre line of a 0.70 m path: 0.35 m to either wall, less the robot's 0.30 m
    straight = (s > 0.5) & (s < 2.5)
    np.testing.assert_allclose(room[straight], 0.05, atol=1e-3)
    # a rider would pass it at room / room_time at most
    rs = B.RiderState(*([None] * len(B.RiderState._fields)))._replace(room_s=jnp.asarray(s), room=jnp.asarray(room))

    class Prof:
        decel, brake_judgement, room_time = 0.4, 1.0, 0.09
    lim = np.asarray(B._room_limits(rs, jnp.float32(1.0), Prof))
    here = np.argmin(np.abs(s - 1.0))
    assert lim[here] == pytest.approx(0.05 / 0.09, rel=0.05)


def test_with_speed_assistance_on_the_rider_keeps_a_share_of_their_room_time(st_narrow):
    """Modes 2 and 3 (the node's speed assistance on) scale the room time by sc_room_fraction;
    modes 0 and 1 leave the rider as they are. A 0.05 m room at room time 0.1 s is passed at
    0.5 m/s, at 0.625 m/s with 0.8 of it."""
    s, room = (np.asarray(a) for a in B.plan_room(st_narrow))
    rs = B.RiderState(*([None] * len(B.RiderState._fields)))._replace(room_s=jnp.asarray(s), room=jnp.asarray(room))
    here = np.argmin(np.abs(s - 1.0))
    Prof = collections.namedtuple("Prof", "decel brake_judgement room_time sc_room_fraction")
    prof = Prof(0.4, 1.0, jnp.float32(0.1), jnp.float32(0.8))
    for mode, room_time in ((0, 0.1), (1, 0.1), (2, 0.08), (3, 0.08)):
        p = B.in_mode(prof, mode)
        assert float(p.room_time) == pytest.approx(room_time, rel=1e-6)
        assert float(B._room_limits(rs, jnp.float32(1.0), p)[here]) == pytest.approx(0.05 / room_time, rel=0.05)
