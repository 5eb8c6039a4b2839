"""pure_jax.dynamics: MJCF, reduced and MJX backends, LQR-PI, step response, gradients.

Compiles are shared: one batched scenario rollout per backend (all balance / push / step /
lean / fall cases in one batch), one raw MJX stepping scan (against native MuJoCo), one
forward-mode gradient rollout per backend in float64. MJX compiles: 3.
"""
from __future__ import annotations

import functools
import importlib
import json

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from pure_jax import dynamics
from pure_jax.dynamics import lqr, plane, reduced
from pure_jax.dynamics import robot as rb
from pure_jax.dynamics.api import command

mb = importlib.import_module("pure_jax.dynamics.mjx_backend")

DT = 1.0 / 200.0
T = 600                        # 3 s
PUSH = (int(0.5 / DT), int(0.7 / DT))
HEIGHT = 1.70

# scenario table: name, rider mass, initial tilt, command vx, torso torque (2,), push (2,) N,
# scale on the balance gains (0: motors off, so it falls; the controller itself recovers even
# from 0.5 rad, and 1000 N pushes)
SCENARIOS = [
    ("step_55", 55.0, (0.0, 0.0), 0.5, (0.0, 0.0), (0.0, 0.0), 1.0),
    ("tilt_45", 45.0, (0.05, 0.0), 0.0, (0.0, 0.0), (0.0, 0.0), 1.0),
    ("tilt_70", 70.0, (0.05, -0.04), 0.0, (0.0, 0.0), (0.0, 0.0), 1.0),
    ("tilt_norider", 0.0, (0.04, 0.04), 0.0, (0.0, 0.0), (0.0, 0.0), 1.0),
    ("push_45", 45.0, (0.0, 0.0), 0.0, (0.0, 0.0), (150.0, 0.0), 1.0),
    ("push_70", 70.0, (0.0, 0.0), 0.0, (0.0, 0.0), (0.0, -150.0), 1.0),
    ("lean_55", 55.0, (0.0, 0.0), 0.0, (100.0, 0.0), (0.0, 0.0), 1.0),
    ("lean_counter_55", 55.0, (0.0, 0.0), -0.5, (100.0, 0.0), (0.0, 0.0), 1.0),
    ("fall_55", 55.0, (0.05, 0.02), 0.0, (0.0, 0.0), (0.0, 0.0), 0.0),
    ("turn_55", 55.0, (0.0, 0.0), 0.3, (0.0, 0.0), (0.0, 0.0), 1.0),
]
YAW_RATE_CMD = {"turn_55": 0.8}
IDX = {s[0]: i for i, s in enumerate(SCENARIOS)}


def _inputs():
    f = lambda k: jnp.asarray(np.array([s[k] for s in SCENARIOS], np.float32))
    wz = jnp.asarray(np.array([YAW_RATE_CMD.get(s[0], 0.0) for s in SCENARIOS], np.float32))
    return f(1), f(2), f(3), f(4), f(5), f(6), wz


def _scenario_rollout(make_backend, set_tilt):
    def one(mass, tilt, vx, tq, push, gain_scale, yaw_rate):
        backend = make_backend(lqr.scale_gains(lqr.GAINS, gain_scale))
        rider = rb.make_rider(mass, HEIGHT)
        s = set_tilt(backend.init(rider, jnp.zeros(3)), tilt)
        cmd = command(vx, 0.0, yaw_rate)

        def body(s, k):
            f = jnp.where((k >= PUSH[0]) & (k < PUSH[1]), push, 0.0)
            s = backend.step(s, cmd, tq, f, rider)
            o = backend.observe(s)
            return s, (o.vel_robot, o.tilt, o.pos, o.torso, o.fallen, o.diverged, o.seat_moment, o.yaw,
                       o.yaw_rate)

        return jax.lax.scan(body, s, jnp.arange(T))[1]

    return jax.jit(jax.vmap(one))


@functools.lru_cache(maxsize=None)
def scenarios(name):
    if name == "reduced":
        fn = _scenario_rollout(dynamics.reduced_backend, reduced.set_tilt)
    else:
        fn = _scenario_rollout(dynamics.mjx_backend, mb.set_tilt)
    out = fn(*_inputs())
    names = ("vel", "tilt", "pos", "torso", "fallen", "diverged", "seat", "yaw", "yaw_rate")
    return {k: np.asarray(v) for k, v in zip(names, out)}   # each (B, T, ...)


BACKENDS = ["reduced", "mjx"]
#: the backends, MJX's cases in the slow tier only (its programs take tens of seconds to compile)
BACKENDS_MJX_SLOW = ["reduced", pytest.param("mjx", marks=pytest.mark.slow)]


# ---------------------------------------------------------------- model and parameters
def test_mjcf_and_constants():
    m = mujoco.MjModel.from_xml_path(dynamics.MJCF_PATH)
    assert m.nu == 5 and m.nq == 13 and m.nv == 11
    r = rb.ROBOT
    assert r.ball_radius == pytest.approx(0.1143)
    assert r.robot_mass == pytest.approx(37.0, abs=1.0)
    assert 0.55 <= r.seat_height + r.ball_radius <= 0.65
    # the MJCF's rider is the nominal rider of rider_params
    rp = rb.rider_params(rb.nominal_rider())
    tid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "torso")
    lid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "rider_lower")
    np.testing.assert_allclose(m.body_mass[[lid, tid]], [rp.lower_mass, rp.torso_mass], rtol=1e-4)
    np.testing.assert_allclose(m.body_inertia[tid], rp.torso_inertia, rtol=1e-4)
    np.testing.assert_allclose(m.body_ipos[tid][2], rp.torso_com, rtol=1e-4)
    np.testing.assert_allclose(m.jnt_stiffness[-2:], rp.trunk_stiffness, rtol=1e-4)
    np.testing.assert_allclose(m.dof_damping[-2:], rp.trunk_damping, rtol=1e-4)
    assert mb.SUBSTEPS * m.opt.timestep == pytest.approx(DT)


def test_model_for_rider_matches_mujoco_compiler():
    """Writing a 70 kg, 1.85 m rider into the MJX model fields equals recompiling the MJCF."""
    rider = rb.make_rider(70.0, 1.85)
    rp = rb.rider_params(rider)
    spec = mujoco.MjSpec.from_file(dynamics.MJCF_PATH)
    for name, mass, com, inertia in (("rider_lower", rp.lower_mass, rp.lower_com, rp.lower_inertia),
                                     ("torso", rp.torso_mass, rp.torso_com, rp.torso_inertia)):
        b = spec.body(name)
        b.mass, b.ipos, b.inertia = float(mass), [0, 0, float(com)], np.asarray(inertia, float)
    for j in ("torso_pitch", "torso_roll"):
        spec.joint(j).stiffness = [float(rp.trunk_stiffness), 0.0, 0.0]   # (linear, polynomial terms)
        spec.joint(j).damping = [float(rp.trunk_damping), 0.0, 0.0]
    ref = spec.compile()
    m, _ = mb.model_for_rider(mb.mjx_model()[0], rider)
    for f in ("body_mass", "body_ipos", "body_inertia", "body_subtreemass", "jnt_stiffness", "dof_damping"):
        np.testing.assert_allclose(np.asarray(getattr(m, f)), getattr(ref, f), rtol=1e-5, atol=1e-5, err_msg=f)


@pytest.mark.slow
def test_lagrangian_matches_hand_derivation():
    """The autodiff EoM of one plane equal the hand-derived mass matrix and gravity terms."""
    p = rb.plane_params(rb.rider_params(rb.nominal_rider()), 1)
    q = jnp.array([0.3, 0.1, -0.2])
    th, al = q[1], q[2]
    r, mb_, l, h, d = p.r, p.m_body, p.l_body, p.h_seat, p.d_torso
    mt = p.m_torso
    m00 = p.m_ball * r ** 2 + p.i_ball + (mb_ + mt) * r ** 2
    m01 = mb_ * r * l * jnp.cos(th) + mt * r * (h * jnp.cos(th) + d * jnp.cos(th + al))
    m02 = mt * r * d * jnp.cos(th + al)
    m11 = mb_ * l ** 2 + p.i_body + mt * (h ** 2 + d ** 2 + 2 * h * d * jnp.cos(al)) + p.i_torso
    m12 = mt * (d ** 2 + h * d * jnp.cos(al)) + p.i_torso
    m22 = mt * d ** 2 + p.i_torso
    want = jnp.array([[m00, m01, m02], [m01, m11, m12], [m02, m12, m22]])
    np.testing.assert_allclose(plane.mass_matrix(p, q), want, rtol=1e-5)
    # at rest: M qdd = Q - dV/dq
    qdd = plane.accelerations_autodiff(p, q, jnp.zeros(3), 0.0, 0.0, 0.0)
    dv = jnp.array([0.0, -p.g * (mb_ * l + mt * h) * jnp.sin(th) - p.g * mt * d * jnp.sin(th + al),
                    -p.g * mt * d * jnp.sin(th + al)])
    q_force = jnp.array([0.0, 0.0, -p.k_trunk * al])
    np.testing.assert_allclose(want @ qdd, q_force - dv, rtol=1e-4, atol=1e-4)


@pytest.mark.slow
def test_closed_form_equals_lagrangian_autodiff():
    key = jax.random.PRNGKey(0)
    for axis in (1, 0):
        p = rb.plane_params(rb.rider_params(rb.make_rider(62.0, 1.75)), axis)
        for k in range(3):
            a, b, c = jax.random.split(jax.random.fold_in(key, 10 * axis + k), 3)
            q = jax.random.uniform(a, (3,), minval=-0.6, maxval=0.6)
            qd = jax.random.uniform(b, (3,), minval=-2.0, maxval=2.0)
            u = jax.random.uniform(c, (4,), minval=-30.0, maxval=30.0)
            extra = jnp.array([1.0, -2.0, 0.5])
            want = plane.accelerations_autodiff(p, q, qd, u[0], u[1], u[2], extra)
            got = plane.accelerations(p, q, qd, u[0], u[1], u[2], extra)
            np.testing.assert_allclose(got, want, rtol=2e-4, atol=2e-4)
            jac = jax.jacfwd(lambda qq: plane.horizontal_points(p, qq))(q)
            np.testing.assert_allclose(plane.horizontal_jacobian(p, q), jac, rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("form", [pytest.param("stacked", marks=pytest.mark.slow), "scalars"])
def test_reduced_derivative_equals_lagrangian_autodiff_with_the_turning_frame(form):
    """reduced._deriv and reduced._deriv_scalars (the same equations as per-rider scalars)
    against a reference assembled from autodiff: each plane's Lagrangian accelerations (plane.accelerations_autodiff), the COMs'
    horizontal Jacobians by jacfwd of plane.horizontal_points, and the turning frame's Euler,
    Coriolis and centrifugal forces through them, as the module docstring states them."""
    from pure_jax.dynamics import reduced
    body = rb.make_rider(71.0, 1.68)
    rp, pps = reduced._planes(body)
    iz = rb.yaw_inertia(rp)
    for k in range(3):
        ks = jax.random.split(jax.random.PRNGKey(100 + k), 6)
        q = jax.random.uniform(ks[0], (2, 3), minval=-0.5, maxval=0.5)
        qd = jax.random.uniform(ks[1], (2, 3), minval=-2.0, maxval=2.0)
        tau = jax.random.uniform(ks[2], (3,), minval=-20.0, maxval=20.0)
        tau_r = jax.random.uniform(ks[3], (2,), minval=-10.0, maxval=10.0)
        force = jax.random.uniform(ks[4], (2,), minval=-30.0, maxval=30.0)
        yaw, yaw_rate = 0.7, float(jax.random.uniform(ks[5], (), minval=-1.0, maxval=1.0))
        y = (q, qd, jnp.float32(yaw), jnp.float32(yaw_rate), jnp.zeros(2))
        got = reduced.FORMS[form](pps, iz, y, tau, tau_r, force)

        yaw_acc = tau[2] / iz
        planes = [jax.tree_util.tree_map(lambda x, i=i: x[i], pps) for i in (0, 1)]
        pts = [lambda qq, p=p: plane.horizontal_points(p, qq) - p.r * qq[0] for p in planes]
        rho = [pts[i](q[i]) for i in (0, 1)]
        jac = [jax.jacfwd(lambda qq, p=planes[i]: plane.horizontal_points(p, qq))(q[i]) for i in (0, 1)]
        rho_d = [jax.jvp(pts[i], (q[i],), (qd[i],))[1] for i in (0, 1)]
        m = [jnp.stack([planes[i].m_body, planes[i].m_torso]) for i in (0, 1)]
        fx = m[0] * (yaw_acc * rho[1] + 2 * yaw_rate * rho_d[1] + yaw_rate ** 2 * rho[0])
        fy = m[1] * (-yaw_acc * rho[0] - 2 * yaw_rate * rho_d[0] + yaw_rate ** 2 * rho[1])
        tilt_tau = (tau[0] + tau[2] * jnp.sin(q[1, 1]), tau[1] - tau[2] * jnp.sin(q[0, 1]))
        want = [plane.accelerations_autodiff(planes[i], q[i], qd[i], tilt_tau[i], tau_r[i], force[i],
                                             (fx, fy)[i] @ jac[i]) for i in (0, 1)]
        want[0] = want[0].at[0].add(yaw_rate * qd[1, 0])
        want[1] = want[1].at[0].add(-yaw_rate * qd[0, 0])
        np.testing.assert_allclose(got[1], jnp.stack(want), rtol=2e-4, atol=2e-4)
        np.testing.assert_array_equal(got[0], qd)
        np.testing.assert_allclose(got[3], yaw_acc, rtol=1e-6)
        c, s = np.cos(yaw), np.sin(yaw)
        v = planes[0].r * np.asarray(qd[:, 0])
        np.testing.assert_allclose(got[4], [c * v[0] - s * v[1], s * v[0] + c * v[1]], rtol=1e-5, atol=1e-6)


def test_both_planes_trig_is_each_planes_trig():
    """reduced._planes_trig (both planes' cos and sin as one padded array) against plane.trig of
    each plane, and against numpy: plane by plane, angle by angle (theta, theta + alpha, alpha)."""
    from pure_jax.dynamics import reduced
    q = jnp.asarray([[0.3, -0.2, 0.5], [-1.0, 0.1, -0.4]], jnp.float32)
    cos, sin = reduced._planes_trig(q)
    for p in range(2):
        c1, s1 = plane.trig(q[p])
        th, al = float(q[p, 1]), float(q[p, 2])
        want = np.array([th, th + al, al])
        np.testing.assert_allclose(np.asarray(cos[p]), np.asarray(c1), rtol=0, atol=1e-7)
        np.testing.assert_allclose(np.asarray(sin[p]), np.asarray(s1), rtol=0, atol=1e-7)
        np.testing.assert_allclose(np.asarray(cos[p]), np.cos(want), atol=1e-6)
        np.testing.assert_allclose(np.asarray(sin[p]), np.sin(want), atol=1e-6)


def test_symmetric_solve_and_its_derivatives_match_a_general_solver():
    """plane._solve_sym3 (adjugate, with its own forward derivative dx = M^-1 (db - dM x))
    against numpy's LU solve, and its forward and reverse derivatives against central
    differences of that solve (float64)."""
    rng = np.random.default_rng(7)
    g = rng.standard_normal((3, 3))
    m = g @ g.T + 2.0 * np.eye(3)                    # SPD, like the mass matrix
    b = rng.standard_normal(3)
    dm = rng.standard_normal((3, 3))
    dm = dm + dm.T                                   # a symmetric direction
    db = rng.standard_normal(3)
    entries = lambda a: (a[0, 0], a[0, 1], a[0, 2], a[1, 1], a[1, 2], a[2, 2])
    h = 1e-6
    fd = (np.linalg.solve(m + h * dm, b + h * db) - np.linalg.solve(m - h * dm, b - h * db)) / (2 * h)
    with jax.enable_x64(True):
        x, dx = jax.jvp(plane._solve_sym3, (*entries(jnp.asarray(m)), jnp.asarray(b)),
                        (*entries(jnp.asarray(dm)), jnp.asarray(db)))
        w = jnp.asarray([0.3, -1.2, 0.7])
        grad_b = jax.grad(lambda bb: w @ plane._solve_sym3(*entries(jnp.asarray(m)), bb))(jnp.asarray(b))
    np.testing.assert_allclose(np.asarray(x), np.linalg.solve(m, b), rtol=1e-12)
    np.testing.assert_allclose(np.asarray(dx), fd, rtol=1e-6, atol=1e-9)
    # reverse mode (the transposed forward rule): d(w . x)/db = M^-T w
    np.testing.assert_allclose(np.asarray(grad_b), np.linalg.solve(m.T, np.asarray(w)), rtol=1e-12)


def test_gains_designed_from_model():
    g = lqr.GAINS
    assert g.k.shape == (2, 4) and np.all(np.isfinite(np.asarray(g.k)))
    # the closed loop of the design model is stable
    for axis, k in zip((1, 0), np.asarray(g.k, np.float64)):
        a, b = lqr.plane_linear_model(rb.plane_params(rb.rider_params(rb.nominal_rider()), axis))
        aa, ba = lqr.discrete_augmented(a, b)
        assert np.max(np.abs(np.linalg.eigvals(aa - ba @ k[None]))) < 1.0
    np.testing.assert_allclose(np.asarray(g.torque_limit), 50.0)


# ---------------------------------------------------------------- MJX vs native MuJoCo
@pytest.mark.slow
def test_mjx_matches_native_mujoco():
    mjx = importlib.import_module("pure_jax.quiet").import_mjx()
    m, d0 = mb.mjx_model()
    s = mb.set_tilt(mb.init(rb.nominal_rider(), jnp.array([0.2, -0.1, 0.4])), jnp.array([0.03, -0.02]))
    qvel0 = np.zeros(11, np.float32)
    qvel0[0], qvel0[7], qvel0[9] = 0.2, 0.1, -0.3
    ctrl = np.array([4.0, -3.0, 1.5, 20.0, -10.0], np.float32)
    n = 200   # 0.2 s of 1 ms steps

    @jax.jit
    def run(qpos, qvel):
        d = d0.replace(qpos=qpos, qvel=qvel, ctrl=jnp.asarray(ctrl))
        return jax.lax.fori_loop(0, n, lambda i, dd: mjx.step(m, dd), d)

    d = run(s.data.qpos, jnp.asarray(qvel0))
    md = mujoco.MjData(mb.MJ_MODEL)
    md.qpos[:] = np.asarray(s.data.qpos, np.float64)
    md.qvel[:] = qvel0
    md.ctrl[:] = ctrl
    for _ in range(n):
        mujoco.mj_step(mb.MJ_MODEL, md)
    np.testing.assert_allclose(np.asarray(d.qpos), md.qpos, atol=2e-3)
    np.testing.assert_allclose(np.asarray(d.qvel), md.qvel, atol=2e-2)
    # and it moved: the comparison is not trivial
    assert np.abs(md.qvel[6:11]).max() > 0.1


# ---------------------------------------------------------------- closed-loop behaviour
@pytest.mark.parametrize("name", BACKENDS_MJX_SLOW)
def test_balance_from_tilt(name):
    out = scenarios(name)
    for sc in ("tilt_45", "tilt_70", "tilt_norider"):
        i = IDX[sc]
        assert not out["fallen"][i].any(), sc
        assert np.abs(out["tilt"][i, -1]).max() < 0.01, sc
        assert np.abs(out["vel"][i, -1]).max() < 0.05, sc
        assert np.abs(out["tilt"][i, :50]).max() > 0.03, sc   # it did start tilted


@pytest.mark.parametrize("name", BACKENDS_MJX_SLOW)
def test_balance_after_push(name):
    out = scenarios(name)
    for sc, ax in (("push_45", 0), ("push_70", 1)):
        i = IDX[sc]
        assert not out["fallen"][i].any(), sc
        assert np.abs(out["vel"][i, :, ax]).max() > 0.1, sc   # the push moved it
        assert np.abs(out["tilt"][i, -1]).max() < 0.01, sc
        assert np.abs(out["vel"][i, -1]).max() < 0.1, sc


def _step_trace(name):
    return scenarios(name)["vel"][IDX["step_55"], :, 0]


@pytest.mark.parametrize("name", BACKENDS_MJX_SLOW)
def test_step_response_shape(name):
    v = _step_trace(name)
    t = (np.arange(T) + 1) * DT
    assert v[t < 0.5].min() < -0.05          # non-minimum phase: first backward
    late = v[t >= 2.5]
    assert np.all(np.abs(late - 0.5) < 0.05)  # settled near 0.5 m/s within 3 s
    assert not scenarios(name)["fallen"][IDX["step_55"]].any()


@pytest.mark.parametrize("eps,d", [(0.0, 20), (0.8, 20), (0.96, 5)])
def test_cascade_gain_limit_of_a_pure_delay_is_where_its_characteristic_roots_leave_the_unit_circle(eps, d):
    """For a robot that answers a command d ticks late and exactly, the node's loop (c_k = -z v_{k-1},
    s_k = (1 - eps) c_k + eps s_{k-1}, v_k = s_{k-d}) has the characteristic polynomial
    q^(d+1) - eps q^d + (1 - eps) z: its stability limit in z from numpy's roots, against the
    step-response bisection (with eps = 0 the limit is exactly 1: |q|^(d+1) = z)."""
    from pure_jax.dynamics import step_response as sr

    def largest_root(z):
        c = np.zeros(d + 2)
        c[0], c[1], c[-1] = 1.0, -eps, (1.0 - eps) * z
        return np.max(np.abs(np.roots(c)))
    lo, hi = 0.0, 10.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if largest_root(mid) < 1.0 else (lo, mid)
    t = (np.arange(600) + 1) * 0.005
    resp = {"t": t, "v": 0.5 * (np.arange(600) >= d)}
    got = sr.cascade_gain_limit(resp, 0.5, eps, seconds=30.0, tol=1e-3)
    assert got == pytest.approx(lo, rel=0.01)
    if eps == 0.0:
        assert lo == pytest.approx(1.0, abs=1e-6)


@pytest.mark.slow
def test_step_response_backends_agree():
    rmse = np.sqrt(np.mean((_step_trace("reduced") - _step_trace("mjx")) ** 2))
    assert rmse <= 0.1 * 0.5, rmse
    tilt_r = scenarios("reduced")["tilt"][IDX["step_55"], :, 0]
    tilt_m = scenarios("mjx")["tilt"][IDX["step_55"], :, 0]
    assert np.sqrt(np.mean((tilt_r - tilt_m) ** 2)) < 0.1 * np.abs(tilt_r).max()


@pytest.mark.parametrize("name", BACKENDS_MJX_SLOW)
def test_passive_compliance(name):
    out = scenarios(name)
    i, j = IDX["lean_55"], IDX["lean_counter_55"]
    assert not out["fallen"][i].any() and not out["fallen"][j].any()
    assert out["torso"][i, -1, 0] > 0.3                  # the rider leans forward
    assert out["seat"][i, -1, 0] > 50.0                  # and the seat feels it
    drift = out["pos"][i, -1, 0]
    assert drift > 1.0                                   # the robot drifts the way the rider leans
    assert out["vel"][i, -1, 0] > 0.3                    # and is still going after 3 s
    assert out["pos"][j, -1, 0] < drift - 0.5            # a backward command counters it
    assert out["vel"][j, -1, 0] < out["vel"][i, -1, 0] - 0.3


@pytest.mark.parametrize("name", BACKENDS_MJX_SLOW)
def test_fall_latched(name):
    out = scenarios(name)
    i = IDX["fall_55"]
    fallen = out["fallen"][i]
    k = int(np.argmax(fallen))
    assert fallen[-1] and fallen[k:].all() and 0 < k < T - 1
    assert np.linalg.norm(out["tilt"][i, k]) > np.deg2rad(30.0)
    assert np.linalg.norm(out["tilt"][i, k - 1]) <= np.deg2rad(30.0)
    # frozen and finite afterwards
    for key in ("tilt", "pos", "vel", "torso"):
        assert np.all(np.isfinite(out[key][i]))
        np.testing.assert_array_equal(out[key][i, k], out[key][i, -1])
    assert not out["diverged"][i].any()
    for sc in IDX:
        if sc != "fall_55":
            assert not out["diverged"][IDX[sc]].any()


def test_nonfinite_latches_diverged_reduced():
    be = dynamics.reduced_backend()
    rider = rb.nominal_rider()
    step = jax.jit(be.step)
    s = be.init(rider, jnp.zeros(3))
    s = step(s, command(0.2), jnp.zeros(2), jnp.zeros(2), rider)
    s2 = step(s, command(0.2), jnp.zeros(2), jnp.array([jnp.nan, 0.0]), rider)
    o = be.observe(s2)
    assert bool(o.diverged) and bool(o.fallen)
    assert all(np.all(np.isfinite(np.asarray(x))) for x in jax.tree_util.tree_leaves(o))
    s3 = step(s2, command(0.2), jnp.zeros(2), jnp.zeros(2), rider)
    np.testing.assert_array_equal(np.asarray(be.observe(s3).pos), np.asarray(o.pos))


@pytest.mark.parametrize("name", BACKENDS_MJX_SLOW)
def test_turning(name):
    """Yaw-rate loop: 0.8 rad/s while driving at 0.3 m/s; the robot-frame velocity turns along."""
    out = scenarios(name)
    i = IDX["turn_55"]
    wz = out["yaw_rate"][i]
    assert abs(wz[-1] - 0.8) < 0.02 and abs(wz[99] - 0.8) < 0.1
    assert out["yaw"][i, -1] == pytest.approx(0.8 * 3.0, abs=0.2)
    # leaning into the turn costs some forward speed (the PI recovers it slowly)
    assert 0.15 < out["vel"][i, -1, 0] < 0.35 and not out["fallen"][i].any()
    assert out["tilt"][i, -1, 1] > 0.0     # leans left into a left turn


@pytest.mark.slow
def test_turning_backends_agree():
    r, m = scenarios("reduced"), scenarios("mjx")
    i = IDX["turn_55"]
    np.testing.assert_allclose(r["yaw_rate"][i], m["yaw_rate"][i], atol=0.03)
    np.testing.assert_allclose(r["vel"][i], m["vel"][i], atol=0.05)
    np.testing.assert_allclose(r["pos"][i], m["pos"][i], atol=0.05)


# ---------------------------------------------------------------- gradients (float64)
GRAD_T = 100   # 0.5 s


def _grad_fn(name):
    def f(p):
        gains = lqr.scale_gains(lqr.GAINS, p[0])
        be = dynamics.reduced_backend(gains) if name == "reduced" else dynamics.mjx_backend(gains)
        set_tilt = reduced.set_tilt if name == "reduced" else mb.set_tilt
        rider = rb.make_rider(60.0, HEIGHT)
        s = set_tilt(be.init(rider, jnp.zeros(3)), jnp.array([0.03, 0.02]))
        cmd = command(p[1], 0.1, 0.0)
        s = jax.lax.fori_loop(0, GRAD_T, lambda k, s: be.step(s, cmd, jnp.array([10.0, 0.0]),
                                                               jnp.zeros(2), rider), s)
        o = be.observe(s)
        return jnp.concatenate([o.pos, o.vel_robot, o.tilt])

    def primal_and_jac(p):
        eye = jnp.eye(2, dtype=p.dtype)
        prim, tang = jax.vmap(lambda t: jax.jvp(f, (p,), (t,)))(eye)
        return prim[0], tang.T            # (6,), (6, 2)

    return jax.jit(primal_and_jac)


@pytest.mark.parametrize("name", BACKENDS_MJX_SLOW)
def test_forward_gradients_match_finite_differences(name):
    with jax.enable_x64(True):
        fn = _grad_fn(name)
        p0 = jnp.array([1.0, 0.3], jnp.float64)
        y0, jac = fn(p0)
        assert y0.dtype == jnp.float64
        h = 1e-4
        fd = np.stack([(np.asarray(fn(p0 + h * e)[0]) - np.asarray(fn(p0 - h * e)[0])) / (2 * h)
                       for e in np.eye(2)], axis=1)
    jac = np.asarray(jac)
    scale = np.abs(fd).max(axis=0, keepdims=True)
    assert np.all(np.abs(jac - fd) <= 1e-3 * scale + 1e-8), (jac, fd)
    assert np.abs(fd).max() > 1e-3


@pytest.mark.slow
def test_reverse_mode_reduced_matches_finite_differences():
    be_f = lambda s: dynamics.reduced_backend(lqr.scale_gains(lqr.GAINS, s))
    rider = rb.nominal_rider()

    def loss(p):
        be = be_f(p[0])
        st = reduced.set_tilt(be.init(rider, jnp.zeros(3)), jnp.array([0.02, 0.0]))
        cmd = command(p[1])
        st = jax.lax.fori_loop(0, 60, lambda k, st: be.step(st, cmd, jnp.zeros(2), jnp.zeros(2), rider), st)
        o = be.observe(st)
        return o.pos[0] + o.vel_robot[0] + o.tilt[0]

    with jax.enable_x64(True):
        p = jnp.array([1.0, 0.4], jnp.float64)
        g_rev = np.asarray(jax.jit(jax.grad(loss))(p))
        f = jax.jit(loss)
        h = 1e-5
        fd = np.array([(f(p + h * e) - f(p - h * e)) / (2 * h) for e in np.eye(2)])
    np.testing.assert_allclose(g_rev, fd, rtol=1e-4, atol=1e-7)


# ---------------------------------------------------------------- step-response command
def test_step_response_cli(tmp_path, capsys):
    from pure_jax.cli import main
    out = tmp_path / "sr.json"
    assert main(["step-response", "--backend", "reduced", "--speed", "0.5", "--seconds", "1", "--json", str(out)]) == 0
    data = json.loads(out.read_text())
    assert set(data) == {"t", "v", "tilt", "v_sideways", "cascade_gain_limit"}
    assert len(data["t"]) == len(data["v"]) == len(data["v_sideways"]) == 200
    assert data["t"][0] == pytest.approx(DT) and min(data["v"]) < 0 and min(data["v_sideways"]) < 0
    lim = data["cascade_gain_limit"]
    assert set(lim) == {"forward", "sideways"} and all(set(v) == {"0.96", "0.8"} for v in lim.values())
    assert all(0.0 < g < 10.0 for v in lim.values() for g in v.values())
    text = capsys.readouterr().out
    assert "dip" in text and "cascade stable sideways" in text
    assert main(["step-response", "--speed", "9", "--json", str(tmp_path / "x.json")]) == 2
    assert not (tmp_path / "x.json").exists()
