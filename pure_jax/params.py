"""The shared-control node's parameters: names, defaults, ranges, and their files.

The names and ranges are the node's live-reconfigurable parameters
(``shared/spec/onboard.md``); a file written here is loadable by the node as it
is. :class:`ControllerParams` is the pytree the pure-JAX controller reads: every
live parameter plus the node's start-up constants, each a scalar (or a batch of
them under ``vmap``).
"""
from __future__ import annotations

import math
import os
from typing import Any, Mapping, NamedTuple

import yaml

from pure_jax.errors import InputError


class ParamSpec(NamedTuple):
    default: float
    lo: float
    hi: float
    unit: str = ""


#: The node's live parameters, in the node's order, with the ranges it accepts.
LIVE_PARAMS: dict[str, ParamSpec] = {
    "max_speed": ParamSpec(1.0, 0.4, 1.2, "m/s"),
    "ball_radius": ParamSpec(0.1143, 0.1, 0.2, "m"),
    "eta": ParamSpec(5.0, 0.0, 10.0),
    "zeta": ParamSpec(1.0, 0.0, 10.0),
    "epsilon": ParamSpec(0.96, 0.0, 1.0),
    "FB_coef": ParamSpec(0.25, 0.0, 2.0),
    "LR_coef": ParamSpec(1.0, 0.0, 2.0),
    "spin_thre_upper": ParamSpec(0.0, 0.0, 1.0),
    "spin_thre_lower": ParamSpec(0.0, 0.0, 1.0),
    "alarm_thre_upper": ParamSpec(0.33, 0.0, 1.0),
    "alarm_thre_lower": ParamSpec(0.25, 0.0, 1.0),
    "alarm_volume": ParamSpec(1.0, 0.0, 1.0),
    "hri_range_imu": ParamSpec(25.0, 0.0, 45.0, "deg"),
    "hri_range_yaw_right": ParamSpec(17.0, 0.0, 45.0, "deg"),
    "hri_range_yaw_left": ParamSpec(30.0, 0.0, 45.0, "deg"),
    "hri_range_fss": ParamSpec(70.0, 40.0, 100.0, "Nm"),
    "cmd_fuse": ParamSpec(0.7, 0.0, 1.0),
}

#: Start-up (not live) parameters of the node: fixed in every exported file.
STARTUP_PARAMS: dict[str, float] = {
    "dist_thre_upper": 2.0,   # m, influence radius at half speed
    "dist_thre_padding": 0.2,  # m, footprint padding front and back
}
LOOP_RATE_HZ = 200.0  # the node's default control rate (400 on the robot)

#: What `pure-jax tune` tunes unless told otherwise.
DEFAULT_TUNED = ("eta", "zeta", "epsilon", "FB_coef", "LR_coef")


class ControllerParams(NamedTuple):
    """Everything the onboard controller reads, as scalars (a pytree)."""

    max_speed: Any = LIVE_PARAMS["max_speed"].default
    ball_radius: Any = LIVE_PARAMS["ball_radius"].default
    eta: Any = LIVE_PARAMS["eta"].default
    zeta: Any = LIVE_PARAMS["zeta"].default
    epsilon: Any = LIVE_PARAMS["epsilon"].default
    FB_coef: Any = LIVE_PARAMS["FB_coef"].default
    LR_coef: Any = LIVE_PARAMS["LR_coef"].default
    spin_thre_upper: Any = LIVE_PARAMS["spin_thre_upper"].default
    spin_thre_lower: Any = LIVE_PARAMS["spin_thre_lower"].default
    alarm_thre_upper: Any = LIVE_PARAMS["alarm_thre_upper"].default
    alarm_thre_lower: Any = LIVE_PARAMS["alarm_thre_lower"].default
    alarm_volume: Any = LIVE_PARAMS["alarm_volume"].default
    hri_range_imu: Any = LIVE_PARAMS["hri_range_imu"].default
    hri_range_yaw_right: Any = LIVE_PARAMS["hri_range_yaw_right"].default
    hri_range_yaw_left: Any = LIVE_PARAMS["hri_range_yaw_left"].default
    hri_range_fss: Any = LIVE_PARAMS["hri_range_fss"].default
    cmd_fuse: Any = LIVE_PARAMS["cmd_fuse"].default
    dist_thre_upper: Any = STARTUP_PARAMS["dist_thre_upper"]
    dist_thre_padding: Any = STARTUP_PARAMS["dist_thre_padding"]


def defaults() -> dict[str, float]:
    """The node's live defaults, name -> value."""
    return {name: spec.default for name, spec in LIVE_PARAMS.items()}


def validate(values: Mapping[str, Any], source: str = "parameters") -> dict[str, float]:
    """Checks names, types and ranges; returns the values as floats.

    Raises:
      InputError: naming ``source``, the parameter, and the allowed range.
    """
    if not isinstance(values, Mapping):
        raise InputError(source, "", "expected a mapping of parameter names to numbers")
    out: dict[str, float] = {}
    for name, value in values.items():
        if name not in LIVE_PARAMS:
            raise InputError(source, str(name), f"unknown parameter (the node's live parameters are: {', '.join(LIVE_PARAMS)})")
        spec = LIVE_PARAMS[name]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise InputError(source, name, f"expected a number in [{spec.lo:g}, {spec.hi:g}], got {value!r}")
        try:
            value = float(value)
        except OverflowError:   # an integer past float range
            raise InputError(source, name, f"an integer too large for a float is outside the node's range "
                                           f"[{spec.lo:g}, {spec.hi:g}]") from None
        if not math.isfinite(value) or not spec.lo <= value <= spec.hi:
            raise InputError(source, name, f"{value:g} is outside the node's range [{spec.lo:g}, {spec.hi:g}]")
        out[name] = value
    return out


def complete(values: Mapping[str, float] | None = None) -> dict[str, float]:
    """The node's defaults, overridden by ``values`` (validated)."""
    full = defaults()
    full.update(validate(values or {}))
    return full


def load_params(path: str | os.PathLike) -> dict[str, float]:
    """Reads a parameter YAML (any subset of names); missing names take the defaults."""
    path = os.fspath(path)
    try:
        with open(path, encoding="utf-8") as f:
            data = yaml.safe_load(f)
    except FileNotFoundError:
        raise InputError(path, "", "no such file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(path, "", f"cannot read: {e}") from None
    except yaml.YAMLError as e:
        line = getattr(getattr(e, "problem_mark", None), "line", None)
        where = f"line {line + 1}" if line is not None else ""
        raise InputError(path, where, "not valid YAML") from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise InputError(path, "", "expected a mapping of parameter names to numbers")
    full = defaults()
    full.update(validate(data, source=path))
    return full


def controller_params(values: Mapping[str, float] | None = None) -> ControllerParams:
    """A :class:`ControllerParams` from a (possibly partial) name -> value mapping."""
    return ControllerParams(**complete(values))


def to_yaml(values: Mapping[str, float], header_lines: list[str] = ()) -> str:
    """The node's parameter file: comment lines, then ``name: value`` per live name."""
    values = validate(values)
    lines = [f"# {line}" for line in header_lines]
    for name in LIVE_PARAMS:
        if name in values:
            lines.append(f"{name}: {float(values[name])!r}")
    return "\n".join(lines) + "\n"


def write_params(yaml_path: str | os.PathLike, values: Mapping[str, float],
                 provenance: Mapping[str, Any] | None = None,
                 header_lines: list[str] = ()) -> tuple[str, str | None]:
    """Writes ``P.yaml`` (node-loadable) and, with ``provenance``, ``P.json`` beside it.

    Both are written atomically; values are validated before anything is written.
    Returns the paths written.
    """
    from pure_jax.fileio import write_json, write_text

    yaml_path = os.fspath(yaml_path)
    text = to_yaml(values, list(header_lines))
    json_path = None
    if provenance is not None:
        json_path = os.path.splitext(yaml_path)[0] + ".json"
        write_json(json_path, {"parameters": validate(values), **provenance})
    write_text(yaml_path, text)
    return yaml_path, json_path
