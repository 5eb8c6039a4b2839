"""Short sums and minima whose results inside the vmapped closed loop do not depend on the batch.

XLA:CPU hands a lone ``reduce`` of at least 4096 elements (operand or result) to YNNPACK,
which adds in an order that depends on the batch size: under ``vmap`` a trial's sums over 2
to 8 elements (the route's x, y; the LQR's 4 gains; the contact boxes) then round otherwise
in a batch of 840 than alone, and the device split of a batch would not be exact
(tests/test_scale.py fails with ``jnp.sum`` in the loop's own files). A variadic reduce,
several sums over the same axis in one (:func:`sums`, :func:`sum`), stays XLA's own loop,
which adds in an order fixed by the shape. (Speed is not the reason: with ``jnp.sum`` in sim,
collisions, api and lqr the loop at batch 512 ran 0.995x the time, best of 10, ``bench.ab``.)

The least entry and its index (:func:`lanes_first`, the contact boxes' selection) likewise: a
reduction along a few dozen boxes runs one element at a time, so the boxes are laid out in
rows of 8 lanes (:func:`lanes`), reduced over the rows (one vector loop) and then across the
lanes.
"""
from __future__ import annotations

import functools

import jax
import jax.numpy as jnp


def sums(*xs, axis: int = -1):
    """``tuple(jnp.sum(x, axis) for x in xs)`` as one variadic reduce (same shapes and dtype).

    One array gets a partner sum, the count of its NaNs, that enters the result as ``0 *
    count`` (finite, so the result is unchanged) and keeps the reduce variadic. The derivative
    is the tangents' ``jnp.sum`` (a sum is linear; JAX has no derivative for a generic reduce).
    """
    xs = tuple(jnp.asarray(x) for x in xs)
    return _sums(axis % xs[0].ndim, *xs)


@functools.partial(jax.custom_jvp, nondiff_argnums=(0,))
def _sums(axis, *xs):
    single = len(xs) == 1
    if single:
        xs = xs + (jnp.isnan(xs[0]).astype(xs[0].dtype),)
    zero = jnp.zeros((), xs[0].dtype)
    out = jax.lax.reduce(xs, (zero,) * len(xs), lambda a, b: tuple(u + v for u, v in zip(a, b)), (axis,))
    if single:
        return (out[0] + 0.0 * out[1],)
    return tuple(out)


@_sums.defjvp
def _sums_jvp(axis, primals, tangents):
    return _sums(axis, *primals), tuple(jnp.sum(t, axis=axis) for t in tangents)


def sum(x, axis: int = -1):  # noqa: A001 (mirrors jnp.sum)
    """``jnp.sum(x, axis)`` as a variadic reduce (:func:`sums`)."""
    return sums(x, axis=axis)[0]


def _first(a, b):
    """Of two (value, index) pairs, the one first in the order of value, then index (NaN last)."""
    (va, ia), (vb, ib) = a, b
    take_a = (va < vb) | ((va == vb) & (ia < ib)) | jnp.isnan(vb)
    return jnp.where(take_a, va, vb), jnp.where(take_a, ia, ib)


def min_first(x, idx, axis: int = -1):
    """The least of ``x`` along ``axis`` and the ``idx`` (int32, same shape) beside it, ties to
    the lower ``idx``: one variadic reduce, XLA's own loop (a lone ``jnp.min`` of 4096 elements
    or more goes to YNNPACK, about 20 us a call at batch 512). NaNs are never the least. No
    derivative (JAX has none for a generic reduce): callers stop the gradient of ``x``.

    Use both results: in the smooth objective's program (``pure_jax.bench.run.gradient_programs``),
    with the last round's value unused, StableHLO's canonicaliser crashed while compiling (a
    segmentation fault in ``ReduceOpUnusedResultCanon``, jaxlib 0.10; small programs compile).
    :func:`lanes_first` ends with elementwise steps instead, whose unused results are plain
    dead code."""
    init = (jnp.array(jnp.inf, x.dtype), jnp.array(jnp.iinfo(jnp.int32).max, jnp.int32))
    return jax.lax.reduce((x, idx.astype(jnp.int32)), init, _first, (axis % x.ndim,))


#: Lanes of :func:`lanes` (an AVX2 vector of float32).
LANES = 8


def lanes(x, fill):
    """``x`` (1-D) padded with ``fill`` to whole rows of :data:`LANES` and laid out (rows,
    LANES), with the flat index of each entry beside it: a reduction over the rows first is
    one vector loop across the lanes (XLA:CPU runs a reduction along the minor axis of a few
    dozen entries as a scalar loop, one element at a time)."""
    n = x.shape[0]
    pad = (-n) % LANES
    x = jnp.concatenate([x, jnp.full((pad,), fill, x.dtype)]).reshape(-1, LANES)
    return x, jnp.arange(n + pad, dtype=jnp.int32).reshape(-1, LANES)


def lanes_first(rows, flat):
    """The least entry of :func:`lanes`' ``rows`` and its flat index (the lower on ties, NaN
    never): the rows reduced first (:func:`min_first`, across the lanes at once), then the
    lanes pairwise, elementwise."""
    v, i = min_first(rows, flat, 0)
    while v.shape[-1] > 1:
        v, i = _first((v[0::2], i[0::2]), (v[1::2], i[1::2]))
    return v[0], i[0]


def lane_sums(*xs):
    """The sums of :func:`lanes`-shaped (rows, LANES) arrays, each to a scalar: over the rows
    first (one variadic reduce, a vector loop across the lanes), then across the lanes
    pairwise. The order of the adds is fixed by the shape alone, whatever the batch (a lone
    ``jnp.sum`` goes to YNNPACK, which adds in an order that depends on the batch size), while
    every result is used: XLA drops an unused one, and one array's sum is :func:`lane_sum`."""
    return _lane_sums(*xs)


def lane_sum(rows):
    """:func:`lane_sums` of one array. Its partner, the count of its NaNs, enters the result as
    ``0 * count`` (finite, so the result is unchanged): else XLA drops the unused sum, and a
    lone reduce of 4096 elements or more goes to YNNPACK, whose order of adds depends on the
    batch (it did for the rider's speed limits at batch 840)."""
    total, nans = lane_sums(rows, jnp.isnan(rows).astype(rows.dtype))
    return total + 0.0 * nans


@jax.custom_jvp
def _lane_sums(*xs):
    zero = jnp.zeros((), xs[0].dtype)
    out = jax.lax.reduce(xs, (zero,) * len(xs), lambda a, b: tuple(u + v for u, v in zip(a, b)), (0,))
    res = []
    for v in out:
        while v.shape[-1] > 1:
            v = v[0::2] + v[1::2]
        res.append(v[0])
    return tuple(res)


@_lane_sums.defjvp
def _lane_sums_jvp(primals, tangents):
    return _lane_sums(*primals), tuple(jnp.sum(t) for t in tangents)
