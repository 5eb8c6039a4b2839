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


def rollout_fn(backend: Backend, n_steps: int):
    """A jitted function (speed) -> (v (T,), tilt (T,)): nominal rider, no rider torque, no push."""

    def run(speed):
        rider = _robot.nominal_rider()
        s0 = backend.init(rider, jnp.zeros(3))
        cmd = command(speed, 0.0, 0.0)
        zero = jnp.zeros(2, jnp.float32)

        def body(s, _):
            s = backend.step(s, cmd, zero, zero, rider)
            o = backend.observe(s)
            return s, (o.vel_robot[0], o.tilt[0])

        return jax.lax.scan(body, s0, None, length=n_steps)[1]

    return jax.jit(run)


def step_response(backend: Backend | str, speed: float = 0.5, seconds: float = 3.0) -> dict:
    """{"t": (T,) s, "v": (T,) m/s forward, "tilt": (T,) rad forward}, sampled at the control rate
    (the state after each control period; t = (k + 1) dt)."""
    be = get_backend(backend) if isinstance(backend, str) else backend
    n = int(round(seconds / be.dt))
    v, tilt = rollout_fn(be, n)(jnp.float32(speed))
    t = (np.arange(n) + 1) * be.dt
    return {"t": t, "v": np.asarray(v, np.float64), "tilt": np.asarray(tilt, np.float64)}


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
    from pure_jax.fileio import write_json  # noqa: PLC0415
    write_json(args.json, {"t": resp["t"], "v": resp["v"], "tilt": resp["tilt"]})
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
