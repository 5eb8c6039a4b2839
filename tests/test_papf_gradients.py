"""Gradients of the smooth controller: reverse and forward mode against finite differences.

Run in float64 (``jax.enable_x64``) so central differences are accurate to ~1e-8; the
scenarios are built so that each tuned parameter matters (no saturation, the cascade
braking in x, a memory different from the command, obstacles in both strips).
"""
import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from pure_jax.papf import ControllerState, replay, tick
from pure_jax.params import controller_params

NAMES = ("eta", "zeta", "epsilon", "FB_coef", "LR_coef")
THETA0 = np.array([5.0, 1.0, 0.96, 0.25, 1.0])  # the node's defaults
TEMPERATURE = 0.05


def with_theta(theta):
    p = controller_params()
    return p._replace(**{n: theta[i] for i, n in enumerate(NAMES)})


def one_tick_scene():
    # front obstacle beams at 0 and +-0.06 rad, r = 1.1 (padded 0.8), thr = 2 (s_norm + 0.5) ~ 1.8
    # side beams at 1.3 rad, r = 1.2 (rx = 0.32 <= 0.5), uy > 0: left/right force
    a = np.array([0.0, 0.06, -0.06, 1.3, 1.35, 2.5, -2.0, 3.1])
    r = np.array([1.1, 1.1, 1.12, 1.2, 1.3, 4.0, np.nan, np.inf])
    M = 1.0 / 0.1143
    usr = np.array([0.5 * M, 0.3 * M, 0.0])
    odom = np.array([0.4, 0.3])  # v = (3.5, 2.6) rad/s: faster than (ix, iy) ~ (3, 2.1): both cascades brake
    old = np.array([1.0, -0.5])
    return r, a, usr, odom, old


def tick_loss(theta, scene):
    r, a, usr, odom, old = scene
    _, out = tick(with_theta(theta), ControllerState(old), r, a, usr, odom, 3, False, TEMPERATURE)
    return out.vel_cmd[0] + 0.7 * out.vel_cmd[1]


def chain_log(n=20, nb=24):
    """A robot closing on a wall ahead and one to the left, accelerating past its command."""
    a = -math.pi + 2 * math.pi * np.arange(nb) / nb
    k = np.arange(n)[:, None]
    d_front = 1.6 - 0.02 * k          # wall ahead at x = d
    d_left = 1.0 - 0.005 * k          # wall at y = d
    c, s = np.cos(a)[None], np.sin(a)[None]
    with np.errstate(divide="ignore"):
        t_front = np.where(c > 0, d_front / c, np.inf)
        t_left = np.where(s > 0, d_left / s, np.inf)
    r = np.minimum(np.minimum(t_front, t_left), 7.0)
    r[3, 5] = np.nan
    M = 1.0 / 0.1143
    usr = np.tile([0.55 * M, 0.25 * M, 0.0], (n, 1))
    odom = np.stack([0.2 + 0.02 * np.arange(n), 0.05 + 0.005 * np.arange(n)], axis=1)
    return r, a[0], a[1] - a[0], usr, odom


def chain_loss(theta, log):
    out = replay(with_theta(theta), *log, mode=3, temperature=TEMPERATURE)
    w = jnp.linspace(0.5, 1.5, out["vel_cmd"].shape[0])
    return jnp.sum(w * (out["vel_cmd"][:, 0] + 0.5 * out["vel_cmd"][:, 1]))


def central_fd(f, theta, h=1e-5):
    g = np.zeros_like(theta)
    for i in range(theta.size):
        e = np.zeros_like(theta)
        e[i] = h * max(1.0, abs(theta[i]))
        g[i] = (float(f(theta + e)) - float(f(theta - e))) / (2 * e[i])
    return g


TICK_LOSS = jax.jit(tick_loss)
TICK_GRAD = jax.jit(jax.grad(tick_loss))
TICK_JACFWD = jax.jit(jax.jacfwd(tick_loss))
CHAIN_LOSS = jax.jit(chain_loss)
CHAIN_GRAD = jax.jit(jax.grad(chain_loss))
CHAIN_JACFWD = jax.jit(jax.jacfwd(chain_loss))


@pytest.mark.parametrize("which", ["tick", pytest.param("chain", marks=pytest.mark.slow)])
def test_gradients_match_finite_differences(which):
    with jax.enable_x64(True):
        if which == "tick":
            data = tuple(jnp.asarray(x, jnp.float64) for x in one_tick_scene())
            loss, grad, jacfwd = TICK_LOSS, TICK_GRAD, TICK_JACFWD
        else:
            data = tuple(jnp.asarray(x, jnp.float64) for x in chain_log())
            loss, grad, jacfwd = CHAIN_LOSS, CHAIN_GRAD, CHAIN_JACFWD
        theta = jnp.asarray(THETA0)
        g_rev = np.asarray(grad(theta, data))
        g_fwd = np.asarray(jacfwd(theta, data))
        g_fd = central_fd(lambda t: loss(jnp.asarray(t), data), np.asarray(THETA0))
    assert g_rev.dtype == np.float64
    for i, name in enumerate(NAMES):
        # the scene is sensitive to every parameter
        assert abs(g_fd[i]) > 1e-3, (name, g_fd[i])
        assert np.sign(g_rev[i]) == np.sign(g_fd[i]), (name, g_rev[i], g_fd[i])
        assert abs(g_rev[i] - g_fd[i]) <= 0.05 * abs(g_fd[i]), (name, g_rev[i], g_fd[i])
        assert abs(g_fwd[i] - g_rev[i]) <= 1e-4 * abs(g_rev[i]), (name, g_fwd[i], g_rev[i])


def test_gradients_in_state_usr_odom_and_at_zero_temperature_are_finite():
    r, a, usr, odom, old = one_tick_scene()

    def f(old, usr, odom, t):
        _, out = tick(controller_params(), ControllerState(old), r, a, usr, odom, 3, False, t)
        return jnp.sum(out.vel_cmd)

    g = jax.jit(jax.grad(f, argnums=(0, 1, 2)))
    for t in (0.0, TEMPERATURE):
        gs = g(jnp.asarray(old, jnp.float32), jnp.asarray(usr, jnp.float32), jnp.asarray(odom, jnp.float32),
               jnp.float32(t))
        for x in gs:
            assert np.all(np.isfinite(np.asarray(x)))
        # d vel_x / d old_x = epsilon
        np.testing.assert_allclose(float(gs[0][0]), 0.96, rtol=1e-5)
    # zero velocity: the safe norm keeps the derivative finite
    gs = g(jnp.zeros(2), jnp.asarray(usr, jnp.float32), jnp.zeros(2), jnp.float32(TEMPERATURE))
    assert all(np.all(np.isfinite(np.asarray(x))) for x in gs)
