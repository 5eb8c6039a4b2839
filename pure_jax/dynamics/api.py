"""The dynamics contract (docs/ARCHITECTURE.md): commands, observations, backends."""
from __future__ import annotations

from typing import Any, Callable, NamedTuple

import jax
import jax.numpy as jnp

from pure_jax import reductions

FALL_TILT = jnp.deg2rad(30.0)   # rad: beyond this total body tilt the robot has fallen


class Command(NamedTuple):
    vel: jnp.ndarray        # (2,) m/s, robot frame: the velocity the low-level controller tracks
    yaw_rate: jnp.ndarray   # () rad/s


def command(vx=0.0, vy=0.0, yaw_rate=0.0) -> Command:
    return Command(jnp.stack([jnp.asarray(vx, float), jnp.asarray(vy, float)]),
                   jnp.asarray(yaw_rate, float))


class Observation(NamedTuple):
    pos: jnp.ndarray          # (2,) world, m (robot centre over the ball's floor contact)
    yaw: jnp.ndarray          # ()
    vel: jnp.ndarray          # (2,) world, m/s
    vel_robot: jnp.ndarray    # (2,) robot frame, m/s  (what odometry reports)
    yaw_rate: jnp.ndarray     # ()
    tilt: jnp.ndarray         # (2,) body tilt (pitch forward, roll left), rad
    torso: jnp.ndarray        # (2,) rider torso lean relative to the seat, rad
    torso_rate: jnp.ndarray   # (2,) rad/s
    seat_moment: jnp.ndarray  # (2,) Nm the torso exerts on the seat (sagittal, frontal)
    fallen: jnp.ndarray       # () bool, latched
    diverged: jnp.ndarray     # () bool, latched


class Backend(NamedTuple):
    name: str
    dt: float
    init: Callable[..., Any]     # (rider, pose (3,)) -> state
    step: Callable[..., Any]     # (state, cmd, torso_torque (2,), ext_force (2,), rider) -> state
    observe: Callable[..., Observation]


def rot2(yaw):
    c, s = jnp.cos(yaw), jnp.sin(yaw)
    return jnp.array([[c, -s], [s, c]])


def safe_norm(x):
    return jnp.sqrt(reductions.sum(x * x) + 1e-12)


def all_finite(tree) -> jnp.ndarray:
    leaves = [jnp.all(jnp.isfinite(x)) for x in jax.tree_util.tree_leaves(tree)
              if jnp.issubdtype(jnp.asarray(x).dtype, jnp.inexact)]
    return jnp.all(jnp.stack(leaves)) if leaves else jnp.bool_(True)


def latch(old_phys, new_phys, old_fallen, old_diverged, tilt_new):
    """Fall/divergence latches; returns (physical state, fallen, diverged).

    A non-finite new state is never kept (the old one is); once fallen, the state is frozen
    (the first state past 30 deg is kept, then nothing moves), so nothing downstream sees NaN.
    """
    finite = all_finite(new_phys)
    diverged = old_diverged | ~finite
    fell = safe_norm(jnp.where(finite, tilt_new, 0.0)) > FALL_TILT
    fallen = old_fallen | ~finite | fell
    keep_old = old_fallen | ~finite
    phys = jax.tree_util.tree_map(lambda a, b: jnp.where(keep_old, a, b), old_phys, new_phys)
    return phys, fallen, diverged
