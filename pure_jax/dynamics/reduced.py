"""The reduced model: pure JAX, two planar ball + body + torso models coupled through yaw.

* Per plane (sagittal, frontal; in the robot frame) the 3-DOF Lagrangian model of
  :mod:`pure_jax.dynamics.plane` (ball rotation, body tilt, torso lean relative to the seat),
  with the same masses, inertias and heights as the MJCF (read by MuJoCo, robot.py) and the
  same rolling constraint (ball centre moves r * phi).
* Yaw: the body's yaw inertia (base + rider about the vertical through the ball centre)
  driven by the yaw motor torque (second-order; the ball is held against spinning by the
  floor's torsional friction, condim 4 in the MJCF, so the reaction goes to the floor). Robot-frame ball velocities rotate with yaw
  (v_dot_robot += yaw_rate * (v_y, -v_x)); world position integrates R(yaw) v_robot. The planes
  are coupled through the turning frame: the tilted body's and torso's COMs get the frame's
  Euler, Coriolis and centrifugal forces, and the yaw torque about the tilted body axis has
  pitch/roll components (measured: a 0.8 rad/s turn at 0.3 m/s tracks MJX within 0.01 m/s;
  without these terms the lateral velocity took the wrong sign).
* Forces: the LQR-PI motor torques (zero-order hold over the control period, as on the
  robot), the rider's torso torque between seat and torso (its reaction goes into the body:
  passive compliance), the trunk's visco-elasticity, an external horizontal force at the
  base's COM (world frame in, rotated into the robot frame).
* Integration: the explicit midpoint rule (RK2, ``INTEGRATOR``) over the control period
  dt = 1/200 s, ``SUBSTEPS`` = 1. Measured on a 0.5 m/s step at 0.3 rad/s yaw rate over
  3 s, 1024 riders: the ground speed differs from RK4 with 16 substeps by at most
  1.5e-4 m/s (RK4 with 1 substep: 6e-6 m/s), at 0.37x RK4's cost per step (0.59 vs 1.60 ms
  at batch 1024 on the 2-core CPU); the fastest closed-loop pole is ~ -35 rad/s,
  h * lambda ~ 0.18, well inside the stability region. ``make_step(integrator="rk4")``
  keeps classical RK4.
* Smooth everywhere except the fall latch: saturation is tanh-like (lqr.smooth_clip).
"""
from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp

from pure_jax.dynamics import lqr, plane
from pure_jax.dynamics import robot as _robot
from pure_jax.dynamics.api import Backend, Command, Observation, latch, rot2

DT = lqr.CONTROL_DT
SUBSTEPS = 1
INTEGRATOR = "midpoint"


class ReducedState(NamedTuple):
    pos: jnp.ndarray          # (2,) world, m (ball centre over the floor contact)
    yaw: jnp.ndarray          # () rad
    yaw_rate: jnp.ndarray     # () rad/s
    q: jnp.ndarray            # (2, 3) per plane (sagittal, frontal): (phi, theta, alpha)
    qd: jnp.ndarray           # (2, 3) their rates
    ctrl: lqr.ControllerState # the LQR-PI integrators
    seat_moment: jnp.ndarray  # (2,) Nm, the torso's moment on the seat after the last step
    fallen: jnp.ndarray       # () bool, latched
    diverged: jnp.ndarray     # () bool, latched


def _planes(rider):
    rp = _robot.rider_params(rider)
    pps = [_robot.plane_params(rp, axis) for axis in (1, 0)]     # sagittal (about y), frontal (about x)
    stacked = jax.tree_util.tree_map(lambda a, b: jnp.stack([a, b]), *pps)
    return rp, stacked


def init(rider: _robot.RiderBody, pose) -> ReducedState:
    pose = jnp.asarray(pose, float)
    z2 = jnp.zeros(2, float)
    return ReducedState(pose[:2], pose[2], jnp.zeros((), float), jnp.zeros((2, 3), float),
                        jnp.zeros((2, 3), float), lqr.init_controller(), z2,
                        jnp.bool_(False), jnp.bool_(False))


def _planes_trig(q):
    """:func:`plane.trig` of both planes' q (2, 3): (cos, sin), (2, 3) each.

    The six angles go through cos and sin as one array of 8 (two zeros of padding), so that a
    batch of riders is a whole number of 8-lane vectors: XLA:CPU's vector loop and its scalar
    remainder round cos and sin apart in the last bit, and a rider's figures would otherwise
    depend on where in the batch it sits (tests/test_scale.py)."""
    th, al = q[:, 1], q[:, 2]
    ang = jnp.concatenate([th, th + al, al, jnp.zeros(2, q.dtype)])
    planes = lambda v: jnp.stack([v[0:2], v[2:4], v[4:6]], axis=-1)
    return planes(jnp.cos(ang)), planes(jnp.sin(ang))


def _deriv(pps, iz, y, tau, tau_rider, force_robot):
    q, qd, yaw, yaw_rate, pos = y
    yaw_acc = tau[2] / iz
    # --- yaw coupling of the two planes (the robot frame turns at yaw_rate) -----------------
    # body and torso COMs sit rho = (rho_x, rho_y) off the ball's vertical; in the turning frame
    # each feels m * (yaw_acc * (rho_y, -rho_x) + 2 yaw_rate * (rho_dot_y, -rho_dot_x)
    # + yaw_rate^2 * rho): generalised forces through each COM's horizontal Jacobian.
    trig = _planes_trig(q)              # the planes' cos and sin, (2, 3) each: computed once for all below
    jac = jax.vmap(plane.horizontal_jacobian)(pps, q, trig)                                          # (2, 2, 3)
    rho = jax.vmap(plane.horizontal_points)(pps, q, trig) - (pps.r * q[:, 0])[:, None]               # (2, 2)
    rho_d = jnp.einsum("pkj,pj->pk", jac[:, :, 1:], qd[:, 1:])
    masses = jnp.stack([pps.m_body, pps.m_torso], axis=-1)                                           # (2, 2)
    fx = masses[0] * (yaw_acc * rho[1] + 2 * yaw_rate * rho_d[1] + yaw_rate ** 2 * rho[0])
    fy = masses[1] * (-yaw_acc * rho[0] - 2 * yaw_rate * rho_d[0] + yaw_rate ** 2 * rho[1])
    q_extra = jnp.einsum("pk,pkj->pj", jnp.stack([fx, fy]), jac)
    # the yaw motor turns the body about its own (tilted) z axis: tilt components of that torque
    sin_tilt = trig[1][:, 0]
    tau_planes = tau[:2] + tau[2] * jnp.stack([sin_tilt[1], -sin_tilt[0]])
    qdd = jax.vmap(plane.accelerations)(pps, q, qd, tau_planes, tau_rider, force_robot, q_extra, trig)
    r = pps.r[0]
    # robot-frame ball velocity turns with the robot (world momentum unchanged by yaw)
    qdd = qdd.at[0, 0].add(yaw_rate * qd[1, 0]).at[1, 0].add(-yaw_rate * qd[0, 0])
    vel_world = rot2(yaw) @ (r * qd[:, 0])
    return (qd, qdd, yaw_rate, yaw_acc, vel_world)


def _deriv_scalars(pps, iz, y, tau, tau_rider, force_robot):
    """:func:`_deriv` with every quantity a per-rider scalar, each plane's written out
    (``plane.accelerations_scalars``), and only the results stacked: under ``vmap`` each
    operation is one whole-vector loop over the batch. The exact closed loop's form
    (``make_step(form="scalars")``): it ran 0.88x the loop's time, but its forward-mode tangents
    slower, so the gradients keep :func:`_deriv` (docs/throughput_log.md)."""
    q, qd, yaw, yaw_rate, pos = y
    yaw_acc = tau[2] / iz
    cos, sin = _planes_trig(q)          # the planes' cos and sin, (2, 3) each, as _deriv takes them
    trig = [((cos[i, 0], cos[i, 1], cos[i, 2]), (sin[i, 0], sin[i, 1], sin[i, 2])) for i in (0, 1)]
    pp = [jax.tree_util.tree_map(lambda x, i=i: x[i], pps) for i in (0, 1)]
    qs = [(q[i, 0], q[i, 1], q[i, 2]) for i in (0, 1)]
    qds = [(qd[i, 0], qd[i, 1], qd[i, 2]) for i in (0, 1)]
    # the turning frame's forces on the COMs (as in _deriv), through plane.horizontal_points
    # (less the ball's r phi) and plane.horizontal_jacobian written out
    rho, rho_d, jac = [], [], []
    for i in (0, 1):
        (ct, cta, _), (st, sta, _) = trig[i]
        p = pp[i]
        j_body = (p.r, p.l_body * ct, 0.0)
        j_torso = (p.r, p.h_seat * ct + p.d_torso * cta, p.d_torso * cta)
        jac.append((j_body, j_torso))
        rho.append((p.l_body * st, p.h_seat * st + p.d_torso * sta))
        rho_d.append((j_body[1] * qds[i][1], j_torso[1] * qds[i][1] + j_torso[2] * qds[i][2]))
    masses = [(pp[i].m_body, pp[i].m_torso) for i in (0, 1)]
    fx = [masses[0][k] * (yaw_acc * rho[1][k] + 2 * yaw_rate * rho_d[1][k] + yaw_rate ** 2 * rho[0][k]) for k in (0, 1)]
    fy = [masses[1][k] * (-yaw_acc * rho[0][k] - 2 * yaw_rate * rho_d[0][k] + yaw_rate ** 2 * rho[1][k])
          for k in (0, 1)]
    forces = (fx, fy)
    q_extra = [tuple(forces[i][0] * jac[i][0][j] + forces[i][1] * jac[i][1][j] for j in range(3)) for i in (0, 1)]
    sin_tilt = (trig[0][1][0], trig[1][1][0])     # the yaw torque's tilt components, as in _deriv
    tau_planes = (tau[0] + tau[2] * sin_tilt[1], tau[1] - tau[2] * sin_tilt[0])
    acc = [plane.accelerations_scalars(pp[i], qs[i], qds[i], tau_planes[i], tau_rider[i], force_robot[i],
                                       q_extra[i], trig[i]) for i in (0, 1)]
    qdd = jnp.stack([jnp.stack([acc[0][0] + yaw_rate * qds[1][0], acc[0][1], acc[0][2]]),
                     jnp.stack([acc[1][0] - yaw_rate * qds[0][0], acc[1][1], acc[1][2]])])
    r = pps.r[0]
    vel_world = rot2(yaw) @ (r * qd[:, 0])
    return (qd, qdd, yaw_rate, yaw_acc, vel_world)


def _add(a, b, s):
    """a + s * b over matching pytrees (the states of the integrators below)."""
    return jax.tree_util.tree_map(lambda u, v: u + s * v, a, b)


def _rk4(f, y, h):
    k1 = f(y)
    k2 = f(_add(y, k1, h / 2))
    k3 = f(_add(y, k2, h / 2))
    k4 = f(_add(y, k3, h))
    return jax.tree_util.tree_map(lambda u, a, b, c, d: u + h / 6 * (a + 2 * b + 2 * c + d), y, k1, k2, k3, k4)


def _midpoint(f, y, h):
    """The explicit midpoint rule (RK2): two derivative evaluations instead of RK4's four."""
    return _add(y, f(_add(y, f(y), h / 2)), h)


INTEGRATORS = {"rk4": _rk4, "midpoint": _midpoint}


def measure(state: ReducedState, r):
    """What the controller reads: tilt, tilt rate, robot-frame velocity, yaw rate."""
    return state.q[:, 1], state.qd[:, 1], r * state.qd[:, 0], state.yaw_rate


#: The derivative's forms: the same equations, stacked per plane or as per-rider scalars.
FORMS = {"stacked": _deriv, "scalars": _deriv_scalars}


def make_step(gains: lqr.Gains = None, substeps: int = SUBSTEPS, integrator: str = INTEGRATOR, form: str = "stacked"):
    gains = lqr.GAINS if gains is None else gains
    integrate = INTEGRATORS[integrator]
    deriv = FORMS[form]

    def step(state: ReducedState, cmd: Command, torso_torque, ext_force, rider) -> ReducedState:
        rp, pps = _planes(rider)
        iz = _robot.yaw_inertia(rp)
        r = pps.r[0]
        tilt, tilt_rate, vel_robot, yaw_rate = measure(state, r)
        ctrl, tau = lqr.control(gains, state.ctrl, tilt, tilt_rate, vel_robot, yaw_rate, cmd.vel, cmd.yaw_rate)
        tau_rider = jnp.asarray(torso_torque, float)
        force_robot = rot2(state.yaw).T @ jnp.asarray(ext_force, float)
        f = lambda y: deriv(pps, iz, y, tau, tau_rider, force_robot)
        y = (state.q, state.qd, state.yaw, state.yaw_rate, state.pos)
        h = DT / substeps
        y = jax.lax.fori_loop(0, substeps, lambda i, yy: integrate(f, yy, h), y)
        q, qd, yaw, yawr, pos = y
        seat = pps.k_trunk * q[:, 2] + pps.c_trunk * qd[:, 2] - tau_rider
        new = state._replace(pos=pos, yaw=yaw, yaw_rate=yawr, q=q, qd=qd, ctrl=ctrl, seat_moment=seat)
        phys_old = state._replace(fallen=None, diverged=None)
        phys_new = new._replace(fallen=None, diverged=None)
        phys, fallen, diverged = latch(phys_old, phys_new, state.fallen, state.diverged, q[:, 1])
        return phys._replace(fallen=fallen, diverged=diverged)

    return step


def observe(state: ReducedState) -> Observation:
    r = _robot.ROBOT.ball_radius
    vel_robot = r * state.qd[:, 0]
    return Observation(pos=state.pos, yaw=state.yaw, vel=rot2(state.yaw) @ vel_robot, vel_robot=vel_robot,
                       yaw_rate=state.yaw_rate, tilt=state.q[:, 1], torso=state.q[:, 2],
                       torso_rate=state.qd[:, 2], seat_moment=state.seat_moment,
                       fallen=state.fallen, diverged=state.diverged)


def reduced_backend(gains: lqr.Gains = None, substeps: int = SUBSTEPS, form: str = "stacked") -> Backend:
    """The reduced backend; ``gains`` (possibly traced) replace the designed LQR-PI gains;
    ``form``: the derivative's (:data:`FORMS`; the exact closed loop runs ``"scalars"``)."""
    return Backend(name="reduced", dt=DT, init=init, step=make_step(gains, substeps, form=form), observe=observe)


def set_tilt(state: ReducedState, tilt) -> ReducedState:
    """The state with the body tilted by ``tilt`` (2,) rad (pitch forward, roll left), at rest."""
    return state._replace(q=state.q.at[:, 1].set(jnp.asarray(tilt, state.q.dtype)))
