"""Short sums as XLA:CPU runs them fast inside the vmapped closed loop.

XLA:CPU hands a lone ``reduce`` of at least 4096 elements (operand or result) to YNNPACK,
whose call costs about 20 us however little there is to add: at batch 512 a tick's
reductions over 2 to 8 elements (the route's x, y; the LQR's 4 gains; the contact boxes)
were a sixth of its time (``python -m bench.profile``, session 8). A variadic reduce, several
sums over the same axis in one, stays XLA's own loop, which adds them in a few
microseconds. (Writing the sums out as chains of adds is as cheap alone, but then XLA fuses
them into every consumer and recomputes their producers there: the loop got slower.)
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
