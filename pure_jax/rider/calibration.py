"""The rider model's population constants (its calibration) and the file that holds them.

Every constant of the simulated rider that is not a measurement of the rider (Table I of
the study gives those) is a population constant here: the bases of the behaviour traits
(each rider's trait is ``base * exp(a c + s z)``, :mod:`pure_jax.rider.profile`), the
torso bandwidth's cap, the compliance's logit, and the behaviour's own timing constants
(anticipation, heading lead, room time, lateral gain, yaw damping, the room time kept
with shared control on, :mod:`pure_jax.rider.behaviour`). Each has a declared range and the
reason for it (:data:`CONSTANTS`). The trait model's exponents ``a`` and spreads ``s`` are structure,
not constants of the fit: the study reports cell means over riders, which say little
about how riders differ from each other.

The values come from a calibration file (:func:`load`), fitted to the study by
``pure-jax calibrate`` (:mod:`optimise.calibrate`). One ships in the package
(``pure_jax/rider/calibration.yaml``) and is the one every command uses unless told
otherwise (``--calibration FILE``, :func:`use`). With ``randomise`` each rider draws the
fitted constants from the file's covariance (clipped to their ranges), so tuned
parameters meet every rider model the study leaves plausible; the draws are traced
arrays in the rider's profile, so no draw recompiles anything.
"""
from __future__ import annotations

import hashlib
import math
import os
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from pure_jax.errors import InputError

FORMAT = "pure-jax calibration 1"
SHIPPED = os.path.join(os.path.dirname(__file__), "calibration.yaml")


class Constant(NamedTuple):
    """A population constant: its declared range, unit, where it acts and why that range."""

    lo: float
    hi: float
    unit: str
    reason: str


#: name -> declared range and reason. The order is the order of every vector of constants.
CONSTANTS: dict[str, Constant] = {
    "preferred_speed": Constant(0.40, 1.00, "m/s", "cruising speed of the average ABU on a clear straight; "
                                "the study's riders took 20-34 s over 8-12 m courses with corners"),
    "reaction_delay": Constant(0.10, 0.45, "s", "mean perception-to-intent delay of the average ABU; "
                               "human choice reaction times lie in 0.15-0.4 s"),
    "brake_judgement": Constant(0.50, 1.30, "", "judged over true braking distance (< 1 brakes late)"),
    "steering_gain": Constant(0.50, 1.60, "", "weight of the cross-track correction in the steering"),
    "preview": Constant(0.40, 1.60, "s", "lookahead along the route per m/s of speed"),
    "jitter": Constant(0.30, 1.50, "Nm", "SD of the torso torque noise; a torque of several Nm moves a "
                       "ballbot by 0.1 m/s, far beyond the straight lines riders held in 0.7 m paths"),
    "decel": Constant(0.20, 0.80, "m/s^2", "deceleration a rider plans to brake with; a seated rider "
                      "on a ballbot accepts well under 0.1 g"),
    "lat_accel": Constant(0.15, 0.80, "m/s^2", "lateral acceleration a rider accepts in a turn"),
    "torso_wn": Constant(2.50, 5.00, "rad/s", "bandwidth of the rider's torso control (average ABU)"),
    "torso_wn_min": Constant(2.00, 3.50, "rad/s", "the slowest torso in the population; a torso slower "
                             "than about 2 rad/s cannot hold a 5 cm margin"),
    "torso_wn_max": Constant(3.00, 6.00, "rad/s", "the fastest torso in the population; voluntary trunk "
                             "movements stay below about 1 Hz (6 rad/s)"),
    "feedback_gain": Constant(0.10, 0.80, "", "extra lean per unit of (intended - actual) speed / max speed"),
    "yaw_gain": Constant(1.00, 5.00, "1/rad", "twist command per rad of heading error"),
    "compliance": Constant(-1.50, 2.00, "logit", "logit of the average ABU's compliance (0: fights the "
                           "controller's counter-lean, 1: yields to it)"),
    "anticipation": Constant(0.20, 1.20, "s", "how far beyond the reaction delay the rider predicts the "
                             "robot's cross-track error; 0 s doubles collisions, beyond 1 s riders overshoot"),
    "heading_lead": Constant(0.10, 1.00, "m", "how far beyond the lookahead the rider's heading point lies"),
    "room_time": Constant(0.04, 0.20, "s", "a spot with room x beside the robot is passed at x / room_time "
                          "at most (0.05 m of room: 1.25 to 0.25 m/s)"),
    "lateral_gain": Constant(0.20, 1.20, "1/s", "sideways correction per m of predicted cross-track error"),
    "yaw_damping": Constant(0.20, 1.20, "s", "twist eased off per rad/s of yaw rate already under way"),
    "sc_room_fraction": Constant(0.40, 1.00, "", "the share of their own room time a rider keeps with the "
                                 "node's speed assistance on: riders leave part of the distance keeping to an "
                                 "assistance they trust (1: none); the study's riders rode as fast with shared "
                                 "control as without it"),
}
NAMES = tuple(CONSTANTS)


class Calibration(NamedTuple):
    """Values of :data:`CONSTANTS` (floats, or arrays with a leading axis of riders)."""

    preferred_speed: Any
    reaction_delay: Any
    brake_judgement: Any
    steering_gain: Any
    preview: Any
    jitter: Any
    decel: Any
    lat_accel: Any
    torso_wn: Any
    torso_wn_min: Any
    torso_wn_max: Any
    feedback_gain: Any
    yaw_gain: Any
    compliance: Any
    anticipation: Any
    heading_lead: Any
    room_time: Any
    lateral_gain: Any
    yaw_damping: Any
    sc_room_fraction: Any


assert Calibration._fields == NAMES


class CalibrationFile(NamedTuple):
    """A loaded calibration file: the point, the fitted constants' covariance, where it came from."""

    values: Calibration
    fitted: tuple            # names of the constants with an uncertainty
    covariance: np.ndarray   # (len(fitted), len(fitted)), in the constants' units
    source: str              # the path
    digest: str              # sha256 of the file's bytes, first 12 hex digits
    document: dict           # everything the file holds


def _finite(path, field, v) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise InputError(path, field, f"not a number: {str(v)[:40]!r}")
    try:
        x = float(v)
    except OverflowError:
        x = math.inf
    if not math.isfinite(x):
        raise InputError(path, field, f"not a finite number: {str(v)[:40]}")
    return x


def load(path) -> CalibrationFile:
    """Reads and checks a calibration file (YAML; written by ``pure-jax calibrate``).

    Required: ``format``, ``constants`` (every name of :data:`CONSTANTS`, each a mapping
    with ``value`` inside the declared range). Optional: ``fitted`` (names) with
    ``covariance`` (a symmetric positive semi-definite matrix over them). Raises
    InputError naming file, field and problem.
    """
    import yaml

    path = os.fspath(path)
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except FileNotFoundError:
        raise InputError(path, "", "no such file") from None
    except OSError as e:
        raise InputError(path, "", f"cannot read: {e}") from None
    try:
        doc = yaml.safe_load(raw.decode("utf-8"))
    except (yaml.YAMLError, UnicodeDecodeError) as e:
        raise InputError(path, "", f"not valid YAML: {str(e).splitlines()[0]}") from None
    if not isinstance(doc, dict):
        raise InputError(path, "", "expected a mapping with format and constants")
    if doc.get("format") != FORMAT:
        raise InputError(path, "format", f"expected {FORMAT!r}, got {doc.get('format')!r}")
    consts = doc.get("constants")
    if not isinstance(consts, dict):
        raise InputError(path, "constants", "missing or not a mapping of name -> {value: ...}")
    for name in consts:
        if not isinstance(name, str) or name not in CONSTANTS:
            raise InputError(path, f"constants.{name}", f"unknown constant (known: {', '.join(NAMES)})")
    values = {}
    for name, c in CONSTANTS.items():
        entry = consts.get(name)
        if entry is None:
            raise InputError(path, f"constants.{name}", "missing")
        if not isinstance(entry, dict) or "value" not in entry:
            raise InputError(path, f"constants.{name}", "expected a mapping with a value")
        v = _finite(path, f"constants.{name}.value", entry["value"])
        if not c.lo <= v <= c.hi:
            raise InputError(path, f"constants.{name}.value", f"{v:g} is outside its range [{c.lo:g}, {c.hi:g}]")
        values[name] = v
    if values["torso_wn_min"] > values["torso_wn_max"]:
        raise InputError(path, "constants.torso_wn_min.value",
                         f"{values['torso_wn_min']:g} is above torso_wn_max {values['torso_wn_max']:g}")
    fitted = doc.get("fitted") or []
    if (not isinstance(fitted, list) or any(not isinstance(n, str) or n not in CONSTANTS for n in fitted)
            or len(set(fitted)) != len(fitted)):
        raise InputError(path, "fitted", "expected a list of distinct constant names")
    cov = doc.get("covariance")
    if fitted:
        if not isinstance(cov, list) or len(cov) != len(fitted) or any(
                not isinstance(row, list) or len(row) != len(fitted) for row in cov):
            raise InputError(path, "covariance", f"expected a {len(fitted)} x {len(fitted)} matrix (one row per fitted constant)")
        cov = np.array([[_finite(path, f"covariance[{i}][{j}]", x) for j, x in enumerate(row)]
                        for i, row in enumerate(cov)], np.float64)
        if not np.allclose(cov, cov.T, rtol=1e-6, atol=1e-12):
            raise InputError(path, "covariance", "not symmetric")
        if np.linalg.eigvalsh(cov).min() < -1e-9 * max(1.0, np.abs(cov).max()):
            raise InputError(path, "covariance", "not positive semi-definite")
    else:
        cov = np.zeros((0, 0))
    return CalibrationFile(Calibration(**values), tuple(fitted), cov, path,
                           hashlib.sha256(raw).hexdigest()[:12], doc)


class _Active:
    file: CalibrationFile | None = None
    randomise: bool = False


def use(path=None, randomise: bool = False) -> CalibrationFile:
    """Makes ``path`` (None: the shipped file) the calibration every rider is drawn with;
    ``randomise``: each rider draws the fitted constants from its covariance."""
    f = load(SHIPPED if path is None else path)
    if randomise and not f.fitted:
        raise InputError(f.source, "fitted", "--randomise-calibration needs a file with fitted constants "
                         "and their covariance")
    _Active.file, _Active.randomise = f, bool(randomise)
    return f


def active() -> CalibrationFile:
    """The calibration in use (the shipped file unless :func:`use` chose another)."""
    if _Active.file is None:
        use()
    return _Active.file


def randomised() -> bool:
    return _Active.randomise


def describe() -> dict:
    """What results record of the calibration they were made with."""
    f = active()
    return {"file": os.path.relpath(f.source) if f.source != SHIPPED else "shipped (pure_jax/rider/calibration.yaml)",
            "sha256": f.digest, "randomised": randomised()}


def as_vector(c: Calibration, names=NAMES) -> np.ndarray:
    return np.array([float(getattr(c, n)) for n in names], np.float64)


def with_values(c: Calibration, names, vector) -> Calibration:
    """``c`` with the constants ``names`` set from ``vector`` (floats or traced arrays)."""
    return c._replace(**{n: vector[..., i] for i, n in enumerate(names)})


def draw(key, f: CalibrationFile, n: int) -> Calibration:
    """``n`` riders' constants: the fitted ones drawn from N(value, covariance) clipped to
    their ranges (torso_wn_max at least torso_wn_min), the others at their value; arrays (n,)."""
    base = {name: jnp.full((n,), float(getattr(f.values, name)), jnp.float32) for name in NAMES}
    if f.fitted:
        mean = as_vector(f.values, f.fitted)
        w, v = np.linalg.eigh(f.covariance)
        root = v * np.sqrt(np.clip(w, 0.0, None))   # cov = root root^T, also when singular
        z = jax.random.normal(key, (n, len(f.fitted)), jnp.float32)
        x = jnp.asarray(mean, jnp.float32) + z @ jnp.asarray(root.T, jnp.float32)
        for i, name in enumerate(f.fitted):
            c = CONSTANTS[name]
            base[name] = jnp.clip(x[:, i], c.lo, c.hi)
    base["torso_wn_max"] = jnp.maximum(base["torso_wn_max"], base["torso_wn_min"])
    return Calibration(**base)
