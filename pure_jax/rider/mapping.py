"""The node's lean-to-command mapping (torso-dynamics estimation), onboard.md.

``lx = (1 - cmd_fuse) * clip(pitch_deg / hri_range_imu) + cmd_fuse * clip(seat_sagittal / hri_range_fss)``
``ly = (1 - cmd_fuse) * clip(roll_deg / hri_range_imu) + cmd_fuse * clip(seat_frontal / hri_range_fss)``
``az = clip(twist_deg / (hri_range_yaw_right if twist_deg >= 0 else hri_range_yaw_left))``
``usr = M * (lx, ly, -az)``, ``M = max_speed / ball_radius`` (rad/s of the ball).

Signs: torso pitch forward / roll left (radians in ``obs.torso``) and positive seat moments
drive forward / left. Twist: **positive twist_deg is a twist to the right (clockwise seen
from above)** and uses ``hri_range_yaw_right``; it gives ``usr_z < 0``, a clockwise spin
(yaw counter-clockwise positive), so the node's ``-az`` turns the robot the way the rider
twists. Negative twist (left) uses ``hri_range_yaw_left``. Ranges are floored at a tiny
positive value so a zero range saturates instead of producing NaN.
"""
from __future__ import annotations

import jax.numpy as jnp

_TINY = 1e-6


def _ratio(x, r):
    return jnp.clip(x / jnp.maximum(r, _TINY), -1.0, 1.0)


def lean_to_command(max_speed, ball_radius, ranges, obs, twist_deg):
    """usr (3,) rad/s of the ball from the rider's lean, seat moments and twist."""
    torso_deg = jnp.rad2deg(jnp.asarray(obs.torso, jnp.float32))
    seat = jnp.asarray(obs.seat_moment, jnp.float32)
    fuse = jnp.asarray(ranges.cmd_fuse, jnp.float32)
    lxy = (1.0 - fuse) * _ratio(torso_deg, ranges.imu_deg) + fuse * _ratio(seat, ranges.fss_Nm)
    twist = jnp.asarray(twist_deg, jnp.float32)
    yaw_range = jnp.where(twist >= 0, ranges.yaw_right_deg, ranges.yaw_left_deg)
    az = _ratio(twist, yaw_range)
    m = jnp.asarray(max_speed, jnp.float32) / jnp.maximum(jnp.asarray(ball_radius, jnp.float32), _TINY)
    return m * jnp.stack([lxy[0], lxy[1], -az])
