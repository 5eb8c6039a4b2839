"""``pure-jax step-response``: the balancing robot's response to a forward velocity step."""
from __future__ import annotations

import time

import jax
import jax.numpy as jnp
import numpy as np

from pure_jax.dynamics import robot as _robot
from pure_jax.dynamics.api import Backend, command
from pure_jax.errors import InputError


def get_backend(name: str) -> Backend:
    from pure_jax import dynamics  # noqa: PLC0415
    if name == "reduced":
        return dynamics.reduced_backend()
    if name == "mjx":
        return dynamics.mjx_backend()
    raise InputError("--backend", "", f"unknown backend {name!r} (reduced or mjx)")


#: The speed-tracking cascade's low-pass values at which :func:`cascade_gain_limit` is reported:
#: the node's default and the one its launch file notes for human tests (facts.md).
CASCADE_EPSILONS = (0.96, 0.8)


def rollout_fn(backend: Backend, n_steps: int, axis: int = 0):
    """A jitted function (speed) -> (v (T,), tilt (T,)) along ``axis`` (0 forward, 1 left):
    nominal rider, no rider torque, no push."""

    def run(speed):
        rider = _robot.nominal_rider()
        s0 = backend.init(rider, jnp.zeros(3))
        cmd = command(speed, 0.0, 0.0) if axis == 0 else command(0.0, speed, 0.0)
        zero = jnp.zeros(2, jnp.float32)

        def body(s, _):
            s = backend.step(s, cmd, zero, zero, rider)
            o = backend.observe(s)
            return s, (o.vel_robot[axis], o.tilt[axis])

        return jax.lax.scan(body, s0, None, length=n_steps)[1]

    return jax.jit(run)


def step_response(backend: Backend | str, speed: float = 0.5, seconds: float = 3.0, axis: int = 0) -> dict:
    """{"t": (T,) s, "v": (T,) m/s, "tilt": (T,) rad} along ``axis`` (0 forward, 1 left), sampled
    at the control rate (the state after each control period; t = (k + 1) dt)."""
    be = get_backend(backend) if isinstance(backend, str) else backend
    n = int(round(seconds / be.dt))
    v, tilt = rollout_fn(be, n, axis)(jnp.float32(speed))
    t = (np.arange(n) + 1) * be.dt
    return {"t": t, "v": np.asarray(v, np.float64), "tilt": np.asarray(tilt, np.float64)}


def _impulse_grows(h, gain: float, epsilon: float, n: int) -> bool:
    """Whether the loop ``c = -gain v`` (one tick late), low-passed ``s = c - epsilon (c - s_prev)``,
    ``v = h * s`` (convolution), kicked by a unit command, is larger over its last quarter than
    its first."""
    v, s_hist, old = np.zeros(n), np.zeros(n), 0.0
    for k in range(n):
        c = -gain * v[k - 1] if k else 1.0
        old = c - epsilon * (c - old)
        s_hist[k] = old
        m = min(k + 1, len(h))
        v[k] = h[:m] @ s_hist[k::-1][:m]
    q = n // 4
    return bool(np.max(np.abs(v[-q:])) > np.max(np.abs(v[:q])))


def cascade_gain_limit(resp: dict, speed: float, epsilon: float, seconds: float = 20.0, tol: float = 0.005) -> float:
    """The largest gain of the node's speed-tracking cascade (``FB_coef * zeta`` forward,
    ``LR_coef * zeta`` sideways) at which the loop it closes around this response is stable.

    With the rider commanding nothing along the axis, the node asks for ``-z v`` (onboard.md
    step 6: the gate is shut only when the robot moves the intended way slower than intended),
    low-passes it (step 7) and the robot answers as in ``resp`` (sampled at the node's rate),
    linearised: its impulse response is the step response's increments over ``speed``. The
    limit is found by bisection on whether a kick dies out within ``seconds``; the robot's
    lean-before-it-moves dip is what bounds it (a response that is a pure delay gives 1)."""
    v = np.asarray(resp["v"], np.float64) / speed
    h = np.diff(np.concatenate([[0.0], v]))
    n = int(round(seconds / float(resp["t"][1] - resp["t"][0])))
    lo, hi = 0.0, 1.0
    while not _impulse_grows(h, hi, epsilon, n):
        lo, hi = hi, 2.0 * hi
        if hi > 1e3:
            return float("inf")
    while hi - lo > tol * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if _impulse_grows(h, mid, epsilon, n) else (mid, hi)
    return 0.5 * (lo + hi)


def summary(resp: dict, speed: float) -> dict:
    """Dip (most negative velocity), peak, final value, 5 % settling time."""
    t, v = np.asarray(resp["t"]), np.asarray(resp["v"])
    band = 0.05 * abs(speed)
    outside = np.nonzero(np.abs(v - speed) > band)[0]
    settle = float(t[outside[-1]]) if len(outside) else 0.0
    if len(outside) and outside[-1] == len(v) - 1:
        settle = float("inf")
    return {"dip": float(v.min()), "peak": float(v.max()), "final": float(v[-1]), "settling_5pct_s": settle,
            "max_tilt": float(np.max(np.abs(resp["tilt"])))}


def rmse(a: dict, b: dict) -> float:
    n = min(len(a["v"]), len(b["v"]))
    return float(np.sqrt(np.mean((np.asarray(a["v"][:n]) - np.asarray(b["v"][:n])) ** 2)))


def _check(args):
    if not np.isfinite(args.speed) or abs(args.speed) > 2.4:
        raise InputError("--speed", "", f"{args.speed} m/s is outside the robot's range (|v| <= 2.4)")
    if not np.isfinite(args.seconds) or not (0.0 < args.seconds <= 120.0):
        raise InputError("--seconds", "", f"{args.seconds} must be in (0, 120]")


def _line(name, s):
    return (f"{name}: dip {s['dip']:+.3f} m/s, peak {s['peak']:.3f}, final {s['final']:.3f} m/s, "
            f"settles (5 %) at {s['settling_5pct_s']:.2f} s, max tilt {np.degrees(s['max_tilt']):.1f} deg")


def main(args) -> int:
    _check(args)
    print(f"step response: {args.backend} backend, {args.speed} m/s for {args.seconds} s", flush=True)
    t0 = time.time()
    resp = step_response(args.backend, args.speed, args.seconds)
    print(_line(args.backend, summary(resp, args.speed)) + f" ({time.time() - t0:.1f} s)", flush=True)
    side = step_response(args.backend, args.speed, args.seconds, axis=1)
    limits = {axis: {str(e): cascade_gain_limit(r, args.speed, e) for e in CASCADE_EPSILONS}
              for axis, r in (("forward", resp), ("sideways", side))}
    for axis, lim in limits.items():
        print(f"speed-tracking cascade stable {axis} for a gain (coef x zeta) below "
              + ", ".join(f"{g:.2f} at epsilon {e}" for e, g in lim.items()), flush=True)
    from pure_jax.fileio import write_json  # noqa: PLC0415
    write_json(args.json, {"t": resp["t"], "v": resp["v"], "tilt": resp["tilt"], "v_sideways": side["v"],
                           "cascade_gain_limit": limits})
    print(f"wrote {args.json}")
    if args.plot:
        other = "mjx" if args.backend == "reduced" else "reduced"
        print(f"step response: {other} backend for the plot", flush=True)
        resp2 = step_response(other, args.speed, args.seconds)
        print(_line(other, summary(resp2, args.speed)), flush=True)
        print(f"RMSE between backends: {rmse(resp, resp2):.4f} m/s "
              f"({100 * rmse(resp, resp2) / max(abs(args.speed), 1e-9):.2f} % of the step)")
        plot({args.backend: resp, other: resp2}, args.speed, args.plot)
        print(f"wrote {args.plot}")
    return 0


def plot(responses: dict, speed: float, path: str) -> None:
    import matplotlib  # noqa: PLC0415
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415
    from pure_jax.fileio import atomic_path  # noqa: PLC0415

    names = list(responses)
    fig, axes = plt.subplots(2, len(names), figsize=(5 * len(names), 6), sharex=True, squeeze=False)
    for j, name in enumerate(names):
        r = responses[name]
        axes[0, j].plot(r["t"], r["v"], label="velocity")
        axes[0, j].axhline(speed, color="k", lw=0.8, ls="--", label="command")
        axes[0, j].set_title(f"{name} backend")
        axes[0, j].set_ylabel("forward velocity (m/s)")
        axes[0, j].legend(loc="lower right")
        axes[1, j].plot(r["t"], np.degrees(r["tilt"]), color="tab:red")
        axes[1, j].set_ylabel("forward body tilt (deg)")
        axes[1, j].set_xlabel("time (s)")
        for ax in axes[:, j]:
            ax.grid(alpha=0.3)
    fig.suptitle(f"{speed} m/s forward step, nominal rider seated, no rider torque")
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)
