"""Builds the box-wall courses: the built-in YAML files and random courses of the same style.

Run ``python -m pure_jax.world.build_courses`` to (re)write ``courses/*.yaml``.

How a course is built (:func:`corridor`): a centre line (the route) and a path width. Each
wall's face is the centre line offset by half the width (mitred at the corners), so the path
width is measured between box faces. Along each face the wall is a row of individual
cardboard boxes, about 0.40 m along the wall and 0.30 m deep (a face segment of length S gets
round(S / 0.40) boxes of equal length), each one obstacle for collision accounting. At the
outside of a turn (over 25 degrees) a 0.30 x 0.30 corner box closes the wall; at the inside the next row's first box holds the
corner and the incoming row stops 5 cm short of it (behind the face the rows overlap), so that
grazing an inside corner touches one box, not two. A narrowing (a "pinch") pushes the box(es) nearest a point of the
route inwards on each side, so that the gap between the two faces there is the narrowing's
width. The walls end at the finish line, which spans the path across its end; the route runs
on 0.6 m past it (so the rider crosses it) and starts at the start pose.

Built-in courses (the study's, facts.md):
- ``training``: a 1.0 m corridor with one left turn.
- ``st_wide`` / ``st_narrow``: S-turns, a 0.80 / 0.70 m path with four 90-degree turns
  (left, right, right, left).
- ``zz_wide`` / ``zz_narrow``: a 0.90 m zigzag (four legs at +-40 degrees between straight
  entry and exit) with a narrowing of 0.70 / 0.65 m in the middle of each leg.

Random families (:func:`generate`): ``corridor``, ``turns``, ``narrowing``, ``doorway``,
``obstacle``, ``st``, ``zz``; each is deterministic per seed, rotated to a random heading, and
retried until its route keeps at least 0.30 m from every box (plus a small margin).
"""
from __future__ import annotations

import math
import os
import sys

import numpy as np

from pure_jax.world.course import (BUILTIN_COURSES, COURSES_DIR, ROUTE_CLEARANCE, CourseSpec, check_course,
                                   parse_course)

BOX_LEN = 0.40     # along the wall
BOX_DEPTH = 0.30   # across the wall
INNER_GAP = 0.05   # m the incoming row stops short of an inside corner (the next row's box holds it)
OVERRUN = 0.60     # route beyond the finish line
BACK = 0.40        # walls start this far behind the start
FAMILIES = ("corridor", "turns", "narrowing", "doorway", "obstacle", "st", "zz")
MARGIN = 0.005     # generated courses keep ROUTE_CLEARANCE + MARGIN


def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def _left(u):
    return np.array([-u[1], u[0]])


def _offset(pts: np.ndarray, off: float) -> np.ndarray:
    """The polyline offset by ``off`` to its left, mitred at the vertices."""
    dirs = [_unit(pts[i + 1] - pts[i]) for i in range(len(pts) - 1)]
    out = [pts[0] + off * _left(dirs[0])]
    for i in range(1, len(pts) - 1):
        a, b = _left(dirs[i - 1]), _left(dirs[i])
        out.append(pts[i] + off * (a + b) / (1.0 + a @ b))
    out.append(pts[-1] + off * _left(dirs[-1]))
    return np.array(out)


def _box(center, u, length, depth):
    return [center[0], center[1], length, depth, math.atan2(u[1], u[0])]


def _wall(face: np.ndarray, side: int) -> tuple[list, list]:
    """Boxes along a face polyline; ``side`` +1: the wall lies to the face's left, -1: right.
    Returns (boxes, outward normals)."""
    boxes, normals = [], []
    n_seg = len(face) - 1
    for i in range(n_seg):
        a, b = face[i], face[i + 1]
        seg = b - a
        s = float(np.linalg.norm(seg))
        if s < 1e-6:
            continue
        u = seg / s
        # the turn into the next face segment, signed toward the wall's own side (> 0: inside)
        turn = 0.0
        if i + 1 < n_seg:
            u2 = _unit(face[i + 2] - face[i + 1])
            turn = side * (u[0] * u2[1] - u[1] * u2[0])
        if turn > math.sin(math.radians(25)):
            # inside of a turn: the next row's first box holds the corner; this row stops
            # INNER_GAP short of it, so that grazing the corner touches one box, not two
            s -= INNER_GAP
        o = side * _left(u)
        n = max(1, int(round(s / BOX_LEN)))
        ln = s / n
        for k in range(n):
            c = a + u * (k + 0.5) * ln + o * BOX_DEPTH / 2
            boxes.append(_box(c, u, ln, BOX_DEPTH))
            normals.append(o)
        # corner box on the outside of a turn: the wall turns away from its own side by more
        # than 25 degrees (below that the wedge behind the two rows is too thin to matter)
        if turn < -math.sin(math.radians(25)):
            o2 = side * _left(u2)
            w = _unit(o + o2)
            e1 = np.array([w[0] * math.cos(math.pi / 4) - w[1] * math.sin(math.pi / 4),
                           w[0] * math.sin(math.pi / 4) + w[1] * math.cos(math.pi / 4)])
            boxes.append(_box(b + w * BOX_DEPTH / math.sqrt(2), e1, BOX_DEPTH, BOX_DEPTH))
            normals.append(None)
    return boxes, normals


def _arclen(route: np.ndarray, p: np.ndarray) -> tuple[float, float]:
    """(arc length along the route of the point nearest p, distance to it)."""
    best = (0.0, math.inf)
    s0 = 0.0
    for i in range(len(route) - 1):
        a, b = route[i], route[i + 1]
        ab = b - a
        L = float(np.linalg.norm(ab))
        t = float(np.clip((p - a) @ ab / (L * L), 0.0, 1.0))
        d = float(np.linalg.norm(p - (a + t * ab)))
        if d < best[1]:
            best = (s0 + t * L, d)
        s0 += L
    return best


def corridor(name: str, core, width: float, pinches=(), overrun: float = OVERRUN, back: float = BACK,
             extra_boxes=(), route=None) -> CourseSpec:
    """A box-walled path along the polyline ``core`` (its last point is the finish).

    pinches: (arc length along core, gap left face, gap right face, n boxes): the n boxes
    nearest that point on each side are pushed in so their faces lie that far from the centre.
    extra_boxes: further [cx, cy, sx, sy, yaw] rows. route: the route through the core's
    corridor when it is not the centre line (ends at the finish; overrun is added).
    """
    core = np.asarray(core, float)
    hw = width / 2
    u0 = _unit(core[1] - core[0])
    wall_line = np.concatenate([[core[0] - back * u0], core[1:]], 0)
    boxes_l, n_l = _wall(_offset(wall_line, hw), +1)
    boxes_r, n_r = _wall(_offset(wall_line, -hw), -1)
    for s_p, gl, gr, nb in pinches:
        for boxes, normals, g in ((boxes_l, n_l, gl), (boxes_r, n_r, gr)):
            cand = [(abs(_arclen(core, np.array(b[:2]))[0] - s_p), i) for i, (b, o) in enumerate(zip(boxes, normals))
                    if o is not None]
            for _, i in sorted(cand)[:nb]:
                o = normals[i]
                boxes[i][0] -= o[0] * (hw - g)
                boxes[i][1] -= o[1] * (hw - g)
    boxes = np.array(boxes_l + boxes_r + [list(b) for b in extra_boxes], float).reshape(-1, 5)
    path = core if route is None else np.asarray(route, float)
    ue = _unit(path[-1] - path[-2])
    # the finish point itself is no route vertex: the last segment runs on across the line
    full_route = np.concatenate([path[:-1], [path[-1] + overrun * ue]], 0)
    fin_n = _left(_unit(core[-1] - core[-2]))
    finish = np.array([core[-1] + (hw + BOX_DEPTH) * fin_n, core[-1] - (hw + BOX_DEPTH) * fin_n])
    start = np.array([path[0][0], path[0][1], math.atan2(*(path[1] - path[0])[::-1])])
    return CourseSpec(name=name, boxes=boxes, start=start, finish=finish, route=full_route)


def _polyline(start_heading: float, legs) -> np.ndarray:
    """Points from the origin along legs [(turn before the leg, rad), length]."""
    pts = [np.zeros(2)]
    h = start_heading
    for turn, length in legs:
        h += turn
        pts.append(pts[-1] + length * np.array([math.cos(h), math.sin(h)]))
    return np.array(pts)


def _cum(core: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(core, axis=0), axis=1))])


# --------------------------------------------------------------------------------------------
# the built-in courses
# --------------------------------------------------------------------------------------------

def training() -> CourseSpec:
    return corridor("training", [(0, 0), (4.0, 0), (4.0, 3.0)], 1.0)


ST_CORE = [(0, 0), (3.0, 0), (3.0, 2.4), (5.4, 2.4), (5.4, 0.0), (8.4, 0.0)]


def st(name: str, width: float) -> CourseSpec:
    return corridor(name, ST_CORE, width)


ZZ_ANGLE = math.radians(40)


def zz(name: str, gap: float, width: float = 0.90) -> CourseSpec:
    a, leg = ZZ_ANGLE, 2.4
    core = _polyline(0.0, [(0.0, 1.2), (a, leg), (-2 * a, leg), (2 * a, leg), (-2 * a, leg), (a, 1.2)])
    s = _cum(core)
    pinches = [((s[i] + s[i + 1]) / 2, gap / 2, gap / 2, 1) for i in range(1, 5)]
    return corridor(name, core, width, pinches=pinches)


def builtin_specs() -> dict[str, CourseSpec]:
    return {
        "training": training(),
        "st_wide": st("st_wide", 0.80),
        "st_narrow": st("st_narrow", 0.70),
        "zz_wide": zz("zz_wide", 0.70),
        "zz_narrow": zz("zz_narrow", 0.65),
    }


# --------------------------------------------------------------------------------------------
# random courses
# --------------------------------------------------------------------------------------------

def _rotate(spec: CourseSpec, theta: float, name: str) -> CourseSpec:
    c, s = math.cos(theta), math.sin(theta)
    R = np.array([[c, -s], [s, c]])
    boxes = spec.boxes.copy()
    boxes[:, :2] = boxes[:, :2] @ R.T
    boxes[:, 4] = np.mod(boxes[:, 4] + theta + math.pi, 2 * math.pi) - math.pi
    start = spec.start.copy()
    start[:2] = R @ start[:2]
    start[2] = math.remainder(start[2] + theta, 2 * math.pi)
    return CourseSpec(name=name, boxes=boxes, start=start, finish=spec.finish @ R.T, route=spec.route @ R.T)


def _cross_wall(x: float, y0: float, y1: float) -> list:
    """Boxes across a corridor along x = const from y0 to y1 (long side along y)."""
    span = y1 - y0
    if span < 0.08:
        return []
    n = max(1, int(round(span / BOX_LEN)))
    ln = span / n
    return [[x, y0 + (k + 0.5) * ln, ln, BOX_DEPTH, math.pi / 2] for k in range(n)]


def _one(rng: np.random.Generator, family: str, name: str) -> CourseSpec:
    U = rng.uniform
    if family == "corridor":
        L = U(5.0, 12.0)
        bend = U(-0.15, 0.15)
        core = _polyline(0.0, [(0.0, L / 2), (bend, L / 2)])
        return corridor(name, core, U(0.75, 1.3))
    if family == "turns":
        n = int(rng.integers(2, 6))
        legs = [(0.0, U(1.8, 3.2))]
        for _ in range(n):
            legs.append((float(rng.choice([-1, 1])) * U(math.radians(30), math.radians(90)), U(1.8, 3.0)))
        return corridor(name, _polyline(0.0, legs), U(0.75, 1.0))
    if family == "narrowing":
        n_turn = int(rng.integers(0, 3))
        legs = [(0.0, U(3.0, 5.0) if n_turn else U(5.0, 8.0))] + [(float(rng.choice([-1, 1])) * U(0.3, 0.8), U(2.5, 4.0)) for _ in range(n_turn)]
        core = _polyline(0.0, legs)
        width = U(0.85, 1.0)
        s = _cum(core)
        pinches = []
        for _ in range(int(rng.integers(1, 4))):
            i = int(rng.integers(0, len(core) - 1))
            sp = U(s[i] + 0.9, s[i + 1] - 0.9)
            gap = U(0.62, 0.80)
            gl = U(ROUTE_CLEARANCE + 0.01, gap - ROUTE_CLEARANCE - 0.01)
            pinches.append((sp, gl, gap - gl, int(rng.integers(1, 4))))
        return corridor(name, core, width, pinches=pinches)
    if family == "doorway":
        W, L = U(1.6, 2.4), U(6.0, 10.0)
        n_door = int(rng.integers(1, 3))
        xs = np.sort(U(2.2, L - 1.8, n_door))
        if n_door == 2 and xs[1] - xs[0] < 2.4:
            xs = xs[:1]
        extra, route = [], [np.zeros(2)]
        for x in xs:
            g = U(0.70, 0.90)
            yd = U(-(W / 2 - g / 2 - 0.02), W / 2 - g / 2 - 0.02)
            extra += _cross_wall(x, -W / 2, yd - g / 2) + _cross_wall(x, yd + g / 2, W / 2)
            route += [np.array([x - 0.9, yd]), np.array([x + 0.9, yd])]
        route.append(np.array([L, 0.0]))
        return corridor(name, [(0, 0), (L, 0)], W, extra_boxes=extra, route=np.array(route))
    if family == "obstacle":
        W, L = U(1.8, 2.4), U(7.0, 11.0)
        n_obs = int(rng.integers(1, 4))
        xs = np.sort(U(2.2, L - 1.8, n_obs))
        xs = xs[np.concatenate([[True], np.diff(xs) > 2.6])]
        extra, route = [], [np.zeros(2)]
        for x in xs:
            yo = U(-0.35, 0.35)
            yaw = U(-math.pi, math.pi)
            obs = [[x, yo, BOX_LEN, BOX_DEPTH, yaw]]
            if rng.random() < 0.5:  # a two-box cluster
                obs.append([x + 0.30 * math.cos(yaw + 0.3), yo + 0.30 * math.sin(yaw + 0.3), BOX_LEN, BOX_DEPTH,
                            yaw + U(-0.5, 0.5)])
            ext = max(abs(b[1] - yo) for b in obs) + 0.26
            side = 1.0 if yo < 0 else -1.0
            ypass = ((yo + side * ext) + side * W / 2) / 2
            extra += obs
            route += [np.array([x - 1.1, ypass]), np.array([x + 1.1, ypass])]
        route.append(np.array([L, 0.0]))
        return corridor(name, [(0, 0), (L, 0)], W, extra_boxes=extra, route=np.array(route))
    if family == "st":
        width = U(0.70, 0.85)
        legs = [(0.0, U(2.4, 3.4))]
        for sign in (1, -1, -1, 1):
            legs.append((sign * U(math.radians(60), math.radians(90)), U(2.0, 2.8)))
        legs[-1] = (legs[-1][0], U(2.4, 3.2))
        return corridor(name, _polyline(0.0, legs), width)
    if family == "zz":
        a = U(math.radians(30), math.radians(50))
        n = int(rng.integers(3, 6))
        legs = [(0.0, U(0.9, 1.5)), (a, U(2.0, 2.8))]
        for k in range(1, n):
            legs.append(((-2 * a) if k % 2 else (2 * a), U(2.0, 2.8)))
        legs.append(((a if n % 2 == 0 else -a), U(0.9, 1.5)))
        core = _polyline(0.0, legs)
        s = _cum(core)
        gap = U(0.63, 0.75)
        pinches = [((s[i] + s[i + 1]) / 2, gap / 2, gap / 2, 1) for i in range(1, n + 1)]
        return corridor(name, core, U(0.85, 0.95), pinches=pinches)
    raise ValueError(f"unknown course family {family!r} (families: {', '.join(FAMILIES)})")


def generate(seed: int, family: str) -> CourseSpec:
    """A random course of ``family``, deterministic per seed, route clearance >= 0.30 m."""
    if family not in FAMILIES:
        raise ValueError(f"unknown course family {family!r} (families: {', '.join(FAMILIES)})")
    fam = FAMILIES.index(family)
    name = f"{family}_{int(seed)}"
    for attempt in range(200):
        rng = np.random.default_rng([int(seed) & 0xFFFFFFFF, fam, attempt])
        spec = _one(rng, family, name)
        spec = _rotate(spec, float(rng.uniform(-math.pi, math.pi)), name)
        spec = parse_course(spec.to_yaml_dict(), source=f"<generated {name}>", default_name=name)  # rounded, valid
        spec = CourseSpec(name=spec.name, boxes=spec.boxes, start=spec.start, finish=spec.finish,
                          route=spec.route, source="")
        if not check_course(spec, ROUTE_CLEARANCE + MARGIN):
            return spec
    raise RuntimeError(f"could not generate a valid {family} course for seed {seed}")


# --------------------------------------------------------------------------------------------
# writing YAML
# --------------------------------------------------------------------------------------------

def _f(v: float) -> str:
    s = f"{float(v):.4f}".rstrip("0").rstrip(".")
    return "0.0" if s in ("-0", "0", "") else (s if "." in s else s + ".0")


def to_yaml_text(spec: CourseSpec, comment: str = "") -> str:
    lines = []
    if comment:
        lines += [f"# {c}" for c in comment.splitlines()]
    lines.append(f"name: {spec.name}")
    lines.append("boxes:")
    for b in spec.boxes:
        lines.append(f"  - {{center: [{_f(b[0])}, {_f(b[1])}], size: [{_f(b[2])}, {_f(b[3])}], yaw: {_f(b[4])}}}")
    lines.append(f"start: [{', '.join(_f(v) for v in spec.start)}]")
    lines.append(f"finish: [[{_f(spec.finish[0, 0])}, {_f(spec.finish[0, 1])}], "
                 f"[{_f(spec.finish[1, 0])}, {_f(spec.finish[1, 1])}]]")
    lines.append("route: [" + ", ".join(f"[{_f(p[0])}, {_f(p[1])}]" for p in spec.route) + "]")
    return "\n".join(lines) + "\n"


DESCRIPTIONS = {
    "training": "training course: a 1.0 m corridor of boxes with one left turn",
    "st_wide": "S-turn course, wide: a 0.80 m path (between box faces) with four 90-degree turns",
    "st_narrow": "S-turn course, narrow: a 0.70 m path (between box faces) with four 90-degree turns",
    "zz_wide": "zigzag course, wide: a 0.90 m path, four legs at +-40 deg, a 0.70 m narrowing in each leg",
    "zz_narrow": "zigzag course, narrow: a 0.90 m path, four legs at +-40 deg, a 0.65 m narrowing in each leg",
}


def main(argv=None) -> int:
    from pure_jax.fileio import write_text
    from pure_jax.world.course import load_course, route_clearance

    out_dir = (argv or sys.argv[1:] or [COURSES_DIR])[0]
    for name, spec in builtin_specs().items():
        assert name in BUILTIN_COURSES
        comment = (f"{DESCRIPTIONS[name]}\ngenerated by `python -m pure_jax.world.build_courses`; "
                   f"edit that script, not this file")
        path = os.path.join(out_dir, name + ".yaml")
        write_text(path, to_yaml_text(spec, comment))
        back = load_course(path)
        problems = check_course(back)
        print(f"{name:<11} {back.n_boxes:3d} boxes, route {back.route_length:5.2f} m, "
              f"clearance {route_clearance(back)[0]:.3f} m{'  PROBLEMS: ' + '; '.join(problems) if problems else ''}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
