"""Replay of a controller log (formats.md) through the onboard-faithful controller.

``pure-jax replay LOG.npz --params P.yaml --out OUT.npz [--mode 0..3]``

The log holds, per tick, the scan the node saw, the rider's command and the odometry; the
replay runs :func:`pure_jax.papf.controller.tick` over the ticks with ``jax.lax.scan``,
carrying the node's low-pass memory from tick to tick, and writes the node's outputs.
The command runs in float64 (``jax.enable_x64``), the closest to the node's arithmetic;
:func:`replay` itself runs in JAX's current default float type.
"""
from __future__ import annotations

import os
import sys
import zipfile
import zlib
from typing import Any, Mapping

import jax
import jax.numpy as jnp
import numpy as np

from pure_jax.errors import InputError
from pure_jax.papf.controller import (
    ControllerState,
    _f,
    _static_temperature,
    init_state,
    prepare_scan,
    tick_prepared,
)

#: The arrays of a controller log and the outputs of a replay (formats.md).
LOG_ARRAYS = ("ranges", "angle_min", "angle_increment", "usr_cmd", "odom_vel")
OUTPUT_ARRAYS = ("vel_cmd", "force_ideal", "force_corrected", "force_smoothed", "alarm")


def beam_angles(angle_min, angle_increment, n_beams):
    """``a_i = angle_min + i * angle_increment``, i = 0..N-1."""
    return _f(angle_min) + jnp.arange(n_beams, dtype=_f(0.0).dtype) * _f(angle_increment)


def _run(params, ranges, angles, usr, odom, mode, override, state, temperature):
    def step(st, xs):
        r, u, o, ov = xs
        feat = prepare_scan(params, r, angles)
        st, out = tick_prepared(params, st, feat, u, o, mode, ov, temperature)
        return st, out._asdict()

    state, outs = jax.lax.scan(step, state, (ranges, usr, odom, override))
    return state, outs


_run_static_t = jax.jit(_run, static_argnames=("temperature",))
_run_traced_t = jax.jit(_run)


def replay(params, ranges, angle_min, angle_increment, usr_cmd, odom_vel, mode=3, *,
           temperature=0.0, override=None, state: ControllerState | None = None,
           return_state: bool = False):
    """Runs the controller over a log, tick by tick, keeping its memory across ticks.

    Args:
      params: :class:`pure_jax.params.ControllerParams` (may be traced, e.g. under ``grad``).
      ranges: [T, N] m (NaN and inf allowed). angle_min, angle_increment: scalars (rad).
      usr_cmd: [T, 3] rad/s of the ball. odom_vel: [T, 2] m/s, robot frame.
      mode: smc_mode 0..3 (may be traced). temperature: 0 exact, > 0 smooth (may be traced).
      override: optional [T] bool, the rider's override per tick (default never held).
      state: the memory before the first tick (default :func:`init_state`).
      return_state: also return the memory after the last tick.

    Returns:
      dict of ``vel_cmd [T,3], force_ideal [T,2], force_corrected [T,2], force_smoothed [T,2],
      alarm [T]`` (and the final state with ``return_state``).
    """
    ranges = _f(ranges)
    T, N = ranges.shape
    angles = beam_angles(angle_min, angle_increment, N)
    usr = _f(usr_cmd)
    odom = _f(odom_vel)
    override = jnp.zeros((T,), bool) if override is None else jnp.asarray(override, bool)
    state = init_state() if state is None else ControllerState(_f(state.old))
    params = jax.tree.map(_f, params)
    mode = jnp.asarray(mode, jnp.int32)
    static_t = _static_temperature(temperature)
    if static_t is not None:
        final, outs = _run_static_t(params, ranges, angles, usr, odom, mode, override, state, temperature=static_t)
    else:
        final, outs = _run_traced_t(params, ranges, angles, usr, odom, mode, override, state, _f(temperature))
    return (outs, final) if return_state else outs


def replay_log(params, log: Mapping[str, Any], mode=3, **kwargs):
    """:func:`replay` of a log mapping (as :func:`load_log` returns)."""
    return replay(params, *(log[k] for k in LOG_ARRAYS), mode=mode, **kwargs)


# --------------------------------------------------------------------------- the log file

#: What reading a damaged NPZ can raise: numpy's header checks (ValueError), a broken or cut
#: archive (BadZipFile, EOFError, OSError), a damaged compressed member (zlib.error), and
#: flags in a member's header that ask for a compression method or a password that the
#: archive does not have (NotImplementedError, RuntimeError).
_UNREADABLE = (ValueError, OSError, EOFError, zipfile.BadZipFile, zlib.error, NotImplementedError, RuntimeError)


def load_log(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """Reads and checks a controller log (formats.md); float64 arrays.

    Raises:
      InputError(path, array, problem): not a file, not an NPZ, a missing array, a wrong
      shape or type, lengths T that disagree, non-scalar or non-finite angles.
    """
    path = os.fspath(path)
    if not os.path.exists(path):
        raise InputError(path, "", "no such file")
    if not os.path.isfile(path):
        raise InputError(path, "", "not a file")
    try:
        npz = np.load(path, allow_pickle=False)
    except _UNREADABLE as e:
        raise InputError(path, "", f"not an NPZ archive ({type(e).__name__})") from None
    if not isinstance(npz, np.lib.npyio.NpzFile):
        raise InputError(path, "", "not an NPZ archive (a single .npy array?)")
    raw = {}
    with npz:
        for name in LOG_ARRAYS:
            if name not in npz.files:
                raise InputError(path, name, f"missing array (a log holds {', '.join(LOG_ARRAYS)})")
            try:
                raw[name] = npz[name]
            except _UNREADABLE as e:
                raise InputError(path, name, f"cannot read the array ({type(e).__name__})") from None

    out: dict[str, np.ndarray] = {}
    for name, a in raw.items():
        if a.dtype.kind not in "fiu":
            raise InputError(path, name, f"expected numbers, got dtype {a.dtype}")
        out[name] = a.astype(np.float64)

    for name in ("angle_min", "angle_increment"):
        if out[name].size != 1 or out[name].ndim > 1:
            raise InputError(path, name, f"expected a scalar, got shape {list(out[name].shape)}")
        out[name] = out[name].reshape(())
        if not np.isfinite(out[name]):
            raise InputError(path, name, f"must be finite, got {float(out[name])!r}")
    if out["ranges"].ndim != 2:
        raise InputError(path, "ranges", f"expected shape [T, N], got {list(out['ranges'].shape)}")
    for name, width in (("usr_cmd", 3), ("odom_vel", 2)):
        a = out[name]
        if a.ndim != 2 or a.shape[1] != width:
            raise InputError(path, name, f"expected shape [T, {width}], got {list(a.shape)}")
    T = out["ranges"].shape[0]
    for name in ("usr_cmd", "odom_vel"):
        if out[name].shape[0] != T:
            raise InputError(path, name, f"has {out[name].shape[0]} ticks but ranges has {T}")
    return out


def main(args) -> int:
    """The ``replay`` command (``pure_jax.cli``)."""
    from pure_jax.fileio import write_npz
    from pure_jax.params import ControllerParams, defaults, load_params

    values = load_params(args.params) if args.params else defaults()
    log = load_log(args.log)
    if os.path.isdir(args.out):
        raise InputError(args.out, "", "is a directory (--out takes a file name)")
    with jax.enable_x64(True):
        outs = replay_log(ControllerParams(**values), log, mode=args.mode)
        arrays = {k: np.asarray(outs[k], dtype=np.float64) for k in OUTPUT_ARRAYS}
    try:
        write_npz(args.out, **arrays)
    except OSError as e:
        raise InputError(args.out, "", f"cannot write: {e.strerror or e}") from None
    T, N = log["ranges"].shape
    sounded = int(np.count_nonzero(arrays["alarm"]))
    speed = float(np.abs(arrays["vel_cmd"][:, :2]).max()) if T else 0.0
    print(f"replay: {T} ticks x {N} beams, mode {args.mode}: max |vel_cmd xy| {speed:.3f} rad/s, "
          f"alarm on {sounded} ticks -> {args.out}", file=sys.stdout)
    return 0
