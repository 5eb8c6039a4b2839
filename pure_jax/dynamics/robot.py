"""The robot's physical constants, read from the MJCF, and the seated rider's body.

One source of truth: masses, inertias, COM heights, the ball radius and the physics
timestep come from ``ballbot.xml`` through MuJoCo (which compiles the model), so the
reduced model and the LQR design cannot drift from the MJX physics.

The rider is two bodies (``rider_lower`` welded to the seat, ``torso`` on pitch/roll
hinges at the seat). Their masses, COM heights and inertias follow from
:class:`RiderBody` (mass, height) by :func:`rider_params`; the MJX backend writes them
into these model fields per batch element (all other fields stay as compiled):

  ``body_mass[rider_lower]``, ``body_mass[torso]``        kg
  ``body_ipos[rider_lower]``, ``body_ipos[torso]``        COM in the body frame, (0, 0, z) m
  ``body_inertia[rider_lower]``, ``body_inertia[torso]``  principal inertia about the COM
                                                           (body_iquat is identity), kg m^2
  ``jnt_stiffness[torso_pitch, torso_roll]``              trunk stiffness, Nm/rad
  ``dof_damping[torso_pitch, torso_roll]``                trunk damping, Nm s/rad

Anthropometric fractions (Winter, "Biomechanics and Motor Control of Human Movement",
4th ed., 2009, table 4.1; Dempster's segment data):
  * torso = head + arms + trunk ("HAT") = 0.678 of body mass in Winter's table. A seated
    rider rests the forearms and hands on the thighs/handles, so we move them (about
    2 x 0.022) and a little of the pelvis into the lower body: TORSO_FRACTION = 0.58; the
    rest (pelvis, thighs, shanks, feet on the footrest, forearms) is rigid with the seat.
  * HAT COM: 0.626 of the trochanter-to-shoulder length (0.288 H) above the hip, i.e.
    0.18 H, plus the hip centre about 0.05 H above the seat surface: 0.23 H; sitting
    upright with the arms forward raises it a little: TORSO_COM = 0.25 H above the seat
    (0.41 m for 1.65 m).
  * torso radius of gyration about its COM, pitch/roll: about half the HAT segment
    length (0.496 x 0.288 H ~ 0.14 H; we use 0.13 H); about the vertical 0.065 H (trunk
    depth/width ~ 0.15-0.2 m).
  * lower body COM at seat level (thighs above, shanks below the seat plane), over the
    ball axis (the seat is placed so that a seated rider balances upright); radius of
    gyration 0.11 H (pitch/roll), 0.09 H (yaw).
  * trunk visco-elasticity: the torso on its hinges is an inverted pendulum
    (m_t g d Nm/rad of toppling stiffness). A relaxed seated trunk does not fall over:
    passive tissue plus postural tone give a stiffness of TRUNK_STIFFNESS_RATIO = 2 times
    m_t g d, so that the rider's own torque ``tau`` holds a static lean of
    ``tau / (m_t g d)`` rad (110 Nm, the strongest moment of the study's riders, gives
    ~0.85 rad ~ 49 deg for the nominal rider, inside the sagittal range of motion), and
    a damping ratio of 0.7 on the torso's own sway mode.
"""
from __future__ import annotations

import os
from typing import NamedTuple

import jax.numpy as jnp
import numpy as np

MJCF_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ballbot.xml")

TORSO_FRACTION = 0.58
TORSO_COM = 0.25          # x height, above the seat
TORSO_GYR = 0.13          # x height, pitch/roll radius of gyration about the torso COM
TORSO_GYR_Z = 0.065
LOWER_COM = 0.0           # x height, above the seat
LOWER_GYR = 0.11
LOWER_GYR_Z = 0.09
TRUNK_STIFFNESS_RATIO = 2.0
TRUNK_DAMPING_RATIO = 0.7
MIN_RIDER_MASS = 1.0      # kg: "no rider" is a 1 kg dummy (a massless hinged body is singular)
MIN_RIDER_HEIGHT = 0.5


class RiderBody(NamedTuple):
    """One rider, as the physics sees them (batchable)."""
    mass: jnp.ndarray        # () kg, whole rider
    height: jnp.ndarray      # () m
    max_moment: jnp.ndarray  # (2,) Nm, (sagittal, frontal) strongest torso moment


NOMINAL_RIDER = RiderBody(mass=55.0, height=1.65, max_moment=(113.1, 107.1))


def nominal_rider() -> RiderBody:
    return RiderBody(jnp.asarray(NOMINAL_RIDER.mass, float), jnp.asarray(NOMINAL_RIDER.height, float),
                     jnp.asarray(NOMINAL_RIDER.max_moment, float))


def make_rider(mass, height=1.65, max_moment=(110.0, 105.0)) -> RiderBody:
    return RiderBody(jnp.asarray(mass, float), jnp.asarray(height, float),
                     jnp.asarray(max_moment, float))


class RobotParams(NamedTuple):
    """The robot without its rider, compiled by MuJoCo from the MJCF."""
    ball_radius: float
    ball_mass: float
    ball_inertia: float       # about its centre
    base_mass: float          # frame + drivetrain + seat
    base_com: float           # COM height above the ball centre, m
    base_inertia: tuple       # (Ixx, Iyy, Izz) about the COM, base frame
    seat_height: float        # seat (torso hinge) above the ball centre, m
    gravity: float
    physics_dt: float         # MuJoCo timestep
    robot_mass: float         # ball + base (facts: about 37 kg)


class RiderParams(NamedTuple):
    """A rider's two bodies, relative to the seat (batchable jnp arrays)."""
    lower_mass: jnp.ndarray
    lower_com: jnp.ndarray       # above the seat, m
    lower_inertia: jnp.ndarray   # (3,) about the COM
    torso_mass: jnp.ndarray
    torso_com: jnp.ndarray       # above the seat (hinge), m
    torso_inertia: jnp.ndarray   # (3,) about the COM
    trunk_stiffness: jnp.ndarray # () Nm/rad, both axes
    trunk_damping: jnp.ndarray   # () Nm s/rad, both axes


def _load():
    import mujoco  # noqa: PLC0415
    m = mujoco.MjModel.from_xml_path(MJCF_PATH)
    return m


def read_robot(model=None) -> RobotParams:
    """Reads the robot's constants from the compiled MJCF (a mujoco.MjModel)."""
    import mujoco  # noqa: PLC0415
    m = _load() if model is None else model
    bid = lambda n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, n)
    gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "ball")
    ball, base, torso = bid("ball"), bid("base"), bid("torso")
    assert np.allclose(m.body_ipos[base][:2], 0.0) and np.allclose(m.body_iquat[base], [1, 0, 0, 0])
    return RobotParams(
        ball_radius=float(m.geom_size[gid][0]),
        ball_mass=float(m.body_mass[ball]),
        ball_inertia=float(m.body_inertia[ball][1]),
        base_mass=float(m.body_mass[base]),
        base_com=float(m.body_ipos[base][2]),
        base_inertia=tuple(float(v) for v in m.body_inertia[base]),
        seat_height=float(m.body_pos[torso][2]),
        gravity=float(-m.opt.gravity[2]),
        physics_dt=float(m.opt.timestep),
        robot_mass=float(m.body_mass[ball] + m.body_mass[base]),
    )


ROBOT = read_robot()


def rider_params(rider: RiderBody, gravity: float = ROBOT.gravity) -> RiderParams:
    """The rider's two bodies from mass and height (differentiable, unbatched)."""
    mass = jnp.maximum(jnp.asarray(rider.mass, float) * 1.0, MIN_RIDER_MASS)
    h = jnp.maximum(jnp.asarray(rider.height) * 1.0, MIN_RIDER_HEIGHT)
    mt = TORSO_FRACTION * mass
    ml = mass - mt
    d = TORSO_COM * h
    it = mt * jnp.stack([(TORSO_GYR * h) ** 2, (TORSO_GYR * h) ** 2, (TORSO_GYR_Z * h) ** 2])
    il = ml * jnp.stack([(LOWER_GYR * h) ** 2, (LOWER_GYR * h) ** 2, (LOWER_GYR_Z * h) ** 2])
    topple = mt * gravity * d
    k = TRUNK_STIFFNESS_RATIO * topple
    j_pivot = mt * (d ** 2 + (TORSO_GYR * h) ** 2)
    c = 2.0 * TRUNK_DAMPING_RATIO * jnp.sqrt((k - topple) * j_pivot)
    return RiderParams(ml, LOWER_COM * h, il, mt, d, it, k, c)


class PlaneParams(NamedTuple):
    """One plane (sagittal or frontal) of the ball + body + torso model (batchable)."""
    r: jnp.ndarray          # ball radius
    m_ball: jnp.ndarray
    i_ball: jnp.ndarray
    m_body: jnp.ndarray     # base + rider lower body (rigid with the seat)
    l_body: jnp.ndarray     # their COM above the ball centre
    i_body: jnp.ndarray     # their inertia about that COM, this plane's axis
    l_base: jnp.ndarray     # the base's own COM height (where ext_force acts)
    h_seat: jnp.ndarray     # torso hinge above the ball centre
    m_torso: jnp.ndarray
    d_torso: jnp.ndarray    # torso COM above the hinge
    i_torso: jnp.ndarray    # about the torso COM, this plane's axis
    k_trunk: jnp.ndarray
    c_trunk: jnp.ndarray
    g: jnp.ndarray


def plane_params(rp: RiderParams, axis: int, robot: RobotParams = ROBOT) -> PlaneParams:
    """axis 1: sagittal (rotation about y, pitch); axis 0: frontal (about x, roll)."""
    mb = robot.base_mass
    ml = rp.lower_mass
    zl = robot.seat_height + rp.lower_com
    m_body = mb + ml
    l_body = (mb * robot.base_com + ml * zl) / m_body
    i_body = (robot.base_inertia[axis] + mb * (robot.base_com - l_body) ** 2
              + rp.lower_inertia[axis] + ml * (zl - l_body) ** 2)
    f = lambda v: jnp.asarray(v, float)
    return PlaneParams(f(robot.ball_radius), f(robot.ball_mass), f(robot.ball_inertia), f(m_body), f(l_body),
                       f(i_body), f(robot.base_com), f(robot.seat_height), f(rp.torso_mass), f(rp.torso_com),
                       f(rp.torso_inertia[axis]), f(rp.trunk_stiffness), f(rp.trunk_damping), f(robot.gravity))


def yaw_inertia(rp: RiderParams, robot: RobotParams = ROBOT):
    """Inertia of base + rider about the vertical through the ball centre (all COMs on it)."""
    return robot.base_inertia[2] + rp.lower_inertia[2] + rp.torso_inertia[2]
