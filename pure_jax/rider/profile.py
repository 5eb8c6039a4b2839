"""Rider profiles: anthropometrics, behaviour traits, populations, TES ranges.

A :class:`RiderProfile` holds what a lab measures (the rider CSV of formats.md) plus the
behaviour traits the simulated driver uses (:mod:`pure_jax.rider.behaviour`). Every field
is a ``jnp`` array, so a population is one profile with a leading axis and ``vmap`` works.

Population model (:func:`sample_population`)
-------------------------------------------
Per group, the seven anthropometrics (height, weight, ROM frontal/sagittal/transverse,
moment frontal/sagittal) come from Table I of the study (facts.md): the table's mean and
SD = SE * sqrt(10). They are drawn through a Gaussian copula with the correlations of
:data:`CORRELATION` (weight~height 0.6, moments~weight 0.5, moments~height 0.3, the three
ROMs 0.6 with each other, the two moments 0.85, ROM~moment 0.3), and each marginal is a
normal truncated to :data:`SAMPLE_RANGES` (weight also to the 70 kg payload limit). The
location and scale of each truncated normal are chosen so that the *truncated* mean and SD
equal the table's (e.g. ABU weight: N(60.6, 9.2) cut to [30, 70] kg has mean 58.1, SD 7.3).
Sex is not modelled (the table's sex mix is inside its SDs).

Trait model (:func:`derive_traits`)
-----------------------------------
One "trunk capacity" score per rider, 0 for the average ABU of Table I::

    c = 0.5 * mean(log(ROM_k / ROM_ref_k)) + 0.5 * mean(log(moment_k / moment_ref_k))

(references: the ABU means). The average mWCU of Table I has c ~ -0.30. Each trait is
``base * exp(a * c + s * z)`` with ``z ~ N(0, 1)`` per rider and trait (from the rider's
key), clipped to a plausible range (see :data:`TRAIT_MODEL`): less ROM and strength give
more torso jitter, slower reactions, a slower torso, gentler accelerations and a lower
preferred speed; compliance is ``sigmoid(b + 1.0 c + 0.8 z)`` (b from the calibration). Group differences come
only from the anthropometrics; ``group`` itself is never read by the behaviour.

The bases and the torso bandwidth's range are population constants of the calibration
(:mod:`pure_jax.rider.calibration`): the file every command loads, fitted by ``pure-jax
calibrate``; the exponents, spreads and the other ranges are the model's structure.
"""
from __future__ import annotations

import csv
import math
import os
import zlib
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from pure_jax.errors import InputError
from pure_jax.params import LIVE_PARAMS
from pure_jax.rider import calibration

GROUPS = ("abu", "mwcu")
PAYLOAD_LIMIT_KG = 70.0
GRAVITY = 9.81
# The rider's torso as the physics models it (mirrors pure_jax.dynamics.robot: TORSO_FRACTION,
# TORSO_COM, TORSO_GYR, TRUNK_STIFFNESS_RATIO, TRUNK_DAMPING_RATIO; a test checks they agree).
# The rider knows their own body: the torso control law compensates exactly these.
TORSO_MASS_FRACTION = 0.58   # torso (head, arms, trunk) share of body mass
TORSO_COM_FRACTION = 0.25    # torso COM height above the seat hinge, share of standing height
TORSO_GYRATION = 0.13        # radius of gyration about the torso COM, share of height
TRUNK_STIFFNESS_RATIO = 2.0  # passive trunk stiffness / (m g d)
TRUNK_DAMPING_RATIO = 0.7    # passive damping ratio of the relaxed torso's sway

#: The anthropometric fields, in CSV / Table I order.
ANTHRO_FIELDS = ("weight_kg", "height_m", "rom_frontal_deg", "rom_sagittal_deg",
                 "rom_transverse_deg", "moment_frontal_Nm", "moment_sagittal_Nm")
CSV_COLUMNS = ("id", "group") + ANTHRO_FIELDS

#: Table I (facts.md): mean and standard error over 10 riders per group.
TABLE_I = {
    "abu": {"height_m": (1.68, 0.02), "weight_kg": (58.1, 2.3),
            "rom_frontal_deg": (63.1, 4.2), "rom_sagittal_deg": (58.6, 3.3),
            "rom_transverse_deg": (91.3, 4.2),
            "moment_frontal_Nm": (107.1, 8.1), "moment_sagittal_Nm": (113.1, 7.7)},
    "mwcu": {"height_m": (1.62, 0.03), "weight_kg": (51.6, 2.6),
             "rom_frontal_deg": (46.6, 4.5), "rom_sagittal_deg": (41.1, 3.5),
             "rom_transverse_deg": (64.5, 9.5),
             "moment_frontal_Nm": (82.1, 12.3), "moment_sagittal_Nm": (85.6, 11.3)},
}
N_TABLE = 10  # riders per group in the study: SD = SE * sqrt(10)

#: Values a rider file may hold (inclusive); weight is also capped by the payload limit.
CSV_RANGES = {
    "weight_kg": (20.0, PAYLOAD_LIMIT_KG), "height_m": (0.8, 2.3),
    "rom_frontal_deg": (1.0, 180.0), "rom_sagittal_deg": (1.0, 180.0),
    "rom_transverse_deg": (1.0, 360.0),
    "moment_frontal_Nm": (1.0, 500.0), "moment_sagittal_Nm": (1.0, 500.0),
}
#: Physical ranges the sampler truncates to.
SAMPLE_RANGES = {
    "weight_kg": (30.0, PAYLOAD_LIMIT_KG), "height_m": (1.35, 2.00),
    "rom_frontal_deg": (10.0, 120.0), "rom_sagittal_deg": (10.0, 120.0),
    "rom_transverse_deg": (10.0, 180.0),
    "moment_frontal_Nm": (15.0, 250.0), "moment_sagittal_Nm": (15.0, 250.0),
}
# Sampling order of the copula: height, weight, rom f/s/t, moment f/s.
_ORDER = ("height_m", "weight_kg", "rom_frontal_deg", "rom_sagittal_deg",
          "rom_transverse_deg", "moment_frontal_Nm", "moment_sagittal_Nm")
CORRELATION = np.array([
    #  h     w    rf    rs    rt    mf    ms
    [1.00, 0.60, 0.00, 0.00, 0.00, 0.30, 0.30],
    [0.60, 1.00, 0.00, 0.00, 0.00, 0.50, 0.50],
    [0.00, 0.00, 1.00, 0.60, 0.60, 0.30, 0.30],
    [0.00, 0.00, 0.60, 1.00, 0.60, 0.30, 0.30],
    [0.00, 0.00, 0.60, 0.60, 1.00, 0.30, 0.30],
    [0.30, 0.50, 0.30, 0.30, 0.30, 1.00, 0.85],
    [0.30, 0.50, 0.30, 0.30, 0.30, 0.85, 1.00],
])
_CHOL = np.linalg.cholesky(CORRELATION)

# Trait model: name -> (capacity exponent a, random log-SD s, lo, hi); each rider's trait is
# clip(base * exp(a c + s z), lo, hi) with the base from the calibration (calibration.py).
TRAIT_MODEL = {
    "preferred_speed": (0.25, 0.15, 0.25, 1.0),   # m/s
    "reaction_delay": (-0.50, 0.25, 0.10, 0.60),  # s
    "brake_judgement": (0.20, 0.20, 0.40, 1.50),  # judged / true braking distance
    "steering_gain": (0.00, 0.25, 0.50, 2.00),    # cross-track weight of the pursuit
    "preview": (0.20, 0.20, 0.40, 2.00),          # s of lookahead at current speed
    "jitter": (-1.00, 0.30, 0.30, 4.0),           # Nm, OU torso torque noise SD
    "decel": (0.30, 0.20, 0.15, 1.00),            # m/s^2 comfortable braking
    "lat_accel": (0.30, 0.20, 0.15, 1.00),        # m/s^2 comfortable in turns
    "torso_wn": (0.30, 0.15, None, None),         # rad/s torso PD bandwidth, within [torso_wn_min, torso_wn_max]
    "feedback_gain": (0.00, 0.20, 0.10, 2.00),    # lean per unit velocity error
    "yaw_gain": (0.00, 0.20, 1.00, 6.00),         # |az| per rad of heading error
}
COMPLIANCE_MODEL = (1.0, 0.8)  # compliance = sigmoid(b + a c + s z), b from the calibration
#: Population constants of the behaviour itself, carried per rider in the profile so that a
#: batch may mix calibrations (a fit's candidates, randomised riders) in one compiled loop.
BEHAVIOUR_CONSTANTS = ("anticipation", "heading_lead", "room_time", "lateral_gain", "yaw_damping", "sc_room_fraction")
TRAIT_FIELDS = tuple(TRAIT_MODEL) + ("compliance",)
CALIBRATION_TAG = 7   # key fold of a rider's own draw of the calibration (randomised riders)
_ABU_REF = {k: v[0] for k, v in TABLE_I["abu"].items()}


class RiderProfile(NamedTuple):
    """One rider (or, with a leading axis, many). All fields are jnp arrays."""

    group: Any               # int32, 0 = abu, 1 = mwcu (bookkeeping only)
    weight_kg: Any
    height_m: Any
    rom_frontal_deg: Any     # full torso range of motion (both ways), deg
    rom_sagittal_deg: Any
    rom_transverse_deg: Any
    moment_frontal_Nm: Any   # strongest torso/seat moment, Nm
    moment_sagittal_Nm: Any
    preferred_speed: Any     # m/s cruising speed on a clear straight
    reaction_delay: Any      # s, mean delay from perception to intent
    brake_judgement: Any     # judged / true braking distance (<1: brakes too late)
    steering_gain: Any       # weight of the cross-track part of the pursuit direction
    preview: Any             # s; carrot at 0.15 m + preview * speed along the route
    jitter: Any              # Nm, stationary SD of the torso torque noise (OU)
    compliance: Any          # 0..1: 1 yields to the controller, 0 fights it
    decel: Any               # m/s^2, deceleration the rider plans braking with
    lat_accel: Any           # m/s^2, lateral acceleration accepted in turns
    torso_wn: Any            # rad/s, bandwidth of the rider's torso PD control
    feedback_gain: Any       # extra lean per unit of (intent - actual) / max_speed
    yaw_gain: Any            # twist command (fraction of full) per rad of heading error
    anticipation: Any        # s the rider predicts the cross-track error beyond the reaction delay
    heading_lead: Any        # m the heading point lies beyond the lookahead
    room_time: Any           # s: a spot with room x beside the robot is passed at x / room_time at most
    lateral_gain: Any        # 1/s sideways correction per m of predicted cross-track error
    yaw_damping: Any         # s: twist eased off per rad/s of yaw rate under way
    sc_room_fraction: Any    # share of room_time kept with the node's speed assistance on (behaviour.in_mode)


def trunk_capacity(anthro: dict[str, Any]) -> Any:
    """The capacity score c of the trait model (0 for the average ABU)."""
    rom = sum(jnp.log(jnp.asarray(anthro[k]) / _ABU_REF[k])
              for k in ("rom_frontal_deg", "rom_sagittal_deg", "rom_transverse_deg")) / 3.0
    mom = sum(jnp.log(jnp.asarray(anthro[k]) / _ABU_REF[k])
              for k in ("moment_frontal_Nm", "moment_sagittal_Nm")) / 2.0
    return 0.5 * rom + 0.5 * mom


def derive_traits(key, anthro: dict[str, Any], calib=None) -> dict[str, Any]:
    """Behaviour traits from anthropometrics (arrays of one shape) and per-rider noise.

    ``calib``: a :class:`~pure_jax.rider.calibration.Calibration` (floats, or arrays of
    the anthropometrics' shape); None draws with the active calibration, each rider its
    own constants when it is randomised (:func:`pure_jax.rider.calibration.use`)."""
    c = trunk_capacity(anthro)
    shape = jnp.shape(c)
    if calib is None:
        f = calibration.active()
        if calibration.randomised():
            n = int(np.prod(shape))
            drawn = calibration.draw(jax.random.fold_in(key, CALIBRATION_TAG), f, n)
            calib = jax.tree.map(lambda x: jnp.reshape(x, shape), drawn)
        else:
            calib = f.values
    z = jax.random.normal(key, (len(TRAIT_FIELDS),) + shape, jnp.float32)
    out = {}
    for i, (name, (a, s, lo, hi)) in enumerate(TRAIT_MODEL.items()):
        lo = calib.torso_wn_min if lo is None else lo
        hi = calib.torso_wn_max if hi is None else hi
        out[name] = jnp.clip(getattr(calib, name) * jnp.exp(a * c + s * z[i]), lo, hi).astype(jnp.float32)
    a, s = COMPLIANCE_MODEL
    out["compliance"] = jax.nn.sigmoid(calib.compliance + a * c + s * z[-1]).astype(jnp.float32)
    for name in BEHAVIOUR_CONSTANTS:
        out[name] = jnp.broadcast_to(jnp.asarray(getattr(calib, name), jnp.float32), shape)
    return out


def _make_profile(group, anthro: dict[str, Any], traits: dict[str, Any]) -> RiderProfile:
    f = {k: jnp.asarray(v, jnp.float32) for k, v in {**anthro, **traits}.items()}
    return RiderProfile(group=jnp.asarray(group, jnp.int32), **f)


# ---------------------------------------------------------------- population sampling
def _phi(x):
    return math.exp(-0.5 * x * x) / math.sqrt(2 * math.pi)


def _cdf(x):
    return 0.5 * (1.0 + math.erf(x / math.sqrt(2.0)))


def _truncated_moments(mu: float, sigma: float, lo: float, hi: float) -> tuple[float, float]:
    a, b = (lo - mu) / sigma, (hi - mu) / sigma
    z = max(_cdf(b) - _cdf(a), 1e-12)
    r = (_phi(a) - _phi(b)) / z
    var = sigma * sigma * (1.0 + (a * _phi(a) - b * _phi(b)) / z - r * r)
    return mu + sigma * r, math.sqrt(max(var, 1e-12))


def _truncated_parameters(mean: float, sd: float, lo: float, hi: float) -> tuple[float, float]:
    """(mu, sigma) such that N(mu, sigma) truncated to [lo, hi] has this mean and SD."""
    mu, sigma = mean, sd
    for _ in range(200):
        tm, ts = _truncated_moments(mu, sigma, lo, hi)
        mu += mean - tm
        sigma = min(sigma * sd / ts, 3.0 * sd)
    return mu, sigma


def _marginals(group: str):
    rows = []
    for name in _ORDER:
        mean, se = TABLE_I[group][name]
        sd = se * math.sqrt(N_TABLE)
        lo, hi = SAMPLE_RANGES[name]
        rows.append((*_truncated_parameters(mean, sd, lo, hi), lo, hi))
    return np.array(rows, np.float64)


_MARGINALS = {g: _marginals(g) for g in GROUPS}


def _sample_group(key, group: str, n: int, calib=None) -> RiderProfile:
    k_anthro, k_traits = jax.random.split(key)
    m = _MARGINALS[group]
    mu, sd, lo, hi = (jnp.asarray(m[:, i], jnp.float32) for i in range(4))
    z = jax.random.normal(k_anthro, (n, len(_ORDER)), jnp.float32) @ jnp.asarray(_CHOL.T, jnp.float32)
    u = jax.scipy.special.ndtr(z)
    plo = jax.scipy.special.ndtr((lo - mu) / sd)
    phi = jax.scipy.special.ndtr((hi - mu) / sd)
    p = jnp.clip(plo + u * (phi - plo), 1e-6, 1 - 1e-6)
    x = jnp.clip(mu + sd * jax.scipy.special.ndtri(p), lo, hi)
    anthro = {name: x[:, i] for i, name in enumerate(_ORDER)}
    traits = derive_traits(k_traits, anthro, calib)
    return _make_profile(jnp.full((n,), GROUPS.index(group), jnp.int32), anthro, traits)


def sample_population(key, group: str, n: int, calib=None) -> RiderProfile:
    """``n`` riders of ``group`` ("abu", "mwcu", or "all" = half each, abu first), with the
    population constants ``calib`` (None: the active calibration, :func:`derive_traits`).
    The same key draws the same anthropometrics and trait noise whatever ``calib``."""
    n = int(n)
    if group == "all":
        ka, km = jax.random.split(key)
        a = _sample_group(ka, "abu", (n + 1) // 2, calib)
        b = _sample_group(km, "mwcu", n // 2, calib)
        return jax.tree.map(lambda x, y: jnp.concatenate([x, y]), a, b)
    if group not in GROUPS:
        raise InputError("--group", "group", f"unknown group {group!r} (expected abu, mwcu or all)")
    return _sample_group(key, group, n, calib)


# ---------------------------------------------------------------- rider file
def _id_key(rider_id: str):
    return jax.random.PRNGKey(zlib.crc32(rider_id.encode("utf-8")) & 0x7FFFFFFF)


def load_riders_csv(path) -> tuple[list[str], RiderProfile]:
    """Reads the rider CSV of formats.md; traits are derived deterministically per id.

    Rows are numbered from 1 (the first rider after the header). Raises InputError on a
    missing column, a missing, non-numeric, non-finite or out-of-range value, an unknown
    group, a weight over the payload limit, an empty or duplicate id, or no riders.
    """
    path = os.fspath(path)
    try:
        with open(path, encoding="utf-8-sig", newline="") as f:
            reader = csv.reader(f)
            rows = list(reader)
    except FileNotFoundError:
        raise InputError(path, "", "no such file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(path, "", f"cannot read: {e}") from None
    except csv.Error as e:
        raise InputError(path, "", f"not valid CSV: {e}") from None
    if not rows:
        raise InputError(path, "", "empty file: expected a header line " + ",".join(CSV_COLUMNS))
    header = [h.strip() for h in rows[0]]
    for name in CSV_COLUMNS:
        if name not in header:
            raise InputError(path, f"column {name}", "missing column (expected " + ",".join(CSV_COLUMNS) + ")")
    col = {name: header.index(name) for name in CSV_COLUMNS}
    ids: list[str] = []
    groups: list[int] = []
    values = {name: [] for name in ANTHRO_FIELDS}
    n = 0
    for raw in rows[1:]:
        if not any(cell.strip() for cell in raw):
            continue  # blank line
        n += 1

        def cell(name):
            i = col[name]
            v = raw[i].strip() if i < len(raw) else ""
            if v == "":
                raise InputError(path, f"row {n}, column {name}", "missing value")
            return v

        rid = cell("id")
        if rid in ids:
            raise InputError(path, f"row {n}, column id", f"duplicate id {rid!r}")
        grp = cell("group")
        if grp.lower() not in GROUPS:
            raise InputError(path, f"row {n}, column group", f"unknown group {grp!r} (expected abu or mwcu)")
        for name in ANTHRO_FIELDS:
            text = cell(name)
            try:
                v = float(text)
            except ValueError:
                raise InputError(path, f"row {n}, column {name}", f"not a number: {text!r}") from None
            if not math.isfinite(v):
                raise InputError(path, f"row {n}, column {name}", f"not a finite number: {text!r}")
            lo, hi = CSV_RANGES[name]
            if name == "weight_kg" and v > PAYLOAD_LIMIT_KG:
                raise InputError(path, f"row {n}, column {name}",
                                 f"{v:g} kg is over the robot's {PAYLOAD_LIMIT_KG:g} kg payload limit")
            if not lo <= v <= hi:
                raise InputError(path, f"row {n}, column {name}", f"{v:g} is outside [{lo:g}, {hi:g}]")
            values[name].append(v)
        ids.append(rid)
        groups.append(GROUPS.index(grp.lower()))
    if not ids:
        raise InputError(path, "", "no riders in the file")
    profiles = []
    for i, rid in enumerate(ids):
        anthro = {name: jnp.float32(values[name][i]) for name in ANTHRO_FIELDS}
        profiles.append(_make_profile(groups[i], anthro, derive_traits(_id_key(rid), anthro)))
    return ids, jax.tree.map(lambda *xs: jnp.stack(xs), *profiles)


# ---------------------------------------------------------------- body and TES ranges
class _RiderBody(NamedTuple):
    """Fallback with the fields of pure_jax.dynamics.RiderBody (contract in ARCHITECTURE.md)."""

    mass: Any
    height: Any
    max_moment: Any  # (..., 2) Nm (sagittal, frontal)


def rider_body(profile: RiderProfile):
    """The rider as the physics sees it: ``dynamics.RiderBody(mass, height, max_moment)``."""
    try:
        from pure_jax.dynamics import RiderBody
    except ImportError:
        RiderBody = _RiderBody
    return RiderBody(
        mass=jnp.asarray(profile.weight_kg, jnp.float32),
        height=jnp.asarray(profile.height_m, jnp.float32),
        max_moment=jnp.stack([jnp.asarray(profile.moment_sagittal_Nm, jnp.float32),
                              jnp.asarray(profile.moment_frontal_Nm, jnp.float32)], axis=-1))


def torso_inertia(profile: RiderProfile):
    """(mass kg, COM height above the seat hinge m, m g d Nm) of the torso pendulum."""
    m = TORSO_MASS_FRACTION * profile.weight_kg
    d = TORSO_COM_FRACTION * profile.height_m
    return m, d, m * GRAVITY * d


class TrunkModel(NamedTuple):
    """The torso on its hinge, per plane: J a'' = m g d sin(tilt + a) - k a - c a' + tau."""

    inertia: Any     # kg m^2 about the hinge
    topple: Any      # m g d, Nm/rad
    stiffness: Any   # k, Nm/rad (passive tissue and postural tone)
    damping: Any     # c, Nm s/rad


def trunk_model(profile: RiderProfile) -> TrunkModel:
    m, d, mgd = torso_inertia(profile)
    j = m * (d * d + (TORSO_GYRATION * profile.height_m) ** 2)
    k = TRUNK_STIFFNESS_RATIO * mgd
    c = 2.0 * TRUNK_DAMPING_RATIO * jnp.sqrt((k - mgd) * j)
    return TrunkModel(j, mgd, k, c)


class TesRanges(NamedTuple):
    """The node's lean-to-command mapping ranges for one rider (jnp scalars)."""

    imu_deg: Any         # hri_range_imu: torso pitch/roll for a full command
    yaw_right_deg: Any   # hri_range_yaw_right
    yaw_left_deg: Any    # hri_range_yaw_left
    fss_Nm: Any          # hri_range_fss: seat moment for a full command
    cmd_fuse: Any        # share of the seat sensor in the fused command


IMU_ROM_FRACTION = 0.75     # full command at 75 % of half the (smaller) pitch/roll ROM
YAW_ROM_FRACTION = 0.40     # full spin at 40 % of half the transverse ROM
FSS_MOMENT_FRACTION = 0.60  # and never more than 60 % of the weaker max moment


def tes_ranges(profile: RiderProfile) -> TesRanges:
    """Ranges as a clinician sets them in training, clipped to the node's ranges.

    imu = 0.75 * min(ROM_sagittal, ROM_frontal) / 2; fss = the static seat moment of the
    torso at that lean, m g d sin(imu) (m = 0.58 weight, d = 0.25 height), at most 0.6 of the weaker max moment; both yaw
    ranges = 0.4 * ROM_transverse / 2; cmd_fuse = the node's default (0.7).
    """
    def clip(name, v):
        spec = LIVE_PARAMS[name]
        return jnp.clip(v, spec.lo, spec.hi).astype(jnp.float32)

    half = 0.5 * jnp.minimum(profile.rom_sagittal_deg, profile.rom_frontal_deg)
    imu = jnp.clip(IMU_ROM_FRACTION * half, 3.0, LIVE_PARAMS["hri_range_imu"].hi)
    _, _, mgl = torso_inertia(profile)
    fss = jnp.minimum(mgl * jnp.sin(jnp.deg2rad(imu)),
                      FSS_MOMENT_FRACTION * jnp.minimum(profile.moment_sagittal_Nm, profile.moment_frontal_Nm))
    yaw = jnp.clip(YAW_ROM_FRACTION * 0.5 * profile.rom_transverse_deg, 3.0, LIVE_PARAMS["hri_range_yaw_right"].hi)
    fuse = jnp.full(jnp.shape(imu), LIVE_PARAMS["cmd_fuse"].default, jnp.float32)
    return TesRanges(imu_deg=clip("hri_range_imu", imu), yaw_right_deg=clip("hri_range_yaw_right", yaw),
                     yaw_left_deg=clip("hri_range_yaw_left", yaw), fss_Nm=clip("hri_range_fss", fss),
                     cmd_fuse=fuse)
