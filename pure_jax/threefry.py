"""``jax.random.split`` and ``jax.random.normal`` of Threefry-2x32 keys, bit for bit, as
straight-line array code.

The closed loop splits its key and draws the rider's torso noise once per scan period. On
the CPU, JAX lowers the Threefry hash as a rolled loop of 5 passes (the GPU gets the unrolled
20 rounds), and inside the vmapped closed loop each pass is a kernel of its own over the
batch. Written out here, the hash is one elementwise kernel that XLA fuses with what reads
it. The arithmetic is Threefry-2x32's (Salmon et al. 2011, 20 rounds) with JAX's counters for
partitionable keys (``jax_threefry_partitionable``, the default since JAX 0.5): key ``i`` of
a split is the hash of the counter ``(0, i)``, and a 32-bit draw ``i`` the exclusive or of the
two words hashed from ``(0, i)``. Uniform floats and normal draws follow ``jax.random``'s
recipe (23 random mantissa bits, then ``sqrt(2) erf_inv(u)``). Keys of another
implementation, or with the older counters, go to ``jax.random`` itself.
tests/test_threefry.py holds both functions to ``jax.random`` on many keys.
"""
from __future__ import annotations

import functools
import math

import jax
import jax.numpy as jnp
import numpy as np

_ROTATIONS = ((13, 15, 26, 6), (17, 29, 16, 24))
_PARITY = np.uint32(0x1BD11BDA)   # Threefry's key-schedule constant


def _rotl(x, d: int):
    return (x << np.uint32(d)) | (x >> np.uint32(32 - d))


def hash2x32(k1, k2, x1, x2):
    """Threefry-2x32 (20 rounds) of the counters (x1, x2) under the key (k1, k2), all uint32
    and broadcast together: the two hashed words."""
    ks = (k1, k2, k1 ^ k2 ^ _PARITY)
    x1, x2 = x1 + ks[0], x2 + ks[1]
    for i in range(5):
        for r in _ROTATIONS[i % 2]:
            x1 = x1 + x2
            x2 = x1 ^ _rotl(x2, r)
        x1 = x1 + ks[(i + 1) % 3]
        x2 = x2 + ks[(i + 2) % 3] + np.uint32(i + 1)
    return x1, x2


def _raw(key):
    """(key words (..., 2) uint32, typed): the words of a raw or typed key, or None where
    ``jax.random`` must do the work (another implementation, or the older counters)."""
    if not jax.config.jax_threefry_partitionable:
        return None, False
    if jnp.issubdtype(key.dtype, jax.dtypes.prng_key):
        if str(jax.random.key_impl(key)) != "threefry2x32":
            return None, True
        return jax.random.key_data(key), True
    if jax.config.jax_default_prng_impl != "threefry2x32" or key.dtype != jnp.uint32 or key.shape[-1:] != (2,):
        return None, False
    return key, False


def split(key, num: int = 2):
    """``jax.random.split(key, num)`` for one key (raw uint32 (2,) or typed)."""
    words, typed = _raw(key)
    if words is None or words.ndim != 1:
        return jax.random.split(key, num)
    b1, b2 = hash2x32(words[0], words[1], jnp.zeros((num,), jnp.uint32), jnp.arange(num, dtype=jnp.uint32))
    out = jnp.stack([b1, b2], axis=-1)
    return jax.random.wrap_key_data(out, impl="threefry2x32") if typed else out


def bits32(key, shape):
    """``jax.random.bits(key, shape, jnp.uint32)`` for one key."""
    words, _ = _raw(key)
    if words is None or words.ndim != 1:
        return jax.random.bits(key, shape, jnp.uint32)
    return _bits_words(words[None], math.prod(shape))[:, 0].reshape(shape)


def _bits_words(words, n: int):
    """(n, B) uint32: 32-bit draws ``0 .. n-1`` of each of the raw key words (B, 2), the batch
    minor: draw ``i`` of key ``b`` is the exclusive or of the hash of the counter ``(0, i)``."""
    ctr = jnp.arange(n, dtype=jnp.uint32)[:, None]
    b1, b2 = hash2x32(words[None, :, 0], words[None, :, 1], jnp.zeros_like(ctr), ctr)
    return b1 ^ b2


def normal(key, shape, dtype=jnp.float32):
    """``jax.random.normal(key, shape, float32)`` for one key.

    Under ``vmap`` the draws are computed with the batch as their minor axis
    (:func:`_normal_batched`): a loop's ``lax.scan`` over the leading axis of the draws then
    reads them as they lie. Computed batch-major (JAX's ``vmap`` of the per-key code), XLA:CPU
    ran the closed loop's (10, 2) draws a trial in rows of 20 with a key each, about 5x slower."""
    words, _ = _raw(key)
    if jnp.dtype(dtype) != jnp.float32 or words is None or words.ndim != 1:
        return jax.random.normal(key, shape, dtype)
    return _normal_batched(tuple(int(d) for d in shape))(words)


def _normal_words(words, shape):
    """Normal draws of shape ``shape + (B,)`` for raw key words (B, 2): draw ``i`` of key ``b``
    is ``jax.random.normal(key b, shape).ravel()[i]``."""
    # jax.random.uniform on [nextafter(-1, 0), 1): 23 random mantissa bits of a float in [1, 2)
    lo = np.nextafter(np.float32(-1.0), np.float32(0.0))
    hi = np.float32(1.0)
    fbits = (_bits_words(words, math.prod(shape)) >> np.uint32(9)) | np.float32(1.0).view(np.uint32)
    floats = jax.lax.bitcast_convert_type(fbits, jnp.float32) - np.float32(1.0)
    u = jnp.maximum(lo, floats * (hi - lo) + lo)
    return (np.float32(np.sqrt(2)) * jax.lax.erf_inv(u)).reshape(shape + (words.shape[0],))


@functools.lru_cache(maxsize=None)
def _normal_batched(shape):
    """:func:`normal` of raw key words (2,) of this static ``shape``, with its own batching rule:
    a batch of keys draws in one array with the batch minor (:func:`_normal_words`), then moved
    to the front, as ``vmap`` returns it (a scan over the draws' leading axis undoes the move)."""
    @jax.custom_batching.custom_vmap
    def draw(words):
        return _normal_words(words[None], shape)[..., 0]

    @draw.def_vmap
    def _rule(axis_size, in_batched, words):
        if not in_batched[0]:
            return draw(words), False
        return jnp.moveaxis(_normal_words(words, shape), -1, 0), True

    return draw
