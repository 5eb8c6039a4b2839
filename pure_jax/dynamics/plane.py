"""Planar ball + body + torso: equations of motion by Lagrangian mechanics (jax autodiff).

Generalised coordinates of one plane (sagittal or frontal, in the robot frame):

  q = (phi, theta, alpha)
    phi    ball rotation angle (world); rolling without slip: ball centre x = r * phi
    theta  body tilt from vertical (positive = top toward +x of the plane)
    alpha  torso lean relative to the body (same sign)

Points (horizontal, vertical) relative to the ball centre's start:
  ball centre  (r phi, 0)
  body COM     (r phi + l sin(theta), l cos(theta))              base + rider lower body
  torso COM    (r phi + h sin(theta) + d sin(theta + alpha),
                h cos(theta) + d cos(theta + alpha))              h: seat hinge, d: torso COM

T = sum 1/2 m |p_dot|^2 + 1/2 I_ball phi_dot^2 + 1/2 I_body theta_dot^2
    + 1/2 I_torso (theta_dot + alpha_dot)^2,    V = g * sum m * height.

Generalised forces (virtual work):
  motor torque tau between body and ball (+tau on the body, -tau on the ball):  (-tau, +tau, 0)
  rider torque tau_r between seat and torso (relative coordinate):               (0, 0, tau_r)
  trunk visco-elasticity:                                                        (0, 0, -k alpha - c alpha_dot)
  horizontal force F at the base's COM (height l_base): x_F = r phi + l_base sin(theta)
                                                        -> (F r, F l_base cos(theta), 0)

M(q) q_ddot = Q + dL/dq - (d^2 L / dq_dot dq) q_dot, with M = d^2 L / dq_dot^2: by jax autodiff
of L in :func:`accelerations_autodiff` (the derivation), and the same equations written out in
:func:`accelerations` (the fast path the reduced model runs: 2x the throughput; a test holds the
two equal). The 3x3 system (symmetric positive definite) is solved by the adjugate
(:func:`_solve_sym3`, with its own forward derivative).
"""
from __future__ import annotations

import jax
import jax.numpy as jnp

from pure_jax.dynamics.robot import PlaneParams


def _points(p: PlaneParams, q, trig_q=None):
    """The ball's x, the body's and the torso's COM (x, z) (``trig_q``: :func:`trig` of q)."""
    (ct, cta, _), (st, sta, _) = trig(q) if trig_q is None else trig_q
    x0 = p.r * q[0]
    body = jnp.stack([x0 + p.l_body * st, p.l_body * ct])
    torso = jnp.stack([x0 + p.h_seat * st + p.d_torso * sta, p.h_seat * ct + p.d_torso * cta])
    return x0, body, torso


def trig(q):
    """(cos, sin) of the plane's angles (theta, theta + alpha, alpha), (3,) each: what the
    closed-form functions below read. The reduced model computes them once per derivative
    evaluation and passes them (``trig_q=``, :func:`pure_jax.dynamics.reduced._planes_trig`):
    XLA:CPU otherwise recomputed the sines in every element of the arrays those functions stack
    (docs/throughput_log.md)."""
    th, al = q[1], q[2]
    return jnp.stack([jnp.cos(th), jnp.cos(th + al), jnp.cos(al)]), jnp.stack([jnp.sin(th), jnp.sin(th + al), jnp.sin(al)])


def lagrangian(p: PlaneParams, q, qd):
    x0, body, torso = _points(p, q)
    # velocities by forward-mode differentiation of the positions along qd
    _, (x0d, bodyd, torsod) = jax.jvp(lambda qq: _points(p, qq), (q,), (qd,))
    t = (0.5 * p.m_ball * x0d ** 2 + 0.5 * p.i_ball * qd[0] ** 2
         + 0.5 * p.m_body * (bodyd @ bodyd) + 0.5 * p.i_body * qd[1] ** 2
         + 0.5 * p.m_torso * (torsod @ torsod) + 0.5 * p.i_torso * (qd[1] + qd[2]) ** 2)
    v = p.g * (p.m_body * body[1] + p.m_torso * torso[1])
    return t - v


def generalized_forces(p: PlaneParams, q, qd, tau, tau_rider, force, trig_q=None):
    al = q[2]
    cos_th = jnp.cos(q[1]) if trig_q is None else trig_q[0][0]
    return jnp.stack([-tau + force * p.r,
                      tau + force * p.l_base * cos_th,
                      tau_rider - p.k_trunk * al - p.c_trunk * qd[2]])


def mass_matrix(p: PlaneParams, q):
    return jax.hessian(lagrangian, argnums=2)(p, q, jnp.zeros_like(q))


def _adjugate_sym3(m00, m01, m02, m11, m12, m22):
    """The adjugate (symmetric) and determinant of [[m00, m01, m02], [m01, m11, m12], [m02, m12, m22]]."""
    (c00, c01, c02, c11, c12, c22), det = _cofactors_sym3(m00, m01, m02, m11, m12, m22)
    return jnp.array([[c00, c01, c02], [c01, c11, c12], [c02, c12, c22]]), det


@jax.custom_jvp
def _solve_sym3(m00, m01, m02, m11, m12, m22, b):
    """Solves M x = b for the symmetric 3x3 M of these entries (SPD here, det > 0) by the adjugate."""
    adj, det = _adjugate_sym3(m00, m01, m02, m11, m12, m22)
    return adj @ b / det


@_solve_sym3.defjvp
def _solve_sym3_jvp(primals, tangents):
    """dx = M^-1 (db - dM x), with the primal's adjugate: two small products instead of the
    derivatives of six cofactors and the determinant, and no (3, 3) array of tangents (the
    forward gradient laid that out by copies). Linear in the tangents: reverse mode transposes it."""
    *m, b = primals
    d00, d01, d02, d11, d12, d22, db = tangents
    adj, det = _adjugate_sym3(*m)
    x = adj @ b / det
    dm_x = jnp.stack([d00 * x[0] + d01 * x[1] + d02 * x[2],
                      d01 * x[0] + d11 * x[1] + d12 * x[2],
                      d02 * x[0] + d12 * x[1] + d22 * x[2]])
    return x, adj @ (db - dm_x) / det


def _sym3_apply(c, b0, b1, b2):
    """The symmetric 3x3 of distinct entries c = (c00, c01, c02, c11, c12, c22) times (b0, b1, b2)."""
    c00, c01, c02, c11, c12, c22 = c
    return (c00 * b0 + c01 * b1 + c02 * b2, c01 * b0 + c11 * b1 + c12 * b2, c02 * b0 + c12 * b1 + c22 * b2)


def _cofactors_sym3(m00, m01, m02, m11, m12, m22):
    """The adjugate's six distinct entries (c00, c01, c02, c11, c12, c22) and the determinant of
    the symmetric 3x3 of these entries (:func:`_adjugate_sym3` lays them out as the matrix)."""
    c00, c01, c02 = m11 * m22 - m12 * m12, m12 * m02 - m01 * m22, m01 * m12 - m11 * m02
    c11, c12, c22 = m00 * m22 - m02 * m02, m01 * m02 - m00 * m12, m00 * m11 - m01 * m01
    return (c00, c01, c02, c11, c12, c22), m00 * c00 + m01 * c01 + m02 * c02


@jax.custom_jvp
def _solve_sym3_scalars(m00, m01, m02, m11, m12, m22, b0, b1, b2):
    """:func:`_solve_sym3` with every entry of M, b and x a scalar: (x0, x1, x2)."""
    adj, det = _cofactors_sym3(m00, m01, m02, m11, m12, m22)
    return tuple(v / det for v in _sym3_apply(adj, b0, b1, b2))


@_solve_sym3_scalars.defjvp
def _solve_sym3_scalars_jvp(primals, tangents):
    """dx = M^-1 (db - dM x), as :func:`_solve_sym3_jvp`."""
    m, b = primals[:6], primals[6:]
    d00, d01, d02, d11, d12, d22, db0, db1, db2 = tangents
    adj, det = _cofactors_sym3(*m)
    x = tuple(v / det for v in _sym3_apply(adj, *b))
    dm_x = _sym3_apply((d00, d01, d02, d11, d12, d22), *x)
    return x, tuple(v / det for v in _sym3_apply(adj, db0 - dm_x[0], db1 - dm_x[1], db2 - dm_x[2]))


def horizontal_points(p: PlaneParams, q, trig_q=None):
    """Horizontal positions of the body COM and the torso COM (2,) (``trig_q``: :func:`trig` of q)."""
    _, body, torso = _points(p, q, trig_q)
    return jnp.stack([body[0], torso[0]])


def accelerations_autodiff(p: PlaneParams, q, qd, tau, tau_rider, force, q_extra=0.0):
    """q_ddot of one plane from the Lagrangian by autodiff (the derivation; the reference that
    :func:`accelerations` is tested against)."""
    dl_dq = jax.grad(lagrangian, argnums=1)(p, q, qd)
    # (d/dq of dL/dqd) @ qd, and M = d/dqd of dL/dqd
    dl_dqd = lambda qq, vv: jax.grad(lagrangian, argnums=2)(p, qq, vv)
    mixed = jax.jvp(lambda qq: dl_dqd(qq, qd), (q,), (qd,))[1]
    m = jax.jacfwd(lambda vv: dl_dqd(q, vv))(qd)
    rhs = generalized_forces(p, q, qd, tau, tau_rider, force) + q_extra + dl_dq - mixed
    return _solve_sym3(m[0, 0], m[0, 1], m[0, 2], m[1, 1], m[1, 2], m[2, 2], rhs)


def horizontal_jacobian(p: PlaneParams, q, trig_q=None):
    """d(horizontal_points)/dq (2, 3), closed form (``trig_q``: :func:`trig` of q)."""
    (ct, cta, _), _ = trig(q) if trig_q is None else trig_q
    z = jnp.zeros_like(ct)
    return jnp.stack([jnp.stack([p.r + z, p.l_body * ct, z]),
                      jnp.stack([p.r + z, p.h_seat * ct + p.d_torso * cta, p.d_torso * cta])])


def _mass_terms(p: PlaneParams, trig_q):
    """The mass matrix's six distinct entries, their partial derivatives (d m01 / d theta,
    d m01 / d alpha, d m02 / d theta = d m02 / d alpha, d m11 / d alpha, d m12 / d alpha; the
    others are constant), and (A, c) = (m_body l + m_torso h, m_torso d), from the plane's trig."""
    r, mt, d, h = p.r, p.m_torso, p.d_torso, p.h_seat
    big_a = p.m_body * p.l_body + mt * h
    c = mt * d
    (ct, cta, ca), (st, sta, sa) = trig_q
    m00 = (p.m_ball + p.m_body + mt) * r ** 2 + p.i_ball
    m01 = r * (big_a * ct + c * cta)
    m02 = r * c * cta
    m22 = mt * d ** 2 + p.i_torso
    m12 = m22 + mt * h * d * ca
    m11 = p.m_body * p.l_body ** 2 + p.i_body + mt * (h ** 2 + d ** 2 + 2 * h * d * ca) + p.i_torso
    d01_t, d01_a = -r * (big_a * st + c * sta), -r * c * sta
    d02 = -r * c * sta                      # same for theta and alpha
    d11_a, d12_a = -2 * mt * h * d * sa, -mt * h * d * sa
    return (m00, m01, m02, m11, m12, m22), (d01_t, d01_a, d02, d11_a, d12_a), (big_a, c)


def accelerations(p: PlaneParams, q, qd, tau, tau_rider, force, q_extra=0.0, trig_q=None):
    """q_ddot of one plane, the same equations in closed form (fast path of the reduced model).

    M = [[m00, m01, m02], [m01, m11, m12], [m02, m12, m22]] with A = m_body l + m_torso h,
    c = m_torso d:  m00 = (m_ball + m_body + m_torso) r^2 + I_ball,
    m01 = r (A cos(th) + c cos(th + al)), m02 = r c cos(th + al),
    m11 = m_body l^2 + I_body + m_torso (h^2 + d^2 + 2 h d cos(al)) + I_torso,
    m12 = m_torso (d^2 + h d cos(al)) + I_torso, m22 = m_torso d^2 + I_torso;
    Coriolis/centripetal terms M_dot qd - 1/2 d(qd' M qd)/dq; gravity dV/dq.
    ``q_extra`` (3,) adds generalised forces (e.g. the yawing frame's); ``trig_q``: :func:`trig` of q.
    """
    dth, dal = qd[1], qd[2]
    trig_q = trig(q) if trig_q is None else trig_q
    (ct, cta, ca), (st, sta, sa) = trig_q
    (m00, m01, m02, m11, m12, m22), (d01_t, d01_a, d02, d11_a, d12_a), (big_a, c) = _mass_terms(p, trig_q)
    # M_dot qd
    m01d = d01_t * dth + d01_a * dal
    m02d = d02 * (dth + dal)
    m11d, m12d = d11_a * dal, d12_a * dal
    mdot_qd = jnp.stack([m01d * qd[1] + m02d * qd[2],
                         m01d * qd[0] + m11d * qd[1] + m12d * qd[2],
                         m02d * qd[0] + m12d * qd[1]])
    # 1/2 qd' dM/dq_i qd
    half_t = d01_t * qd[0] * qd[1] + d02 * qd[0] * qd[2]
    half_a = d01_a * qd[0] * qd[1] + d02 * qd[0] * qd[2] + 0.5 * d11_a * qd[1] ** 2 + d12_a * qd[1] * qd[2]
    coriolis = mdot_qd - jnp.stack([jnp.zeros_like(half_t), half_t, half_a])
    dv = p.g * jnp.stack([jnp.zeros_like(st), -(big_a * st + c * sta), -c * sta])
    rhs = generalized_forces(p, q, qd, tau, tau_rider, force, trig_q) + q_extra - coriolis - dv
    return _solve_sym3(m00, m01, m02, m11, m12, m22, rhs)


def accelerations_scalars(p: PlaneParams, q, qd, tau, tau_rider, force, q_extra, trig_q):
    """:func:`accelerations` with every quantity a scalar: the exact closed loop's form of the
    reduced model (:func:`pure_jax.dynamics.reduced._deriv_scalars`). ``q``, ``qd``, ``q_extra``:
    3-tuples; ``trig_q``: ((cos th, cos(th + al), cos al), (sin th, sin(th + al), sin al)).
    Returns (phi_dd, theta_dd, alpha_dd), by the same equations as :func:`accelerations`.

    Under ``vmap`` every operation is then one elementwise op over the batch, which XLA:CPU
    runs as whole-vector loops, where the stacked form's kernels index their small minor axes
    element by element: the exact loop ran 0.88x the time with it
    (docs/throughput_log.md). Forward-mode tangents ran slower in it (5 tangents make every
    scalar a (5,) vector), so :func:`accelerations` stays the gradients' form.
    """
    dph, dth, dal = qd
    r = p.r
    (ct, cta, ca), (st, sta, sa) = trig_q
    (m00, m01, m02, m11, m12, m22), (d01_t, d01_a, d02, d11_a, d12_a), (big_a, c) = _mass_terms(p, trig_q)
    m01d = d01_t * dth + d01_a * dal
    m02d = d02 * (dth + dal)
    m11d, m12d = d11_a * dal, d12_a * dal
    mdot_qd = (m01d * dth + m02d * dal, m01d * dph + m11d * dth + m12d * dal, m02d * dph + m12d * dth)
    half_t = d01_t * dph * dth + d02 * dph * dal
    half_a = d01_a * dph * dth + d02 * dph * dal + 0.5 * d11_a * dth ** 2 + d12_a * dth * dal
    dv_t, dv_a = p.g * -(big_a * st + c * sta), p.g * -c * sta
    b0 = -tau + force * r + q_extra[0] - mdot_qd[0]
    b1 = tau + force * p.l_base * ct + q_extra[1] - (mdot_qd[1] - half_t) - dv_t
    b2 = tau_rider - p.k_trunk * q[2] - p.c_trunk * dal + q_extra[2] - (mdot_qd[2] - half_a) - dv_a
    return _solve_sym3_scalars(m00, m01, m02, m11, m12, m22, b0, b1, b2)


def linearize_locked(p: PlaneParams):
    """Linearisation about upright rest with the torso locked to the seat (alpha = 0).

    Returns (M, G, B): M (2x2) mass matrix and G (2x2) gravity stiffness of (phi, theta), so that
    M q_ddot = -G q + B tau.  With alpha held at 0 by the locking constraint the first two rows
    of the 3-DOF equations are exactly the rigid-rider model.
    """
    z = jnp.zeros(3)
    m = mass_matrix(p, z)[:2, :2]
    v = lambda q: -lagrangian(p, q, jnp.zeros(3))
    g = jax.hessian(v)(z)[:2, :2]
    b = jnp.array([-1.0, 1.0])
    return m, g, b
