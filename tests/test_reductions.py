"""pure_jax.reductions: jnp.sum's values, as a variadic reduce that XLA:CPU keeps for itself."""
import jax
import jax.numpy as jnp
import numpy as np
import pytest

from pure_jax import reductions


def test_sums_are_jnp_sums_worked_by_hand():
    x = jnp.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    np.testing.assert_array_equal(reductions.sum(x), [6.0, 15.0])
    np.testing.assert_array_equal(reductions.sum(x, axis=0), [5.0, 7.0, 9.0])
    a, b = reductions.sums(x, 10.0 * x)
    np.testing.assert_array_equal(a, [6.0, 15.0])
    np.testing.assert_array_equal(b, [60.0, 150.0])
    # a row's NaN or inf reaches its own sum only; +inf and -inf make NaN, as in jnp.sum
    y = jnp.array([[1.0, jnp.nan], [jnp.inf, 2.0], [jnp.inf, -jnp.inf], [-0.5, 0.25]])
    got = np.asarray(reductions.sum(y))
    assert np.isnan(got[0]) and got[1] == np.inf and np.isnan(got[2]) and got[3] == -0.25
    # under vmap, as the closed loop calls it
    np.testing.assert_array_equal(jax.vmap(reductions.sum)(x), [6.0, 15.0])


def test_sums_compile_to_one_variadic_reduce_not_a_ynnpack_call():
    # (512, 8): the contact boxes of a tick at batch 512, 4096 elements, where XLA:CPU gives
    # a lone reduce to YNNPACK (ynn_support.cc: IsInstructionPreferredByYnn)
    x = jnp.ones((512, 8), jnp.float32)
    hlo = jax.jit(lambda v: reductions.sum(v * 2.0)).lower(x).compile().as_text()
    assert "__ynn_fusion" not in hlo
    assert any(line.lstrip().startswith("ROOT") and "(f32[512]{0}, f32[512]{0}) reduce(" in line
               for line in hlo.splitlines())
    np.testing.assert_array_equal(jax.jit(lambda v: reductions.sum(v * 2.0))(x), np.full(512, 16.0))


def test_sums_differentiate_as_jnp_sums_in_both_modes():
    x = jnp.array([[1.0, -2.0, 0.5], [3.0, 4.0, -1.0]])
    w = jnp.array([[2.0, 1.0, -1.0], [0.5, 0.0, 3.0]])
    f = lambda v: jnp.sum(reductions.sum(v * v * w) ** 2)
    g = lambda v: jnp.sum(jnp.sum(v * v * w, axis=-1) ** 2)
    np.testing.assert_allclose(jax.jacfwd(f)(x), jax.jacfwd(g)(x), rtol=1e-6)
    np.testing.assert_allclose(jax.grad(f)(x), jax.grad(g)(x), rtol=1e-6)
    a_b = lambda v: jnp.stack(reductions.sums(v, 2.0 * v))
    np.testing.assert_allclose(jax.jacrev(a_b)(x), jax.jacrev(lambda v: jnp.stack([v.sum(-1), 2.0 * v.sum(-1)]))(x))


def test_gradient_programs_sum_their_beams_without_a_tree_rewrite():
    """sim.gradient_compiler_options switches off XLA's tree reduction rewrite (a 360-beam sum
    becomes a reduce-window over groups, a kernel of its own after its operand is written out).
    Checked on the compiled program, so a renamed pass in a new XLA shows here, not as a silent
    slowdown; the same options less that one keep the rewrite, so the check can fail."""
    from pure_jax import sim
    if jax.default_backend() != "cpu":
        pytest.skip("the options are for XLA:CPU")
    f = jax.jacfwd(lambda p: jnp.sum(jnp.sin(p[0] * jnp.linspace(0.0, 1.0, 360)) * p[1]))
    x = jnp.array([0.3, 2.0])
    opts = sim.gradient_compiler_options()
    others = {k: v for k, v in opts.items() if k != "xla_disable_hlo_passes"}
    compiled = lambda o: jax.jit(f, compiler_options=o).lower(x).compile().as_text()
    assert "reduce-window" in compiled(others)
    assert "reduce-window" not in compiled(opts)
    np.testing.assert_allclose(jax.jit(f, compiler_options=opts)(x), f(x), rtol=1e-6)


def test_lanes_first_is_the_first_least_entry_worked_by_hand():
    """reductions.lanes_first (the contact boxes' selection rounds): the least value and the
    lowest index holding it, NaN never, across rows that do not fill the last 8 lanes."""
    x = np.array([3.0, 1.0, 2.0, 1.0, np.nan, 5.0, 1.0, 4.0, 0.5, 7.0, 0.5], np.float32)   # 11: 2 rows
    rows, flat = reductions.lanes(jnp.asarray(x), jnp.inf)
    assert rows.shape == (2, 8) and np.all(np.isinf(np.asarray(rows)[1, 3:]))
    v, i = reductions.lanes_first(rows, flat)
    assert float(v) == 0.5 and int(i) == 8                      # 0.5 at 8 and 10: the first
    x[8] = x[10] = 9.0
    v, i = reductions.lanes_first(*reductions.lanes(jnp.asarray(x), jnp.inf))
    assert float(v) == 1.0 and int(i) == 1                      # 1.0 at 1, 3 and 6, in two lanes
    x[:] = np.nan
    x[9] = -2.0                                                 # NaNs everywhere else
    v, i = jax.jit(lambda r: reductions.lanes_first(*reductions.lanes(r, jnp.inf)))(jnp.asarray(x))
    assert float(v) == -2.0 and int(i) == 9
    # batched as the loop runs it, against numpy's first argmin
    rng = np.random.default_rng(0)
    b = rng.integers(0, 5, (32, 72)).astype(np.float32)
    got = jax.vmap(lambda r: reductions.lanes_first(*reductions.lanes(r, jnp.inf)))(jnp.asarray(b))
    np.testing.assert_array_equal(np.asarray(got[1]), np.argmin(b, axis=1))
    np.testing.assert_array_equal(np.asarray(got[0]), np.min(b, axis=1))


def test_lane_sums_add_the_rows_then_the_lanes_pairwise():
    """reductions.lane_sums (the exact strip sums' far beams): rows first, then lanes in pairs.
    Worked by hand where the order shows in float32: 2^24 + 1 rounds back to 2^24."""
    big = 2.0 ** 24
    x = np.zeros((2, 8), np.float32)
    x[0, 0], x[0, 1], x[1, 0] = big, 1.0, 1.0      # lane 0: big + 1 -> big; lane 1: 1
    # rows: [big, 1, 0...]; lanes in pairs: (big + 1) -> big, then + 0 ... = big
    s, c = reductions.lane_sums(jnp.asarray(x), jnp.asarray(np.ones((2, 8), np.float32)))
    assert float(s) == big and float(c) == 16.0
    x[0, 2] = 1.0                                    # lanes: [big, 1, 1, 1, 0...]; in pairs
    x[0, 3] = 1.0                                    # (big + 1) -> big, (1 + 1) = 2: big + 2 exactly
    s, = reductions.lane_sums(jnp.asarray(x))
    assert float(s) == big + 2.0                     # a running sum from big would give big
    # batched, and differentiated as jnp.sum
    b = jnp.asarray(np.random.default_rng(0).uniform(size=(5, 3, 8)).astype(np.float32))
    np.testing.assert_allclose(jax.vmap(lambda r: reductions.lane_sums(r)[0])(b), b.sum((1, 2)), rtol=1e-6)
    g = jax.grad(lambda r: reductions.lane_sums(r * r)[0])(b[0])
    np.testing.assert_allclose(g, 2.0 * b[0], rtol=1e-6)
    t = jax.jvp(lambda r: reductions.lane_sums(r)[0], (b[0],), (jnp.ones_like(b[0]),))[1]
    assert float(t) == 24.0


def _rows_then_lanes(x):
    """numpy float32: each row of (rows, 8) added in order, then the 8 lanes in pairs."""
    acc = np.zeros(x.shape[:-2] + x.shape[-1:], np.float32)
    for r in range(x.shape[-2]):
        acc = (acc + x[..., r, :]).astype(np.float32)
    while acc.shape[-1] > 1:
        acc = (acc[..., 0::2] + acc[..., 1::2]).astype(np.float32)
    return acc[..., 0]


def test_lane_sum_keeps_its_order_in_a_big_batch():
    """reductions.lane_sum, one array's lane sum (the rider's speed limits): in a batch of 840
    (17, 8) rows, past YNNPACK's 4096 elements, each trial's sum is the rows in order, then the
    lanes in pairs, as a batch of two gives it. (lane_sums(x, partner)[0] alone lost its
    unused partner in XLA and went to YNNPACK, whose order differed at batch 840.)"""
    x = np.random.default_rng(1).uniform(size=(840, 17, 8)).astype(np.float32)
    want = _rows_then_lanes(x)
    big = np.asarray(jax.jit(jax.vmap(reductions.lane_sum))(jnp.asarray(x)))
    two = np.asarray(jax.jit(jax.vmap(reductions.lane_sum))(jnp.asarray(x[:2])))
    np.testing.assert_array_equal(big, want)
    np.testing.assert_array_equal(two, want[:2])
    assert not np.array_equal(want, x.sum((1, 2), dtype=np.float32))   # the order shows in these
