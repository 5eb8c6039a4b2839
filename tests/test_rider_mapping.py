"""The lean-to-command mapping of onboard.md, worked by hand."""
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from pure_jax.rider import TesRanges, lean_to_command


class Obs(NamedTuple):
    torso: jnp.ndarray
    seat_moment: jnp.ndarray


R = TesRanges(imu_deg=20.0, yaw_right_deg=10.0, yaw_left_deg=30.0, fss_Nm=50.0, cmd_fuse=0.7)
M = 1.0 / 0.1143


def usr(pitch_deg, roll_deg, seat, twist, ranges=R, max_speed=1.0, ball=0.1143):
    obs = Obs(torso=jnp.deg2rad(jnp.array([pitch_deg, roll_deg], jnp.float32)),
              seat_moment=jnp.array(seat, jnp.float32))
    return np.asarray(lean_to_command(max_speed, ball, ranges, obs, twist))


def test_worked_example():
    # lx = 0.3 * (10/20) + 0.7 * (25/50) = 0.5; ly = 0.3 * (-5/20) + 0.7 * (-10/50) = -0.215
    out = usr(10.0, -5.0, [25.0, -10.0], 0.0)
    np.testing.assert_allclose(out, [0.5 * M, -0.215 * M, 0.0], rtol=1e-5, atol=1e-5)


def test_clipping_each_channel():
    # pitch 40 deg clips to 1; seat 20/50 = 0.4 -> lx = 0.3 + 0.28 = 0.58
    # roll -90 deg clips to -1, seat -200 clips to -1 -> ly = -1
    out = usr(40.0, -90.0, [20.0, -200.0], 0.0)
    np.testing.assert_allclose(out[:2], [0.58 * M, -1.0 * M], rtol=1e-5)
    out = usr(90.0, 90.0, [500.0, 500.0], 500.0)
    np.testing.assert_allclose(out, [M, M, -M], rtol=1e-5)


def test_yaw_sign_cases():
    # right twist (positive) uses yaw_right: 5/10 = 0.5 -> usr_z = -0.5 M (clockwise)
    np.testing.assert_allclose(usr(0, 0, [0, 0], 5.0)[2], -0.5 * M, rtol=1e-5)
    # left twist (negative) uses yaw_left: -15/30 = -0.5 -> usr_z = +0.5 M (counter-clockwise)
    np.testing.assert_allclose(usr(0, 0, [0, 0], -15.0)[2], 0.5 * M, rtol=1e-5)
    # beyond the range: clipped
    np.testing.assert_allclose(usr(0, 0, [0, 0], -45.0)[2], M, rtol=1e-5)
    np.testing.assert_allclose(usr(0, 0, [0, 0], 12.0)[2], -M, rtol=1e-5)


def test_units_and_fuse_extremes():
    imu_only = R._replace(cmd_fuse=0.0)
    np.testing.assert_allclose(usr(10, 0, [100, 0], 0, imu_only, max_speed=0.5, ball=0.2)[0], 0.5 / 0.2 * 0.5, rtol=1e-5)
    seat_only = R._replace(cmd_fuse=1.0)
    np.testing.assert_allclose(usr(30, 0, [10, 0], 0, seat_only)[0], 0.2 * M, rtol=1e-5)


def test_zero_ranges_never_nan():
    zero = TesRanges(0.0, 0.0, 0.0, 0.0, 0.7)
    for args in [(0, 0, [0, 0], 0.0), (1, -1, [1, -1], 1.0), (-1, 1, [-1, 1], -1.0)]:
        out = usr(*args, ranges=zero)
        assert np.all(np.isfinite(out))
    g = jax.grad(lambda t: lean_to_command(1.0, 0.1143, zero, Obs(t, jnp.zeros(2)), 0.0).sum())(jnp.zeros(2))
    assert np.all(np.isfinite(np.asarray(g)))


def test_batches_under_vmap():
    obs = Obs(torso=jnp.deg2rad(jnp.array([[10.0, 0.0], [-10.0, 5.0]])), seat_moment=jnp.zeros((2, 2)))
    out = jax.vmap(lambda o, tw: lean_to_command(1.0, 0.1143, R, o, tw))(obs, jnp.array([0.0, 5.0]))
    assert out.shape == (2, 3)
    np.testing.assert_allclose(np.asarray(out[:, 0]), [0.15 * M, -0.15 * M], rtol=1e-5)
