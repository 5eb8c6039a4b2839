"""The closed loop (pure_jax.sim): conversions and accounting worked by hand, and
properties of the loop that follow from the spec (mode 0 passes the rider's command)."""
import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import shared_runs
from optimise import trials
from pure_jax import params as P
from pure_jax import sim
from pure_jax.world import course as world_course, route


def test_route_progress_by_hand():
    spec = world_course.load_course("training")
    c = world_course.to_course(spec, len(spec.boxes), 6)
    c = c._replace(route=jnp.array([[0, 0], [2, 0], [2, 2], [2, 2], [2, 2], [2, 2]], jnp.float32),
                   route_len=jnp.int32(3))
    assert float(sim.route_length(c)) == pytest.approx(4.0, abs=1e-5)
    # (2, 1) projects onto the second segment, 1 m along it: 2 + 1.
    assert float(sim.route_progress(c, jnp.array([2.0, 1.0]))) == pytest.approx(3.0, abs=1e-5)
    # (1, -0.5) projects onto the first segment at 1 m.
    assert float(sim.route_progress(c, jnp.array([1.0, -0.5]))) == pytest.approx(1.0, abs=1e-5)


@pytest.mark.slow
def test_loop_route_progress_is_route_progress():
    """The loop's form (the route's geometry computed once per rollout, outside the program
    that reads it) gives route_progress's figures, on a study course's route and on the
    hand-made one above (at its corner and on its repeated points), to the last bit or so:
    XLA:CPU may contract a product and the sum after it into one fused multiply-add, and does
    so differently in different programs. And a point's figure is the same alone
    and in batches of any size."""
    spec = world_course.load_course("zz_narrow")
    c = world_course.to_course(spec, len(spec.boxes), 12)
    courses = [c, c._replace(route=jnp.array([[0, 0], [2, 0], [2, 2]] + [[2, 2]] * 9, jnp.float32),
                             route_len=jnp.int32(3))]
    rng = np.random.default_rng(0)
    for c in courses:
        lo, hi = np.min(np.asarray(c.route), 0) - 1.0, np.max(np.asarray(c.route), 0) + 1.0
        pts = jnp.asarray(np.concatenate([rng.uniform(lo, hi, (500, 2)), np.asarray(c.route)[:3]]).astype(np.float32))
        g = sim._geometry(c)
        loop = jax.jit(jax.vmap(lambda p: route.progress(g.route, p)))
        ref = np.asarray(jax.jit(jax.vmap(lambda p: sim.route_progress(c, p)))(pts))
        got = np.asarray(loop(pts))
        np.testing.assert_allclose(got, ref, rtol=3e-7, atol=1e-6)
        for n in (1, 7, 37):
            np.testing.assert_array_equal(np.asarray(loop(pts[:n])), got[:n])


def test_command_conversion_by_hand():
    p = P.controller_params()
    m = p.max_speed / p.ball_radius  # 8.749 rad/s
    cmd = sim._command_from_controller(jnp.array([m, -m / 2, m / 4]), p)
    # x, y: rad/s of the ball times its radius = m/s; spin: a quarter of full command.
    np.testing.assert_allclose(np.asarray(cmd.vel), [1.0, -0.5], rtol=1e-6)
    assert float(cmd.yaw_rate) == pytest.approx(sim.MAX_YAW_RATE / 4, rel=1e-6)


@pytest.fixture(scope="module")
def short_trials():
    """The shared 12 trials (tests/shared_runs.py), and the same run again."""
    profiles, courses, table = shared_runs.two_course_inputs()
    again = trials.run_trials(shared_runs.LOOP, P.controller_params(), profiles, courses, table,
                              seed=shared_runs.TRIAL_SEED, progress=False)
    return table, shared_runs.two_course_results(), again


@pytest.mark.slow
def test_mode_zero_passes_the_riders_command(short_trials):
    table, res, _ = short_trials
    no_sc = table.mode == sim.MODE_NO_SC
    # onboard.md: mode 0 outputs usr unchanged, so the command is never altered.
    assert np.all(res["intrusiveness"][no_sc] < 1e-5)
    assert np.all(res["alarm_fraction"][no_sc] == 0)
    assert np.all(res["intrusiveness"][~no_sc] > 1e-4)  # shared control does act on these courses


@pytest.mark.slow
def test_loop_is_finite_moves_forward_and_is_reproducible(short_trials):
    _, res, again = short_trials
    for k, v in res.items():
        assert np.all(np.isfinite(v) | (k == "Tc") | (k == "min_clearance")), k
        np.testing.assert_array_equal(v, again[k], err_msg=k)
    assert np.all(res["diverged"] == 0)
    assert np.all(res["progress"] > 0.3)  # riders get going within 4 s
    assert np.all(res["sim_time"] <= shared_runs.LOOP.max_seconds + 1e-4)


def test_loop_form_is_chosen_once_from_the_config_and_temperature():
    cfg = sim.SimConfig()
    exact = sim.loop_form(cfg, 0.0)
    assert (exact.controller, exact.backend, exact.dtype) == ("exact", "reduced", "float32")
    assert exact.exact and not exact.smooth_only
    assert exact.dynamics() is sim.get_backend("reduced", "scalars")
    assert sim.loop_form(cfg, 0.05).controller == "smooth"            # known when tracing: one form
    traced = jnp.float32(0.05)
    assert sim.loop_form(cfg, traced).controller == "select"          # traced: both and a select
    smooth = sim.loop_form(dataclasses.replace(cfg, smooth_only=True), traced)
    assert smooth.smooth_only and smooth.dynamics() is sim.get_backend("reduced")
    assert sim.loop_form(dataclasses.replace(cfg, backend="mjx"), 0.0).backend == "mjx"
