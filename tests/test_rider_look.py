"""The rider looks ahead on some ticks and holds what they saw on the others (behaviour.act ``fresh``)."""
import jax
import jax.numpy as jnp
import numpy as np
import pytest
from test_rider_behaviour import BOXED, DT, STRAIGHT, make_profile, obs_at

from pure_jax.rider import behaviour as B


def _act(rs, course, pos, vel, fresh):
    return B.act(make_profile(), rs, obs_at(jnp.asarray(pos, jnp.float32), jnp.asarray(vel, jnp.float32)), course,
                 jax.random.PRNGKey(0), DT, fresh=fresh)[0]


@pytest.mark.slow
def test_look_then_hold_the_box_ahead():
    rs0 = B.init_rider(make_profile(), BOXED)
    looked = _act(rs0, BOXED, [1.0, 0.0], [0.5, 0.0], True)
    every = _act(rs0, BOXED, [1.0, 0.0], [0.5, 0.0], None)
    # on the route's centre line the rider's wish points straight down the route (+x)
    np.testing.assert_allclose(np.asarray(looked.seen_dir), [1.0, 0.0], atol=1e-6)
    # the box (centre x = 3, 0.4 m x 1.0 m, yawed 0.3 rad): its face toward the robot crosses
    # the 0.2 m strip between x = 2.73 (at y = +0.2) and 2.85 (y = -0.2); the perception's
    # bounding box of box + strip is at most that near: 1.73 m from x = 1 at the most
    assert 1.5 < float(looked.seen_dist) <= 1.73 + 1e-4
    assert float(looked.seen_dist) == float(B._box_ahead(BOXED, jnp.array([1.0, 0.0]), looked.seen_dir))
    assert float(every.seen_dist) == float(looked.seen_dist)
    assert float(every.target_speed) == float(looked.target_speed)
    # 0.3 m on (and 5 cm aside), without looking: the held distance less the 0.3 m travelled along
    held = _act(looked, BOXED, [1.3, 0.05], [0.5, 0.0], False)
    assert float(held.seen_dist) == pytest.approx(float(looked.seen_dist) - 0.3, abs=1e-6)
    np.testing.assert_array_equal(np.asarray(held.seen_origin), [1.0, 0.0])
    # a traced flag (as the closed loop passes it) gives the same
    traced = jax.jit(lambda f: _act(looked, BOXED, [1.3, 0.05], [0.5, 0.0], f))(jnp.bool_(False))
    assert float(traced.seen_dist) == pytest.approx(float(held.seen_dist), abs=1e-6)


@pytest.mark.slow
def test_nothing_ahead_stays_nothing_ahead():
    rs0 = B.init_rider(make_profile(), STRAIGHT)
    looked = _act(rs0, STRAIGHT, [1.0, 0.0], [0.5, 0.0], True)
    assert float(looked.seen_dist) == B.PERCEPTION_RANGE
    held = _act(looked, STRAIGHT, [1.5, 0.0], [0.5, 0.0], False)
    assert float(held.seen_dist) == B.PERCEPTION_RANGE
