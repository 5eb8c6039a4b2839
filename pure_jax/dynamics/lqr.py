"""The low-level controller: LQR-PI balance and velocity tracking per plane, PI yaw rate.

Design (done once at import from the model, never hand-typed):

* Plant, per plane (sagittal: pitch about y with the base's I_yy; frontal: roll about x with
  I_xx): the planar ball + body + torso model of :mod:`pure_jax.dynamics.plane`, with the
  nominal rider (55 kg, 1.65 m) and the torso locked to the seat (the controller neither
  measures nor models the rider's lean), linearised about upright rest. Masses, inertias and
  heights come from the MJCF through :mod:`pure_jax.dynamics.robot`.
* State x = (theta, theta_dot, v, z): body tilt, tilt rate, ball velocity v = r phi_dot in the
  robot frame, and z = integral of (v - v_cmd): the PI action on ball velocity. Input: the
  motor torque tau between body and ball about this plane's axis.
* Discrete LQR at the control period (1/200 s, zero-order hold; z advances by dt (v - v_cmd)
  per tick), discrete algebraic Riccati equation solved with scipy. Bryson-style weights
  Q = diag(1/x_max^2), R = 1/tau_max^2:
    theta_max = 0.1 rad       tilt is the price of accelerating; a tighter bound makes the
                              robot sluggish, a looser one lets it lean far on a step
    theta_dot_max = 1 rad/s
    v_max = 0.3 m/s           velocity error: tracking bandwidth ~ 1.5-2 rad/s, as a seated
                              rider tolerates (a 0.5 m/s step settles in about 2 s)
    z_max = 10 m              the integral is weak on purpose: a sustained strong torso lean
                              (an offset of the total COM) is not cancelled quickly, so the
                              robot drifts the way the rider leans (passive compliance, as
                              on the real PURE); a commanded velocity opposite the drift
                              counters it (the proportional velocity term acts at once)
    tau_max = 30 Nm
  The same gains serve every rider (the real robot has one set).
  Control law: tau = -K (theta, theta_dot, v - v_cmd, z).
* Torque limits: 50 Nm per tilt axis on the ball. Body + seated rider weigh ~ 89 kg with
  their COM ~ 0.55 m above the ball centre; holding them 5 deg off the ball axis takes
  ~ 89 * 9.81 * 0.55 * sin(5 deg) ~ 40 Nm; three omniwheel drives of ~ 150-200 W each with
  ~ 20:1 gearing deliver about that on a 0.114 m ball. Yaw: 20 Nm. Saturation is the smooth
  clip L * tanh(u / L) (no hard switch, so gradients exist everywhere).
* Yaw: a PI on yaw rate, tau_z = -(kp (w - w_cmd) + ki z_yaw), z_yaw = integral of (w - w_cmd):
  a second-order loop on the body's yaw inertia I_z (base + nominal rider about the vertical
  through the ball centre): kp = 2 zeta w_n I_z, ki = w_n^2 I_z with w_n = 8 rad/s, zeta = 1.
* Passive compliance (measured, nominal rider, zero command): a sustained 50 Nm forward torso
  torque makes the robot drift forward at ~0.5 m/s, 100 Nm at ~1 m/s (4.6 m in 5 s); the weak
  integral brings it back only over tens of seconds. Commanding -0.3 m/s against a 100 Nm lean
  slows the drift to ~0.7 m/s (the P term gives ~1.1 m/s of drift per 0.165 rad of back-tilt
  the lean forces on the body); a strong lean overpowers a moderate slow-down command.
"""
from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp
import numpy as np

from pure_jax import reductions
from pure_jax.dynamics import robot as _robot

CONTROL_DT = 1.0 / 200.0
TILT_TORQUE_LIMIT = 50.0   # Nm per axis (pitch, roll) on the ball
YAW_TORQUE_LIMIT = 20.0    # Nm
WEIGHTS = dict(theta_max=0.1, theta_dot_max=1.0, v_max=0.3, z_max=10.0, tau_max=30.0)
YAW_WN, YAW_ZETA = 8.0, 1.0


class Gains(NamedTuple):
    k: jnp.ndarray             # (2, 4) per plane (sagittal, frontal) on (theta, theta_dot, v - v_cmd, z)
    yaw_kp: jnp.ndarray        # () Nm per rad/s
    yaw_ki: jnp.ndarray        # () Nm per rad
    torque_limit: jnp.ndarray  # (2,) Nm
    yaw_limit: jnp.ndarray     # () Nm


class ControllerState(NamedTuple):
    integ: jnp.ndarray      # (2,) integral of (v - v_cmd), robot frame, m
    yaw_integ: jnp.ndarray  # () integral of (yaw_rate - yaw_rate_cmd), rad


def init_controller() -> ControllerState:
    return ControllerState(jnp.zeros(2, float), jnp.zeros((), float))


def plane_linear_model(pp):
    """Continuous (A, B) of the locked-torso plane for x = (theta, theta_dot, v)."""
    import jax  # noqa: PLC0415
    from pure_jax.dynamics import plane  # noqa: PLC0415
    with jax.enable_x64(True):
        pp64 = type(pp)(*[jnp.asarray(np.asarray(v), jnp.float64) for v in pp])
        m, g, b = (np.asarray(x, np.float64) for x in plane.linearize_locked(pp64))
    r = float(np.asarray(pp.r))
    mi = np.linalg.inv(m)
    acc_q, acc_u = -mi @ g, mi @ b
    a = np.zeros((3, 3))
    bb = np.zeros((3, 1))
    a[0, 1] = 1.0
    a[1, 0] = acc_q[1, 1]
    a[2, 0] = r * acc_q[0, 1]
    bb[1, 0] = acc_u[1]
    bb[2, 0] = r * acc_u[0]
    return a, bb


def discrete_augmented(a, b, dt=CONTROL_DT):
    """ZOH discretisation of (a, b) and the velocity-error integrator appended."""
    import scipy.linalg as sl  # noqa: PLC0415
    n = a.shape[0]
    mx = sl.expm(np.block([[a, b], [np.zeros((1, n + 1))]]) * dt)
    ad, bd = mx[:n, :n], mx[:n, n:]
    aa = np.zeros((n + 1, n + 1))
    aa[:n, :n] = ad
    aa[n, 2] = dt
    aa[n, n] = 1.0
    ba = np.vstack([bd, [[0.0]]])
    return aa, ba


def dlqr(aa, ba, weights=WEIGHTS):
    import scipy.linalg as sl  # noqa: PLC0415
    w = weights
    q = np.diag([1 / w["theta_max"] ** 2, 1 / w["theta_dot_max"] ** 2, 1 / w["v_max"] ** 2, 1 / w["z_max"] ** 2])
    r = np.array([[1 / w["tau_max"] ** 2]])
    p = sl.solve_discrete_are(aa, ba, q, r)
    return np.linalg.solve(r + ba.T @ p @ ba, ba.T @ p @ aa)[0]


def design(rider: _robot.RiderBody | None = None, weights=WEIGHTS) -> Gains:
    """LQR-PI gains for one rider (default: the nominal rider)."""
    rider = _robot.nominal_rider() if rider is None else rider
    rp = _robot.rider_params(rider)
    ks = []
    for axis in (1, 0):   # sagittal plane turns about y, frontal about x
        a, b = plane_linear_model(_robot.plane_params(rp, axis))
        ks.append(dlqr(*discrete_augmented(a, b), weights))
    iz = float(_robot.yaw_inertia(rp))
    return Gains(k=jnp.asarray(np.stack(ks), jnp.float32),
                 yaw_kp=jnp.float32(2 * YAW_ZETA * YAW_WN * iz), yaw_ki=jnp.float32(YAW_WN ** 2 * iz),
                 torque_limit=jnp.full((2,), TILT_TORQUE_LIMIT, jnp.float32),
                 yaw_limit=jnp.float32(YAW_TORQUE_LIMIT))


GAINS = design()


def scale_gains(gains: Gains, scale) -> Gains:
    """All balance/velocity gains times ``scale`` (a differentiable handle for tests/tuning)."""
    return gains._replace(k=gains.k * scale)


def smooth_clip(u, limit):
    return limit * jnp.tanh(u / limit)


def control(gains: Gains, cs: ControllerState, tilt, tilt_rate, vel_robot, yaw_rate, cmd_vel, cmd_yaw_rate,
            dt=CONTROL_DT):
    """One tick of the LQR-PI. Returns (new state, torques (3,): pitch, roll (left), yaw) Nm.

    All arguments unbatched; tilt, tilt_rate, vel_robot, cmd_vel (2,) as (sagittal, frontal).
    """
    e = vel_robot - cmd_vel
    x = jnp.stack([tilt, tilt_rate, e, cs.integ], axis=-1)          # (2, 4)
    u = -reductions.sum(gains.k * x, axis=-1)
    tau = smooth_clip(u, gains.torque_limit)
    ey = yaw_rate - cmd_yaw_rate
    uz = -(gains.yaw_kp * ey + gains.yaw_ki * cs.yaw_integ)
    tz = smooth_clip(uz, gains.yaw_limit)
    new = ControllerState(cs.integ + dt * e, cs.yaw_integ + dt * ey)
    return new, jnp.concatenate([tau, tz[None]])
