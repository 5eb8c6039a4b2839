"""The route polyline's geometry, shared by the loop's progress metric and the rider.

A course's route is a polyline of ``route_len`` valid points (padded to a fixed length so that
courses stack). :func:`from_course` computes its segments once per rollout; :func:`point_at`
gives the point at an arc length, :func:`project` the arc length of the route point nearest a
position within a window of arc length (the rider's progress), and :func:`progress` the arc
length of the nearest point of the whole route (the loop's progress metric, Tc's finish and
the unfinished fraction).

Sums over a point's two coordinates are :func:`pure_jax.reductions.sum` so that a trial's
figures do not depend on the size of the batch it runs in.
"""
from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp

from pure_jax import reductions

#: Segments shorter than this (m) are skipped: a repeated point adds no direction.
MIN_SEGMENT = 1e-6


class Route(NamedTuple):
    """A route's segments (S = the padded number of points less one)."""
    a: jax.Array        # (S, 2) segment starts
    dir: jax.Array      # (S, 2) unit directions (0 for a skipped or padding segment)
    cum: jax.Array      # (S + 1,) arc length at each point
    valid: jax.Array    # (S,) bool: a segment of the route (not padding, not of zero length)
    last: jax.Array     # () int32: index of the last valid segment (0 if none)


def from_course(course) -> Route:
    """The segments of ``course.route`` (its first ``course.route_len`` points)."""
    pts = jnp.asarray(course.route, jnp.float32)
    n = jnp.asarray(course.route_len, jnp.int32)
    a, b = pts[:-1], pts[1:]
    vec = b - a
    length = jnp.sqrt(reductions.sum(vec * vec, axis=-1))
    idx = jnp.arange(a.shape[0])
    valid = (idx < n - 1) & (length > MIN_SEGMENT)
    length = jnp.where(valid, length, 0.0)
    d = jnp.where(valid[:, None], vec / jnp.maximum(length, MIN_SEGMENT)[:, None], 0.0)
    # the arc lengths added one segment after another: a fixed order of adds whatever the batch
    # (under vmap jnp.cumsum is a reduce-window whose rounding changed with the batch size)
    cum = [jnp.zeros((), jnp.float32)]
    for i in range(length.shape[0]):
        cum.append(cum[-1] + length[i])
    cum = jnp.stack(cum)
    last = jnp.max(jnp.where(valid, idx, 0))
    return Route(a, d, cum, valid, last)


def length(r: Route) -> jax.Array:
    """The route's length (m)."""
    return r.cum[-1]


def segment_at(r: Route, s) -> jax.Array:
    """Index of the valid segment whose start is the last one at or before arc length ``s``
    (the first valid segment before the start)."""
    starts = jnp.where(r.valid & (r.cum[:-1] <= s), jnp.arange(r.a.shape[0]), -1)
    i = jnp.max(starts)
    return jnp.where(i < 0, jnp.argmax(r.valid), i)


def point_at(r: Route, s):
    """The point at arc length ``s`` and the unit direction there; past either end the end
    segment goes on straight."""
    i = segment_at(r, s)
    return r.a[i] + r.dir[i] * (s - r.cum[i]), r.dir[i]


def project(r: Route, p, lo, hi) -> jax.Array:
    """Arc length of the route point nearest ``p`` among those with arc length in [lo, hi];
    the last segment extends past the route's end up to ``hi``. ``lo`` when no route point
    lies in the window."""
    idx = jnp.arange(r.a.shape[0])
    seg_lo = jnp.maximum(r.cum[:-1], lo)
    seg_hi = jnp.where(idx == r.last, hi, jnp.minimum(r.cum[1:], hi))
    ok = r.valid & (seg_lo <= seg_hi)
    s = jnp.clip(r.cum[:-1] + reductions.sum((p - r.a) * r.dir, axis=-1), seg_lo, seg_hi)
    q = r.a + r.dir * (s - r.cum[:-1])[:, None]
    dist = jnp.where(ok, reductions.sum((p - q) ** 2, axis=-1), jnp.inf)
    return jnp.where(jnp.any(ok), s[jnp.argmin(dist)], lo)


def progress(r: Route, p) -> jax.Array:
    """Arc length of the point of the route (start to end) nearest ``p``."""
    return project(r, p, 0.0, length(r))
