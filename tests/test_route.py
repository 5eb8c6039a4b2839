"""The world's route geometry and the rider's look ahead through the scan's slab test, by hand."""
import jax.numpy as jnp
import numpy as np
import pytest
from test_rider_behaviour import make_course

from pure_jax.rider import behaviour as B
from pure_jax.world import route

# an L: 2 m along +x, then 2 m along +y, a repeated point at the corner and padding after
L_COURSE = make_course([[0, 0], [2, 0], [2, 0], [2, 2]])


def test_route_segments_by_hand():
    r = route.from_course(L_COURSE)
    assert float(route.length(r)) == pytest.approx(4.0)
    # the repeated point is no segment; the last valid one is the third (index 2)
    np.testing.assert_array_equal(np.asarray(r.valid[:4]), [True, False, True, False])
    assert int(r.last) == 2
    p, d = route.point_at(r, 3.0)
    np.testing.assert_allclose(np.asarray(p), [2.0, 1.0], atol=1e-6)
    np.testing.assert_allclose(np.asarray(d), [0.0, 1.0], atol=1e-6)
    # past the end the last segment goes on straight
    np.testing.assert_allclose(np.asarray(route.point_at(r, 5.0)[0]), [2.0, 3.0], atol=1e-6)


def test_project_and_progress_by_hand():
    r = route.from_course(L_COURSE)
    # (1.5, 1.0): 0.5 m from the second leg (arc 3.0), 1.0 m from the first (arc 1.5)
    assert float(route.progress(r, jnp.array([1.5, 1.0]))) == pytest.approx(3.0, abs=1e-6)
    # a window [0, 2] sees the first leg only: the nearest point there is (1.5, 0)
    assert float(route.project(r, jnp.array([1.5, 1.0]), 0.0, 2.0)) == pytest.approx(1.5, abs=1e-6)
    # beyond the end: progress stops at the route's length, a window reaching past it goes on
    assert float(route.progress(r, jnp.array([2.0, 3.0]))) == pytest.approx(4.0, abs=1e-6)
    assert float(route.project(r, jnp.array([2.0, 3.0]), 3.5, 6.0)) == pytest.approx(5.0, abs=1e-6)
    # a window with no route point in it keeps its start
    assert float(route.project(r, jnp.array([0.0, 0.0]), 7.0, 8.0)) == pytest.approx(7.0)


@pytest.mark.parametrize("box, expect", [
    ((3.0, 0.0, 1.0, 1.0, 0.0), 2.5),                                   # dead ahead: its near face at x = 2.5
    ((3.0, 0.5 + B.PERCEPTION_HALF_WIDTH - 0.01, 1.0, 1.0, 0.0), 2.5),  # its edge just inside the strip
    ((3.0, 0.5 + B.PERCEPTION_HALF_WIDTH + 0.01, 1.0, 1.0, 0.0), B.PERCEPTION_RANGE),   # just outside
    ((0.2, 0.0, 1.0, 1.0, 0.0), 0.0),                                   # the rider inside it
    ((9.0, 0.0, 1.0, 1.0, 0.0), B.PERCEPTION_RANGE),                    # beyond the range (8.5 m)
    ((-3.0, 0.0, 1.0, 1.0, 0.0), B.PERCEPTION_RANGE),                   # behind
])
def test_box_ahead_by_hand(box, expect):
    course = make_course([[0, 0], [12, 0]], boxes=[box])
    got = float(B._box_ahead(course, jnp.array([0.0, 0.0]), jnp.array([1.0, 0.0])))
    assert got == pytest.approx(expect, abs=1e-5)


def test_box_ahead_of_a_turned_box_by_hand():
    """A 1 m square turned 45 degrees, centred 3 m ahead: its corner points at the rider,
    1/sqrt(2) m before the centre. Grown by the strip in its own axes, the box's half sizes are
    0.5 + 0.2 / sqrt(2) each, so the ray enters at x = 3 - sqrt(2) (0.5 + 0.2 / sqrt(2)) = 2.093 m."""
    course = make_course([[0, 0], [12, 0]], boxes=[(3.0, 0.0, 1.0, 1.0, np.pi / 4)])
    got = float(B._box_ahead(course, jnp.array([0.0, 0.0]), jnp.array([1.0, 0.0])))
    half = 0.5 + B.PERCEPTION_HALF_WIDTH / np.sqrt(2)
    assert got == pytest.approx(3.0 - np.sqrt(2) * half, abs=1e-5)
