"""pure_jax.threefry against the Threefry-2x32 known answers and against jax.random itself."""
import jax
import jax.numpy as jnp
import numpy as np
import pytest

from pure_jax import threefry


@pytest.mark.parametrize("key, count, expected", [
    # Random123's known-answer vectors for threefry2x32_20 (kat_vectors), as JAX's own tests use them
    ((0x00000000, 0x00000000), (0x00000000, 0x00000000), (0x6B200159, 0x99BA4EFE)),
    ((0xFFFFFFFF, 0xFFFFFFFF), (0xFFFFFFFF, 0xFFFFFFFF), (0x1CB996FC, 0xBB002BE7)),
    ((0x13198A2E, 0x03707344), (0x243F6A88, 0x85A308D3), (0xC4923A9C, 0x483DF7A0)),
])
def test_hash_known_answers(key, count, expected):
    u = lambda x: jnp.asarray(np.uint32(x))
    out = jax.jit(threefry.hash2x32)(u(key[0]), u(key[1]), u(count[0]), u(count[1]))
    assert tuple(int(x) for x in out) == expected


def _keys():
    raw = [jax.random.PRNGKey(i) for i in (0, 1, 42, 2**31 - 1)]
    typed = [jax.random.key(7), jax.random.fold_in(jax.random.key(3), 99)]
    return raw + typed


def _data(k):
    return np.asarray(jax.random.key_data(k) if jnp.issubdtype(k.dtype, jax.dtypes.prng_key) else k)


@pytest.mark.parametrize("num", [2, 3, 5])
def test_split_is_jax_random_split(num):
    for k in _keys():
        ours = jax.jit(threefry.split, static_argnums=1)(k, num)
        assert ours.dtype == jax.random.split(k, num).dtype
        np.testing.assert_array_equal(_data(ours), _data(jax.random.split(k, num)))


@pytest.mark.parametrize("shape", [(10, 2), (7,), (3, 4, 5)])
def test_normal_is_jax_random_normal(shape):
    for k in _keys():
        ours = jax.jit(threefry.normal, static_argnums=1)(k, shape)
        np.testing.assert_array_equal(np.asarray(ours), np.asarray(jax.random.normal(k, shape)))


def test_the_loops_draws_under_vmap():
    """The closed loop's use: a batch of raw keys, split in 3, the last drawing (10, 2)."""
    keys = jax.random.split(jax.random.PRNGKey(0), 257)
    ref = jax.vmap(lambda k: jax.random.normal(jax.random.split(k, 3)[2], (10, 2)))(keys)
    ours = jax.jit(jax.vmap(lambda k: threefry.normal(threefry.split(k, 3)[2], (10, 2))))(keys)
    np.testing.assert_array_equal(np.asarray(ours), np.asarray(ref))
    typed = jax.random.split(jax.random.key(0), 257)   # the trials' keys are typed (optimise.trials)
    ref_t = jax.vmap(lambda k: jax.random.normal(jax.random.split(k, 3)[2], (10, 2)))(typed)
    ours_t = jax.jit(jax.vmap(lambda k: threefry.normal(threefry.split(k, 3)[2], (10, 2))))(typed)
    np.testing.assert_array_equal(np.asarray(ours_t), np.asarray(ref_t))
    # and the draws are standard normal
    x = np.asarray(ours).ravel()
    assert abs(x.mean()) < 0.1 and abs(x.std() - 1.0) < 0.05


def test_other_keys_go_to_jax_random():
    k = jax.random.key(0, impl="rbg")
    np.testing.assert_array_equal(_data(threefry.split(k, 3)), _data(jax.random.split(k, 3)))
    np.testing.assert_array_equal(np.asarray(threefry.normal(k, (4,))), np.asarray(jax.random.normal(k, (4,))))
