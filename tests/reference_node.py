"""An independent reference of the onboard node, and synthetic corridor logs.

``node_tick`` is written straight from shared/spec/onboard.md as the node would run it:
plain Python floats (float64), a loop over the beams, IEEE arithmetic (1/0 = inf,
0 * inf = NaN), if/else for every test. It shares no code with pure_jax.papf. Where
onboard.md leaves a choice open it follows the choices documented in
pure_jax/papf/controller.py (empty scan = every beam NaN; pass-through stores usr in the
memory; a non-finite memory is stored as 0).

``corridor_log`` ray-casts a robot driving along a corridor (walls, a doorway, a box, an
end wall), with the speed lagging the command, a stretch of exactly zero odom and usr, NaN
dropouts, +inf beams, zero and -inf beams, and one all-NaN scan.
"""
from __future__ import annotations

import math

import numpy as np

DEFAULTS = dict(max_speed=1.0, ball_radius=0.1143, eta=5.0, zeta=1.0, epsilon=0.96, FB_coef=0.25,
                LR_coef=1.0, spin_thre_upper=0.0, spin_thre_lower=0.0, alarm_thre_upper=0.33,
                alarm_thre_lower=0.25, alarm_volume=1.0, dist_thre_upper=2.0, dist_thre_padding=0.2)


def _div(a, b):
    """IEEE a / b (Python raises on / 0)."""
    if b == 0:
        if a == 0 or math.isnan(a):
            return math.nan
        return math.copysign(math.inf, a) * math.copysign(1.0, b)
    return a / b


def _clip(x, lo, hi):
    """C++-style std::min(std::max(x, lo), hi): NaN passes through."""
    if math.isnan(x):
        return x
    return min(max(x, lo), hi)


def _pad(p, r, ry, c):
    if abs(ry) <= 0.2 and c >= 0:
        r -= p["dist_thre_padding"] + 0.1
    elif abs(ry) <= 0.2 and c < 0:
        r -= p["dist_thre_padding"]
    return r


def node_tick(p, old, ranges, angle_min, angle_increment, usr, odom, mode, override=False):
    """One tick. Returns (new_old, vel_cmd(3), ideal(2), corrected(2), smoothed(2), alarm)."""
    p = {**DEFAULTS, **p}
    br = p["ball_radius"]
    M = p["max_speed"] / br
    ux, uy, uz = (float(u) for u in usr)
    vx, vy = float(odom[0]) / br, float(odom[1]) / br
    ranges = [float(r) for r in ranges]
    angles = [angle_min + i * angle_increment for i in range(len(ranges))]
    empty = all(math.isnan(r) for r in ranges)

    # ---- alarm: critical point of smallest padded range
    dc, ac = 7.0, 0.0
    for a, r in zip(angles, ranges):
        c, s = math.cos(a), math.sin(a)
        rp = _pad(p, r, s * r, c)
        if rp < dc:
            dc, ac = rp, a
    up = p["alarm_thre_upper"]
    if abs(math.sin(ac) * dc) <= 0.15 and math.cos(ac) * ux > 0:
        up *= abs(ux / M) + 1.2
    elif abs(math.cos(ac) * dc) <= 0.5 and math.sin(ac) * uy > 0:
        up *= 4 * abs(uy / M) + 1
    volume = _clip(_div(up - dc, up - p["alarm_thre_lower"]), 0.0, p["alarm_volume"])
    alarm = volume if volume > 0.05 else 0.0
    if mode not in (1, 3):
        alarm = 0.0

    if mode not in (2, 3) or empty or override:
        out = [ux, uy, uz]
        ideal = corrected = smoothed = [ux, uy]
        new_old = [u if math.isfinite(u) else 0.0 for u in (ux, uy)]
    else:
        # 1. influence radius
        s_norm = math.sqrt(vx * vx + vy * vy) / M
        thr = p["dist_thre_upper"] * (s_norm + 0.5)
        fx = fy = 0.0
        nx = ny = 0
        d_cw = d_ccw = 7.0
        for a, r in zip(angles, ranges):
            c, s = math.cos(a), math.sin(a)
            rx, ry = c * r, s * r
            r = _pad(p, r, ry, c)
            # spin samples (raw rx, ry; padded r < 7)
            if r < 7.0:
                if (0.1 < rx < 0.4 and s < 0) or (-0.4 < rx < -0.1 and s > 0):
                    d_cw = min(d_cw, abs(ry))
                if (0.1 < rx < 0.4 and s > 0) or (-0.4 < rx < -0.1 and s < 0):
                    d_ccw = min(d_ccw, abs(ry))
            # 3. participation and strips
            if math.isnan(r) or not r <= thr:
                continue
            d = _div(1.0, r) - 1.0 / thr
            m = p["eta"] * (d * d)
            if abs(ry) <= 0.15 and c * ux > 0:
                fx += c * (-p["FB_coef"] * m)
                nx += 1
            if abs(rx) <= 0.5 and s * uy > 0:
                fy += s * (-p["LR_coef"] * m)
                ny += 1
        # 4.
        fx = _clip(fx / (nx + 1), -1.0, 1.0)
        fy = _clip(fy / (ny + 1), -1.0, 1.0)
        # 5.
        ix = ux + fx * abs(ux)
        iy = uy + fy * abs(uy)
        # 6.
        zx = p["FB_coef"] * p["zeta"]
        zy = p["LR_coef"] * p["zeta"]
        if vx * ix > 0 and abs(vx) < abs(ix):
            zx = 0.0
        if vy * iy > 0 and abs(vy) < abs(iy):
            zy = 0.0
        cx = ix - zx * (vx - ix)
        cy = iy - zy * (vy - iy)
        # 7.
        sx = cx - p["epsilon"] * (cx - old[0])
        sy = cy - p["epsilon"] * (cy - old[1])
        # 8. spin
        scale = 1.0
        lo, hi = p["spin_thre_lower"], p["spin_thre_upper"]
        if abs(uz) > 0.05 * M:
            if uz < 0 and d_cw <= hi:
                scale = _clip(_div(d_cw - lo, hi - lo), 0.0, 1.0)
            elif uz > 0 and d_ccw <= hi:
                scale = _clip(_div(d_ccw - lo, hi - lo), 0.0, 1.0)
        out = [sx, sy, uz * scale]
        ideal, corrected, smoothed = [ix, iy], [cx, cy], [sx, sy]
        new_old = [v if math.isfinite(v) else 0.0 for v in (sx, sy)]

    def sent(v):
        return [0.0 if math.isnan(x) else x for x in v]

    return new_old, sent(out), sent(ideal), sent(corrected), sent(smoothed), alarm


def node_replay(p, log, mode, override=None):
    """The reference over a whole log: dict of numpy arrays as formats.md's replay output."""
    T = log["ranges"].shape[0]
    old = [0.0, 0.0]
    res = {k: [] for k in ("vel_cmd", "force_ideal", "force_corrected", "force_smoothed", "alarm")}
    amin, inc = float(log["angle_min"]), float(log["angle_increment"])
    for t in range(T):
        ov = bool(override[t]) if override is not None else False
        old, out, ideal, corr, smooth, alarm = node_tick(p, old, log["ranges"][t], amin, inc, log["usr_cmd"][t],
                                                         log["odom_vel"][t], mode, ov)
        for k, v in zip(res, (out, ideal, corr, smooth, alarm)):
            res[k].append(v)
    return {k: np.asarray(v, dtype=np.float64) for k, v in res.items()}


# --------------------------------------------------------------------------- corridor logs

def _segments(w=1.1):
    """Corridor walls (world frame, m): y = +-w with a doorway in the left wall at
    x in [3, 4], a box jutting from the right wall at x in [4.8, 5.2], an end wall at x = 7."""
    segs = [((-1.0, w), (3.0, w)), ((4.0, w), (8.0, w)),                  # left wall, doorway
            ((3.0, w), (3.0, w + 0.8)), ((4.0, w), (4.0, w + 0.8)),       # door jambs
            ((-1.0, -w), (8.0, -w)),                                       # right wall
            ((4.8, -w), (4.8, -0.45)), ((4.8, -0.45), (5.2, -0.45)), ((5.2, -0.45), (5.2, -w)),  # box
            ((7.0, -w), (7.0, w)), ((-1.0, -w), (-1.0, w))]               # end walls
    return np.asarray(segs, dtype=np.float64)


def raycast(pose, angles, max_range=7.0):
    x, y, yaw = pose
    segs = _segments()
    a = angles + yaw
    dx, dy = np.cos(a)[:, None], np.sin(a)[:, None]
    p0, p1 = segs[:, 0], segs[:, 1]
    ex, ey = (p1 - p0)[:, 0][None], (p1 - p0)[:, 1][None]
    wx, wy = (p0[:, 0] - x)[None], (p0[:, 1] - y)[None]
    den = dx * ey - dy * ex
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (wx * ey - wy * ex) / den
        u = (wx * dy - wy * dx) / den
    hit = (np.abs(den) > 1e-12) & (t > 0) & (u >= 0) & (u <= 1)
    t = np.where(hit, t, np.inf).min(axis=1)
    return np.where(t <= max_range, t, max_range)


def corridor_log(n_ticks=480, n_beams=180, seed=0, ball_radius=0.1143, max_speed=1.0, dt=0.025):
    """A synthetic controller log (formats.md) along the corridor; float32 ranges as a robot's."""
    rng = np.random.default_rng(seed)
    M = max_speed / ball_radius
    angle_min, inc = -math.pi, 2 * math.pi / n_beams
    angles = angle_min + inc * np.arange(n_beams)
    t = np.arange(n_ticks)
    # rider lean (lx, ly, az) in [-1, 1]: forward with weaving, a full stop, then on to the end wall
    lx = np.clip(0.35 + 0.25 * np.sin(t / 37.0), 0, 1)
    ly = 0.35 * np.sin(t / 23.0)
    az = 0.5 * np.sin(t / 17.0) * (np.abs(np.sin(t / 17.0)) > 0.3)
    lx[n_ticks - 60:] = -0.4  # backs away from the end wall
    usr = M * np.stack([lx, ly, -az], axis=1)
    stop = slice(int(0.35 * n_ticks), int(0.35 * n_ticks) + 40)
    usr[stop] = 0.0
    # the robot follows with a lag (sometimes slower, sometimes faster than asked)
    pose = np.array([0.0, 0.0, 0.0])
    v = np.zeros(2)
    odom = np.zeros((n_ticks, 2))
    ranges = np.zeros((n_ticks, n_beams))
    for k in range(n_ticks):
        ranges[k] = raycast(pose, angles)
        if stop.start <= k < stop.stop:
            v[:] = 0.0
        odom[k] = v
        target = usr[k, :2] * ball_radius * 0.9
        v = v + (target - v) * 0.15
        yaw_rate = usr[k, 2] * ball_radius * 0.5
        c, s = math.cos(pose[2]), math.sin(pose[2])
        pose = pose + dt * np.array([c * v[0] - s * v[1], s * v[0] + c * v[1], yaw_rate])
        pose[1] = np.clip(pose[1], -0.5, 0.5)
        pose[0] = min(pose[0], 6.5)
    odom += rng.normal(0, 0.01, odom.shape) * (np.abs(odom) > 0)  # exact zeros stay exact
    # sensor effects
    ranges[rng.random(ranges.shape) < 0.05] = np.nan
    ranges[rng.random(ranges.shape) < 0.02] = np.inf
    far = ranges >= 7.0
    ranges[far & (rng.random(ranges.shape) < 0.5)] = np.inf  # no return within range
    ranges[rng.random(ranges.shape) < 0.0005] = 0.0
    ranges[rng.random(ranges.shape) < 0.001] = -np.inf
    ranges[n_ticks // 2] = np.nan         # one all-NaN scan: empty
    return {"ranges": ranges.astype(np.float32), "angle_min": np.float64(angle_min),
            "angle_increment": np.float64(inc), "usr_cmd": usr, "odom_vel": odom}
