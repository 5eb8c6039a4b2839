"""The MJX backend: MuJoCo MJX on ballbot.xml, the same LQR-PI controller in the loop.

* Model: ``mjx.put_model`` of ``MJCF_PATH`` (built lazily, once per dtype: float32 by default,
  float64 inside ``jax.enable_x64(True)``). Physics step 1 ms (the MJCF's timestep): one
  control period (1/200 s) is ``SUBSTEPS`` = 5 ``mjx.step`` calls, ``lax.fori_loop``-ed.
* Per rider (batch element) the step writes the rider's bodies into the model fields listed in
  :mod:`pure_jax.dynamics.robot` (body_mass, body_ipos, body_inertia, body_subtreemass of the
  rider bodies and their ancestors, jnt_stiffness, dof_damping of the torso hinges); under
  ``jax.vmap`` over riders these model fields are batched automatically.
* Controller inputs read from the MJX state (qpos/qvel, no sensors): base orientation = ball
  free-joint quaternion x tilt ball-joint quaternion; tilt = the base's z axis in the yaw frame
  (pitch forward, roll left); tilt rates from the world angular velocity; robot-frame
  velocity from the ball's free-joint velocity. Motor torques go to the three ``tilt``
  actuators (torques about the base's own axes), the rider's torque to ``rider_pitch/roll``,
  the external push to ``xfrc_applied`` of the base (world frame, at its COM, as in the
  reduced model).
* Derivatives: forward mode (jax.jvp / jacfwd) works through the Newton solver as is; for
  reverse mode build the backend with ``iterations=1`` (one solver iteration, the
  differentiable path, design.md).
"""
from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp

from pure_jax.dynamics import lqr
from pure_jax.dynamics import robot as _robot
from pure_jax.dynamics.api import Backend, Command, Observation, FALL_TILT, rot2, safe_norm
from pure_jax.quiet import import_mjx

DT = lqr.CONTROL_DT


def _mj_model():
    import mujoco  # noqa: PLC0415
    return mujoco.MjModel.from_xml_path(_robot.MJCF_PATH)


class _Ids(NamedTuple):
    ball: int
    base: int
    lower: int
    torso: int
    torso_dofs: tuple
    torso_jnts: tuple


def _ids(m) -> _Ids:
    import mujoco  # noqa: PLC0415
    b = lambda n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, n)
    j = lambda n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)
    jn = (j("torso_pitch"), j("torso_roll"))
    return _Ids(b("ball"), b("base"), b("rider_lower"), b("torso"), tuple(int(m.jnt_dofadr[i]) for i in jn), jn)


MJ_MODEL = _mj_model()
IDS = _ids(MJ_MODEL)
SUBSTEPS = int(round(DT / MJ_MODEL.opt.timestep))
assert abs(SUBSTEPS * MJ_MODEL.opt.timestep - DT) < 1e-9, "the control period must be whole physics steps"


def _rest_height() -> float:
    """Ball-centre height at rest (the soft contact sinks the ball ~0.1 mm): native MuJoCo."""
    import mujoco  # noqa: PLC0415
    d = mujoco.MjData(MJ_MODEL)
    for _ in range(300):
        mujoco.mj_step(MJ_MODEL, d)
    return float(d.qpos[2])


REST_Z = _rest_height()
_CACHE = {}


def mjx_model(iterations: int | None = None):
    """The MJX model (cached per dtype and solver iteration count)."""
    key = (bool(jax.config.jax_enable_x64), iterations)
    if key not in _CACHE:
        mjx = import_mjx()
        # concrete arrays even when first asked for inside a trace (jit, shard_map): the
        # cache outlives the trace, so it must not hold its tracers
        with jax.ensure_compile_time_eval():
            m = mjx.put_model(MJ_MODEL)
            if iterations is not None:
                m = m.replace(opt=m.opt.replace(iterations=int(iterations)))
            _CACHE[key] = (m, mjx.make_data(m))
    return _CACHE[key]


def model_for_rider(m, rider: _robot.RiderBody):
    """The model with the rider's bodies written in (see robot.py for the fields)."""
    rp = _robot.rider_params(rider)
    dt = m.body_mass.dtype
    i = IDS
    z3 = lambda z: jnp.stack([jnp.zeros((), dt), jnp.zeros((), dt), jnp.asarray(z, dt)])
    mass = m.body_mass.at[i.lower].set(rp.lower_mass.astype(dt)).at[i.torso].set(rp.torso_mass.astype(dt))
    ipos = m.body_ipos.at[i.lower].set(z3(rp.lower_com)).at[i.torso].set(z3(rp.torso_com))
    inertia = m.body_inertia.at[i.lower].set(rp.lower_inertia.astype(dt)).at[i.torso].set(rp.torso_inertia.astype(dt))
    # subtree masses (used by MuJoCo for COM bookkeeping): ball > base > (lower, torso)
    sub = m.body_subtreemass
    rider_m = (rp.lower_mass + rp.torso_mass).astype(dt)
    sub = (sub.at[i.lower].set(mass[i.lower]).at[i.torso].set(mass[i.torso])
           .at[i.base].set(mass[i.base] + rider_m).at[i.ball].set(mass[i.ball] + mass[i.base] + rider_m)
           .at[0].set(mass[i.ball] + mass[i.base] + rider_m))
    stiff = m.jnt_stiffness.at[jnp.array(i.torso_jnts)].set(rp.trunk_stiffness.astype(dt))
    damp = m.dof_damping.at[jnp.array(i.torso_dofs)].set(rp.trunk_damping.astype(dt))
    return m.replace(body_mass=mass, body_ipos=ipos, body_inertia=inertia, body_subtreemass=sub,
                     jnt_stiffness=stiff, dof_damping=damp), rp


class MjxState(NamedTuple):
    data: object              # mjx.Data
    ctrl: lqr.ControllerState # the LQR-PI integrators
    seat_moment: jnp.ndarray  # (2,) Nm
    fallen: jnp.ndarray       # () bool, latched
    diverged: jnp.ndarray     # () bool, latched


def quat2mat(q):
    w, x, y, z = q[0], q[1], q[2], q[3]
    return jnp.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                      [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                      [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


class Kinematics(NamedTuple):
    pos: jnp.ndarray
    yaw: jnp.ndarray
    vel: jnp.ndarray
    vel_robot: jnp.ndarray
    yaw_rate: jnp.ndarray
    tilt: jnp.ndarray
    tilt_rate: jnp.ndarray
    torso: jnp.ndarray
    torso_rate: jnp.ndarray


def kinematics(qpos, qvel) -> Kinematics:
    """Robot-level quantities from the generalised state (layout: ball free joint (7/6), tilt ball
    joint (4/3), torso_pitch, torso_roll)."""
    r_ball = quat2mat(qpos[3:7])
    r_base = r_ball @ quat2mat(qpos[7:11])
    yaw = jnp.arctan2(r_base[1, 0], r_base[0, 0])
    ry = rot2(yaw)
    zb = r_base[:, 2]
    zr = ry.T @ zb[:2]
    tilt = jnp.stack([jnp.arctan2(zr[0], zb[2]), jnp.arctan2(zr[1], zb[2])])
    omega = r_ball @ qvel[3:6] + r_base @ qvel[6:9]
    wr = ry.T @ omega[:2]
    tilt_rate = jnp.stack([wr[1], -wr[0]])
    vel = qvel[0:2]
    return Kinematics(qpos[0:2], yaw, vel, ry.T @ vel, omega[2], tilt, tilt_rate, qpos[11:13], qvel[9:11])


def init(rider: _robot.RiderBody, pose, iterations=None) -> MjxState:
    m, d0 = mjx_model(iterations)
    dt = d0.qpos.dtype
    pose = jnp.asarray(pose, dt)
    qpos = jnp.zeros(MJ_MODEL.nq, dt)
    qpos = qpos.at[0].set(pose[0]).at[1].set(pose[1]).at[2].set(REST_Z).at[3].set(1.0)
    qpos = qpos.at[7].set(jnp.cos(pose[2] / 2)).at[10].set(jnp.sin(pose[2] / 2))
    data = d0.replace(qpos=qpos, qvel=jnp.zeros(MJ_MODEL.nv, dt))
    z2 = jnp.zeros(2, dt)
    return MjxState(data, lqr.ControllerState(z2, jnp.zeros((), dt)), z2, jnp.bool_(False), jnp.bool_(False))


def make_step(gains: lqr.Gains = None, iterations: int | None = None):
    gains = lqr.GAINS if gains is None else gains
    mjx = import_mjx()

    def step(state: MjxState, cmd: Command, torso_torque, ext_force, rider) -> MjxState:
        m0, _ = mjx_model(iterations)
        m, rp = model_for_rider(m0, rider)
        d = state.data
        dt = d.qpos.dtype
        k = kinematics(d.qpos, d.qvel)
        g = jax.tree_util.tree_map(lambda a: jnp.asarray(a, dt), gains)
        ctrl, tau = lqr.control(g, state.ctrl, k.tilt, k.tilt_rate, k.vel_robot, k.yaw_rate,
                                jnp.asarray(cmd.vel, dt), jnp.asarray(cmd.yaw_rate, dt))
        tau_rider = jnp.asarray(torso_torque, dt)
        xfrc = jnp.zeros_like(d.xfrc_applied).at[IDS.base, 0:2].set(jnp.asarray(ext_force, dt))
        d = d.replace(ctrl=jnp.concatenate([tau, tau_rider]), xfrc_applied=xfrc)
        d = jax.lax.fori_loop(0, SUBSTEPS, lambda i, dd: mjx.step(m, dd), d)
        kn = kinematics(d.qpos, d.qvel)
        seat = (rp.trunk_stiffness * kn.torso + rp.trunk_damping * kn.torso_rate).astype(dt) - tau_rider
        # fall / divergence latches; a non-finite state is never kept, a fallen one is frozen
        finite = (jnp.all(jnp.isfinite(d.qpos)) & jnp.all(jnp.isfinite(d.qvel))
                  & jnp.all(jnp.isfinite(ctrl.integ)) & jnp.isfinite(ctrl.yaw_integ))
        diverged = state.diverged | ~finite
        fell = safe_norm(jnp.where(finite, kn.tilt, 0.0)) > FALL_TILT
        fallen = state.fallen | ~finite | fell
        keep_old = state.fallen | ~finite
        old = (state.data, state.ctrl, state.seat_moment)
        new = (d, ctrl, seat)
        d, ctrl, seat = jax.tree_util.tree_map(lambda a, b: jnp.where(keep_old, a, b), old, new)
        return MjxState(d, ctrl, seat, fallen, diverged)

    return step


def observe(state: MjxState) -> Observation:
    k = kinematics(state.data.qpos, state.data.qvel)
    return Observation(pos=k.pos, yaw=k.yaw, vel=k.vel, vel_robot=k.vel_robot, yaw_rate=k.yaw_rate, tilt=k.tilt,
                       torso=k.torso, torso_rate=k.torso_rate, seat_moment=state.seat_moment,
                       fallen=state.fallen, diverged=state.diverged)


def mjx_backend(gains: lqr.Gains = None, iterations: int | None = None) -> Backend:
    """The MJX backend; ``gains`` (possibly traced) replace the designed gains; ``iterations=1``
    for reverse-mode gradients."""
    return Backend(name="mjx", dt=DT, init=lambda rider, pose: init(rider, pose, iterations),
                   step=make_step(gains, iterations), observe=observe)


def _qmul(a, b):
    w1, x1, y1, z1 = a[0], a[1], a[2], a[3]
    w2, x2, y2, z2 = b[0], b[1], b[2], b[3]
    return jnp.stack([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                      w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def set_tilt(state: MjxState, tilt) -> MjxState:
    """The state with the base tilted by ``tilt`` (2,) rad (pitch forward about the robot's y,
    then roll left about its -x), keeping its yaw."""
    d = state.data
    dt = d.qpos.dtype
    tilt = jnp.asarray(tilt, dt)
    yaw = kinematics(d.qpos, d.qvel).yaw
    one, zero = jnp.ones((), dt), jnp.zeros((), dt)
    qz = jnp.stack([jnp.cos(yaw / 2), zero, zero, jnp.sin(yaw / 2)])
    qy = jnp.stack([jnp.cos(tilt[0] / 2), zero, jnp.sin(tilt[0] / 2), zero])
    qx = jnp.stack([jnp.cos(tilt[1] / 2), -jnp.sin(tilt[1] / 2), zero, zero])
    q = _qmul(_qmul(qz, qy), qx)
    qpos = d.qpos.at[3:7].set(jnp.stack([one, zero, zero, zero])).at[7:11].set(q)
    return state._replace(data=d.replace(qpos=qpos))
