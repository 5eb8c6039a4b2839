"""Courses: walls of cardboard boxes, the route a rider means to take, start and finish.

A course file is the YAML of ``formats.md``::

    name: st_narrow
    boxes:
      - {center: [1.20, 0.45], size: [0.40, 0.30], yaw: 0.0}   # m, full side lengths, rad
    start: [0.0, 0.0, 0.0]                                       # x, y, heading
    finish: [[6.0, -1.0], [6.0, 1.0]]                            # a segment
    route: [[0.0, 0.0], [2.0, 0.0], [3.0, 1.2], [6.0, 1.2]]

:func:`load_course` reads and validates one (or a built-in by name) into a :class:`CourseSpec`
(numpy, one course); :func:`to_course` / :func:`stack_courses` turn specs into the padded,
batchable :class:`Course` (jnp) that ``scan`` and ``collisions`` take.

Validation refuses, with an :class:`~pure_jax.errors.InputError` naming the file and the field
(``boxes[3].size``, ``route[2]``, ...): text that is not YAML, a top level that is not a
mapping, missing keys, wrong shapes, values that are not (finite) numbers, non-positive box
sizes, a route of fewer than two points or of zero length, a start whose centre lies inside a
box, and a degenerate finish line. ``name`` is optional (defaults to the file's stem) and a
box's ``yaw`` is optional (defaults to 0); unknown keys are ignored (formats may grow).
A route that runs close to (or even through) boxes is accepted: a course built to test
collisions may want one; :func:`check_course` reports such geometric issues.

Built-in courses live as YAML in ``courses/`` beside this file, written by
``python -m pure_jax.world.build_courses``; :func:`generate_course` builds random courses of
the same style (see ``build_courses``).
"""
from __future__ import annotations

import dataclasses
import math
import os
from typing import NamedTuple, Sequence

import numpy as np

from pure_jax.errors import InputError

BUILTIN_COURSES = ("training", "st_wide", "st_narrow", "zz_wide", "zz_narrow")
STUDY_COURSES = {"STW": "st_wide", "STN": "st_narrow", "ZZW": "zz_wide", "ZZN": "zz_narrow"}
COURSES_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "courses")

#: where padding boxes sit (far outside any course) in a padded :class:`Course`
PAD_BOX_CENTER = 1.0e3
PAD_BOX_HALF = 1.0e-3
#: the robot footprint radius used for route clearance (same as collisions.ROBOT_RADIUS)
ROUTE_CLEARANCE = 0.30


@dataclasses.dataclass(frozen=True, eq=False)
class CourseSpec:
    """One course as read from YAML (numpy, float64).

    boxes: (B, 5) rows [cx, cy, sx, sy, yaw]; sx, sy the full side lengths (m), yaw (rad).
    start: (3,) x, y, heading.  finish: (2, 2) the finish segment.  route: (R, 2), R >= 2.
    source: the file it came from ("" for generated courses).
    """
    name: str
    boxes: np.ndarray
    start: np.ndarray
    finish: np.ndarray
    route: np.ndarray
    source: str = ""

    @property
    def n_boxes(self) -> int:
        return int(self.boxes.shape[0])

    @property
    def route_length(self) -> float:
        return float(np.sum(np.linalg.norm(np.diff(self.route, axis=0), axis=1)))

    def to_yaml_dict(self) -> dict:
        r = lambda v: round(float(v), 4)  # noqa: E731
        return {
            "name": self.name,
            "boxes": [{"center": [r(b[0]), r(b[1])], "size": [r(b[2]), r(b[3])], "yaw": r(b[4])} for b in self.boxes],
            "start": [r(v) for v in self.start],
            "finish": [[r(v) for v in p] for p in self.finish],
            "route": [[r(v) for v in p] for p in self.route],
        }


class Course(NamedTuple):
    """A course as padded jnp arrays (batchable with a leading axis by :func:`stack_courses`).

    Padding boxes have ``box_mask`` False (and sit 1 km away with a 1 mm size, so even code
    that forgets the mask sees nothing); padding route points repeat the last point.
    """
    box_center: "jax.Array"  # (B, 2)  # noqa: F821
    box_half: "jax.Array"    # (B, 2) half side lengths
    box_yaw: "jax.Array"     # (B,)
    box_mask: "jax.Array"    # (B,) bool
    start: "jax.Array"       # (3,)
    finish: "jax.Array"      # (2, 2)
    route: "jax.Array"       # (R, 2)
    route_len: "jax.Array"   # () int32, number of real route points


# --------------------------------------------------------------------------------------------
# reading and validation
# --------------------------------------------------------------------------------------------

def _number(src: str, field: str, v) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise InputError(src, field, f"must be a number, got {v!r}")
    try:
        f = float(v)
    except OverflowError:   # an integer past float range
        raise InputError(src, field, "must be a finite number, got an integer too large for a float") from None
    if not math.isfinite(f):
        raise InputError(src, field, f"must be a finite number, got {v!r}")
    return f


def _vector(src: str, field: str, v, n: int) -> np.ndarray:
    if not isinstance(v, (list, tuple)):
        raise InputError(src, field, f"must be a list of {n} numbers, got {v!r}")
    if len(v) != n:
        raise InputError(src, field, f"must have {n} numbers, got {len(v)}")
    return np.array([_number(src, f"{field}[{i}]", x) for i, x in enumerate(v)], dtype=np.float64)


def _points(src: str, field: str, v, min_len: int) -> np.ndarray:
    if not isinstance(v, (list, tuple)):
        raise InputError(src, field, f"must be a list of [x, y] points, got {v!r}")
    if len(v) < min_len:
        raise InputError(src, field, f"needs at least {min_len} points, got {len(v)}")
    return np.stack([_vector(src, f"{field}[{i}]", p, 2) for i, p in enumerate(v)])


def _obb_contains(boxes: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(B,) True where point p is strictly inside a box."""
    if boxes.shape[0] == 0:
        return np.zeros(0, bool)
    d = p[None, :] - boxes[:, :2]
    c, s = np.cos(boxes[:, 4]), np.sin(boxes[:, 4])
    lx, ly = c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]
    return (np.abs(lx) < boxes[:, 2] / 2) & (np.abs(ly) < boxes[:, 3] / 2)


def parse_course(data, source: str = "<course>", default_name: str = "course") -> CourseSpec:
    """Validates a parsed YAML document (a mapping) and returns its :class:`CourseSpec`."""
    src = source
    if not isinstance(data, dict):
        raise InputError(src, "", f"a course file must be a YAML mapping (name, boxes, start, finish, route), "
                                  f"got {type(data).__name__}")
    for key in ("boxes", "start", "finish", "route"):
        if key not in data:
            raise InputError(src, key, "missing")
    name = data.get("name", default_name)
    if name is None or isinstance(name, (list, dict)):
        raise InputError(src, "name", f"must be text, got {name!r}")
    name = str(name)

    raw_boxes = data["boxes"]
    if raw_boxes is None:
        raw_boxes = []
    if not isinstance(raw_boxes, list):
        raise InputError(src, "boxes", f"must be a list of boxes, got {raw_boxes!r}")
    rows = []
    for i, b in enumerate(raw_boxes):
        f = f"boxes[{i}]"
        if not isinstance(b, dict):
            raise InputError(src, f, f"must be a mapping {{center: [x, y], size: [sx, sy], yaw: rad}}, got {b!r}")
        for key in ("center", "size"):
            if key not in b:
                raise InputError(src, f"{f}.{key}", "missing")
        center = _vector(src, f"{f}.center", b["center"], 2)
        size = _vector(src, f"{f}.size", b["size"], 2)
        if np.any(size <= 0):
            raise InputError(src, f"{f}.size", f"side lengths must be positive, got {b['size']!r}")
        yaw = _number(src, f"{f}.yaw", b.get("yaw", 0.0))
        rows.append([center[0], center[1], size[0], size[1], yaw])
    boxes = np.array(rows, dtype=np.float64).reshape(-1, 5)

    start = _vector(src, "start", data["start"], 3)
    finish = _points(src, "finish", data["finish"], 2)
    if finish.shape[0] != 2:
        raise InputError(src, "finish", f"must be a segment of exactly 2 points, got {finish.shape[0]}")
    if np.linalg.norm(finish[1] - finish[0]) < 1e-3:
        raise InputError(src, "finish", "degenerate finish line: its two points coincide")
    route = _points(src, "route", data["route"], 2)
    if np.sum(np.linalg.norm(np.diff(route, axis=0), axis=1)) < 1e-3:
        raise InputError(src, "route", "has zero length (all points coincide)")
    inside = np.nonzero(_obb_contains(boxes, start[:2]))[0]
    if inside.size:
        raise InputError(src, "start", f"the start position lies inside boxes[{int(inside[0])}]")
    return CourseSpec(name=name, boxes=boxes, start=start, finish=finish, route=route, source=str(source))


def resolve_course_path(path_or_name: str) -> str:
    s = str(path_or_name)
    if s in STUDY_COURSES:
        s = STUDY_COURSES[s]
    if s in BUILTIN_COURSES and not os.path.isfile(s):
        return os.path.join(COURSES_DIR, s + ".yaml")
    return s


def load_course(path_or_builtin_name) -> CourseSpec:
    """Reads a course YAML (or a built-in by name: ``st_wide``, or the study code ``STW``)."""
    import yaml

    path = resolve_course_path(os.fspath(path_or_builtin_name))
    if not os.path.isfile(path):
        raise InputError(path, "", f"no such course file (built-in courses: {', '.join(BUILTIN_COURSES)})")
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(path, "", f"cannot read: {e}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        msg = " ".join(str(e).split())
        raise InputError(path, "", f"not valid YAML: {msg}") from None
    stem = os.path.splitext(os.path.basename(path))[0]
    return parse_course(data, source=path, default_name=stem)


def course_from_name_or_path(x) -> CourseSpec:
    """``load_course`` for a string, identity for a CourseSpec."""
    return x if isinstance(x, CourseSpec) else load_course(x)


# --------------------------------------------------------------------------------------------
# geometry (numpy, exact): route clearance and checks
# --------------------------------------------------------------------------------------------

def _point_segment_dist(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from points p (..., 2) to segments a-b (..., 2), broadcasting."""
    ab = b - a
    t = np.clip(np.sum((p - a) * ab, -1) / np.maximum(np.sum(ab * ab, -1), 1e-18), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1)


def _point_rect_dist(p: np.ndarray, h: np.ndarray) -> np.ndarray:
    q = np.maximum(np.abs(p) - h, 0.0)
    return np.linalg.norm(q, axis=-1)


def segment_box_distances(a: np.ndarray, b: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Exact distance (B,) between the segment a-b and each box (0 where they intersect)."""
    if boxes.shape[0] == 0:
        return np.zeros(0)
    c, s = np.cos(boxes[:, 4]), np.sin(boxes[:, 4])

    def local(p):
        d = p[None, :] - boxes[:, :2]
        return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], -1)

    la, lb = local(a), local(b)
    h = boxes[:, 2:4] / 2
    # Liang-Barsky clip of the segment against the rectangle: non-empty -> intersects
    d = lb - la
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-h - la) / d
        t2 = (h - la) / d
    par = np.abs(d) < 1e-15
    lo = np.where(par, np.where(np.abs(la) <= h, -np.inf, np.inf), np.minimum(t1, t2))
    hi = np.where(par, np.where(np.abs(la) <= h, np.inf, -np.inf), np.maximum(t1, t2))
    tn = np.maximum(np.max(lo, -1), 0.0)
    tf = np.minimum(np.min(hi, -1), 1.0)
    hit = tn <= tf
    corners = np.stack([h * np.array(sg) for sg in ((1, 1), (1, -1), (-1, 1), (-1, -1))], 1)  # (B,4,2)
    dc = _point_segment_dist(corners, la[:, None, :], lb[:, None, :]).min(-1)
    dist = np.minimum(np.minimum(_point_rect_dist(la, h), _point_rect_dist(lb, h)), dc)
    return np.where(hit, 0.0, dist)


def route_clearance(spec: CourseSpec) -> tuple[float, int, int]:
    """(smallest distance between the route polyline and any box, its segment, its box)."""
    if spec.n_boxes == 0:
        return math.inf, -1, -1
    d = np.stack([segment_box_distances(spec.route[i], spec.route[i + 1], spec.boxes)
                  for i in range(len(spec.route) - 1)])
    i, j = np.unravel_index(np.argmin(d), d.shape)
    return float(d[i, j]), int(i), int(j)


def segments_cross(p0, p1, q0, q1) -> bool:
    """Do the segments p0-p1 and q0-q1 intersect (numpy)?"""
    cr = lambda o, a, b: (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])  # noqa: E731
    d1, d2 = cr(q0, q1, p0), cr(q0, q1, p1)
    d3, d4 = cr(p0, p1, q0), cr(p0, p1, q1)
    return bool(d1 * d2 <= 0 and d3 * d4 <= 0 and not (d1 == 0 and d2 == 0))


def check_course(spec: CourseSpec, clearance: float = ROUTE_CLEARANCE) -> list[str]:
    """Geometric problems of a course (empty when fine): route clearance below ``clearance``,
    start not at the first route point, a finish line that the route's last segment misses,
    or a finish line crossed by an earlier route segment."""
    problems = []
    cl, i, j = route_clearance(spec)
    if cl < clearance:
        problems.append(f"route segment {i} passes {cl:.3f} m from boxes[{j}] (< {clearance:.2f} m)")
    if np.linalg.norm(spec.start[:2] - spec.route[0]) > 1e-6:
        problems.append("start is not at the first route point")
    f0, f1 = spec.finish
    if not segments_cross(spec.route[-2], spec.route[-1], f0, f1):
        problems.append("the route's last segment does not cross the finish line")
    for k in range(len(spec.route) - 2):
        if segments_cross(spec.route[k], spec.route[k + 1], f0, f1):
            problems.append(f"route segment {k} crosses the finish line before the end")
            break
    return problems


# --------------------------------------------------------------------------------------------
# padded jnp courses
# --------------------------------------------------------------------------------------------

def to_course(spec: CourseSpec, n_boxes: int | None = None, n_route: int | None = None) -> Course:
    """Pads one spec to ``n_boxes`` boxes and ``n_route`` route points (defaults: its own, at
    least 1 box) and returns a :class:`Course` of jnp float32 arrays."""
    import jax.numpy as jnp

    b, r = spec.n_boxes, len(spec.route)
    n_boxes = max(b, 1) if n_boxes is None else int(n_boxes)
    n_route = r if n_route is None else int(n_route)
    if n_boxes < b or n_route < r:
        raise ValueError(f"course {spec.name!r} has {b} boxes and {r} route points; cannot pad to {n_boxes}, {n_route}")
    center = np.full((n_boxes, 2), PAD_BOX_CENTER)
    half = np.full((n_boxes, 2), PAD_BOX_HALF)
    yaw = np.zeros(n_boxes)
    mask = np.zeros(n_boxes, bool)
    center[:b] = spec.boxes[:, :2]
    half[:b] = spec.boxes[:, 2:4] / 2
    yaw[:b] = spec.boxes[:, 4]
    mask[:b] = True
    route = np.concatenate([spec.route, np.repeat(spec.route[-1:], n_route - r, 0)], 0)
    f32 = lambda x: jnp.asarray(x, jnp.float32)  # noqa: E731
    return Course(box_center=f32(center), box_half=f32(half), box_yaw=f32(yaw), box_mask=jnp.asarray(mask),
                  start=f32(spec.start), finish=f32(spec.finish), route=f32(route),
                  route_len=jnp.asarray(r, jnp.int32))


def stack_courses(specs: Sequence[CourseSpec], n_boxes: int | None = None, n_route: int | None = None) -> Course:
    """Pads every spec to the largest box count and route length (or the given ones) and
    stacks them along a new leading axis."""
    import jax
    import jax.numpy as jnp

    specs = list(specs)
    if not specs:
        raise ValueError("stack_courses needs at least one course")
    nb = max(max(s.n_boxes for s in specs), 1) if n_boxes is None else n_boxes
    nr = max(len(s.route) for s in specs) if n_route is None else n_route
    return jax.tree.map(lambda *xs: jnp.stack(xs), *[to_course(s, nb, nr) for s in specs])


def generate_course(seed: int, family: str) -> CourseSpec:
    """A random course of ``family`` (see ``build_courses.FAMILIES``), deterministic per seed,
    with route clearance >= 0.30 m to every box."""
    from pure_jax.world.build_courses import generate

    return generate(seed, family)


# --------------------------------------------------------------------------------------------
# drawing and the `pure-jax courses` command
# --------------------------------------------------------------------------------------------

def box_corners(boxes: np.ndarray) -> np.ndarray:
    """(B, 4, 2) corners of each box, counter-clockwise."""
    c, s = np.cos(boxes[:, 4]), np.sin(boxes[:, 4])
    h = boxes[:, 2:4] / 2
    loc = np.array([(1, 1), (-1, 1), (-1, -1), (1, -1)], float)[None] * h[:, None, :]
    x = c[:, None] * loc[..., 0] - s[:, None] * loc[..., 1] + boxes[:, None, 0]
    y = s[:, None] * loc[..., 0] + c[:, None] * loc[..., 1] + boxes[:, None, 1]
    return np.stack([x, y], -1)


def plot_courses(specs: Sequence[CourseSpec], path: str) -> None:
    """Draws each course (boxes, route, start with the robot's footprint, finish) in a grid."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Polygon

    from pure_jax.fileio import atomic_path

    specs = list(specs)
    n = len(specs)
    ncols = min(3, n) if n != 4 else 2
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(6.0 * ncols, 4.6 * nrows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_axis_off()
    for ax, spec in zip(axes.flat, specs):
        for poly in box_corners(spec.boxes):
            ax.add_patch(Polygon(poly, closed=True, facecolor="#c8a165", edgecolor="#6b4e23", lw=0.6))
        ax.plot(spec.route[:, 0], spec.route[:, 1], "--", color="tab:blue", lw=1.2, label="route")
        x, y, th = spec.start
        ax.add_patch(Circle((x, y), ROUTE_CLEARANCE, facecolor="none", edgecolor="tab:green", lw=1.2))
        ax.annotate("", xy=(x + 0.45 * math.cos(th), y + 0.45 * math.sin(th)), xytext=(x, y),
                    arrowprops=dict(arrowstyle="->", color="tab:green", lw=1.4))
        ax.plot(spec.finish[:, 0], spec.finish[:, 1], "-", color="tab:red", lw=2.5, label="finish")
        cl = route_clearance(spec)[0]
        ax.set_title(f"{spec.name}: {spec.n_boxes} boxes, route {spec.route_length:.1f} m, "
                     f"clearance {cl:.2f} m", fontsize=10)
        ax.set_aspect("equal")
        ax.grid(True, lw=0.3, alpha=0.5)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        pts = np.concatenate([box_corners(spec.boxes).reshape(-1, 2), spec.route, spec.finish], 0)
        lo, hi = pts.min(0) - 0.5, pts.max(0) + 0.5
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
    axes.flat[0].legend(loc="best", fontsize=8)
    fig.tight_layout()
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


def main(args) -> int:
    """``pure-jax courses [--course C ...] [--plot OUT.png]``."""
    names = list(getattr(args, "course", None) or []) or list(BUILTIN_COURSES)
    specs = [load_course(n) for n in names]
    study = {v: k for k, v in STUDY_COURSES.items()}
    print(f"{'course':<14}{'study':<7}{'boxes':>6}{'route (m)':>11}{'clearance (m)':>15}")
    for s in specs:
        print(f"{s.name:<14}{study.get(s.name, ''):<7}{s.n_boxes:>6}{s.route_length:>11.2f}"
              f"{route_clearance(s)[0]:>15.3f}")
    if getattr(args, "plot", None):
        plot_courses(specs, args.plot)
        print(f"wrote {args.plot}")
    return 0
