"""The closed loop's box culling (pure_jax.sim._scan_boxes, _contact_boxes) changes nothing:
the controller's output from the culled scan equals the full scan's, and culled trials give
the same collision counts and (up to float rounding) the same metrics as the full loop."""
import dataclasses
import functools

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import shared_runs
from optimise import trials
from pure_jax import papf
from pure_jax import params as P
from pure_jax import sim
from pure_jax.rider import profile as rider_profile
from pure_jax.world import course as world_course
from pure_jax.world import scan as world_scan

CFG = sim.SimConfig(max_seconds=3.0)
ANGLES = world_scan.beam_angles(CFG.n_beams)[2]


def _poses(spec, n, rng):
    route = np.asarray(spec.route)
    seg = rng.integers(0, len(route) - 1, n)
    u = rng.uniform(0, 1, n)[:, None]
    xy = route[seg] * (1 - u) + route[seg + 1] * u + rng.normal(0, 0.15, (n, 2))
    return np.concatenate([xy, rng.uniform(-np.pi, np.pi, (n, 1))], 1).astype(np.float32)


@functools.partial(jax.jit, static_argnums=0)
def _compare(cfg, course, poses, speeds, usr, odom_dir, keys):
    """Per pose: whether the cull is exact there, and the controller's output from the full
    scan, the culled scan (all cull_boxes) and the exact loop's scan of what matters of them
    (sim._scan_what_matters), each read with the same noise (cfg's), and the boxes that scan
    tested."""
    params = P.controller_params()
    g = sim._geometry(course)

    def one(pose, speed, u, od, key):
        noise = world_scan.noise_draws(key, ANGLES.shape, jnp.float32, cfg.scan_sigma, cfg.scan_dropout)
        reads = lambda r: world_scan.apply_noise(noise, r)
        idx, strip, near = sim._scan_boxes(cfg, params, g, course, pose, speed)
        sub = course._replace(box_center=course.box_center[idx], box_half=course.box_half[idx],
                              box_yaw=course.box_yaw[idx], box_mask=course.box_mask[idx])
        culled = reads(world_scan.scan(sub, pose, ANGLES))
        exact = sim._cull_exact(cfg, params, strip, near, culled)
        boxes = (sub.box_center, sub.box_half, jnp.cos(sub.box_yaw), jnp.sin(sub.box_yaw), sub.box_mask)
        ordered, n_scanned = sim._scan_what_matters(cfg, params, boxes, near[idx], jnp.sum(strip), pose, ANGLES,
                                                    reads)
        features = lambda r: papf.prepare_scan(params, r, ANGLES)
        full = features(reads(world_scan.scan(course, pose, ANGLES)))
        # any speed the period can reach (the cull's speed bound), any rider command
        odom = od * (speed + sim.SPEED_MARGIN * jnp.abs(od[0]))
        tick = lambda f: papf.tick_prepared(params, papf.init_state(), f, u, odom, sim.MODE_SC)[1]
        return exact, tick(full), tick(features(culled)), tick(features(reads(ordered))), n_scanned

    return jax.vmap(one)(poses, speeds, usr, odom_dir, keys)


@pytest.mark.parametrize("cfg", [CFG, dataclasses.replace(CFG, scan_sigma=0.02, scan_dropout=0.05)],
                         ids=["noiseless", "noisy"])
@pytest.mark.slow
def test_culled_scan_leaves_the_controller_output_unchanged(cfg):
    """On the study courses at random poses, speeds and commands: the culled scan and the
    exact loop's scan of what matters of it give the controller what the full scan gives,
    and that scan stops early (fewer boxes than the cull keeps, on average)."""
    rng = np.random.default_rng(0)
    m = P.controller_params().max_speed / P.controller_params().ball_radius
    for i, name in enumerate(world_course.STUDY_COURSES.values()):
        spec = world_course.load_course(name)
        course = world_course.to_course(spec)
        n = 256
        poses = _poses(spec, n, rng)
        speeds = rng.uniform(0, 1.2, n).astype(np.float32)
        usr = rng.uniform(-m, m, (n, 3)).astype(np.float32)
        od = rng.normal(0, 1, (n, 2))
        od = (od / np.linalg.norm(od, axis=1, keepdims=True) * rng.uniform(0, 1, (n, 1))).astype(np.float32)
        keys = jax.random.split(jax.random.key(i), n)
        exact, full, cull, ordered, n_scanned = _compare(cfg, course, poses, speeds, usr, od, keys)
        exact = np.asarray(exact)
        # noise grows every region by 8 sigma: now and then more boxes matter than the cull keeps
        # (a miss the loop counts); elsewhere the outputs are the full scan's
        assert np.all(exact) if cfg.scan_sigma == 0 else np.mean(exact) > 0.95, name
        for f, c, o in zip(full, cull, ordered):
            np.testing.assert_array_equal(np.asarray(f)[exact], np.asarray(c)[exact], err_msg=name)
            np.testing.assert_array_equal(np.asarray(f)[exact], np.asarray(o)[exact], err_msg=name)
        # (with noise far more: 8 sigma on every region, and a dropped nearest beam widens the reach)
        if cfg.scan_sigma == 0:
            assert np.mean(np.asarray(n_scanned)) < 0.75 * cfg.cull_boxes, name


@pytest.mark.slow
def test_culled_loop_matches_the_full_loop():
    """The shared 12 trials (tests/shared_runs.py: 6 s on st_narrow and zz_wide) with the
    default culls and with none."""
    profiles, courses, table = shared_runs.two_course_inputs()
    full_cfg = dataclasses.replace(shared_runs.LOOP, cull_boxes=0, contact_boxes=0)
    res = shared_runs.two_course_results()
    ref = trials.run_trials(full_cfg, P.controller_params(), profiles, courses, table, seed=shared_runs.TRIAL_SEED,
                            progress=False)
    for k in ("Ci", "Ct", "Cm", "failures", "completed", "fell", "diverged"):
        np.testing.assert_array_equal(res[k], ref[k], err_msg=k)
    assert np.all(res["cull_misses"] == 0) and np.all(ref["cull_misses"] == 0)   # exact on every period
    assert np.min(ref["min_clearance"]) < 0.3  # the trials pass close to boxes
    for k, v in ref.items():
        if k != "boxes_scanned":
            np.testing.assert_allclose(res[k], v, rtol=1e-4, atol=1e-5, err_msg=k)
    # the boxes scanned per period: every box of the course without the cull; with it, whole
    # chunks of 8 of the 40 culled, the ordered scan stopping early
    np.testing.assert_array_equal(ref["boxes_scanned"], courses.box_mask.shape[-1])
    assert np.all(res["boxes_scanned"] >= 8) and np.all(res["boxes_scanned"] <= shared_runs.LOOP.cull_boxes)
    assert np.mean(res["boxes_scanned"]) < 0.75 * shared_runs.LOOP.cull_boxes


@pytest.mark.slow
def test_cull_misses_are_counted_and_reported(capsys):
    """A cull too small for the course (4 scan boxes, 2 contact boxes in the narrow S-turn's
    corridor) cannot be exact: every trial counts such periods and run_trials says so."""
    specs = [world_course.load_course("st_narrow")]
    profiles = rider_profile.sample_population(jax.random.key(2), "all", 2)
    table = trials.trial_table(2, 1, 1, (sim.MODE_SC,))
    cfg = sim.SimConfig(max_seconds=1.0, cull_boxes=4, contact_boxes=2)
    res = trials.run_trials(cfg, P.controller_params(), profiles, world_course.stack_courses(specs), table, seed=1,
                            progress=False)
    assert np.all(res["cull_misses"] >= 1) and np.all(res["cull_misses"] <= 20)   # 20 periods in 1 s
    err = capsys.readouterr().err
    assert "warning" in err and "2 of 2 trials" in err and "cull_boxes=4" in err
    assert trials.summarise(res)["cull_misses"] == 2


@pytest.mark.slow
def test_contact_selection_is_top_k_choice():
    """sim._smallest and sim._smallest_argmin (the contact boxes' selection) pick what
    ``lax.top_k(-x, k)`` picks: the same values and indices, smallest first, ties by the lower
    index, masked (inf) boxes last and none twice; worked on rows with ties, infs and fewer
    finite entries than k."""
    rng = np.random.default_rng(4)
    x = rng.integers(0, 6, (64, 72)).astype(np.float32) * 0.25 - 0.5   # many ties, some negative
    x[rng.uniform(size=x.shape) < 0.3] = np.inf
    x[0, 5:] = np.inf   # only 5 finite boxes
    neg, ref_idx = jax.vmap(lambda r: jax.lax.top_k(-r, 9))(jnp.asarray(x))
    for smallest in (sim._smallest, sim._smallest_argmin):   # the exact loop's form, the smooth loops'
        vals, idx = jax.jit(jax.vmap(lambda r: smallest(r, 9)))(jnp.asarray(x))
        np.testing.assert_array_equal(np.asarray(vals), -np.asarray(neg))
        np.testing.assert_array_equal(np.asarray(idx), np.asarray(ref_idx))
    # by hand on one row: values 0.25 at 3 and 1, -0.5 at 7
    row = np.full(72, np.inf, np.float32)
    row[[3, 1, 7]] = [0.25, 0.25, -0.5]
    v, i = sim._smallest(jnp.asarray(row), 4)
    assert list(np.asarray(i)) == [7, 1, 3, 0] and list(np.asarray(v)[:3]) == [-0.5, 0.25, 0.25]
    assert len(set(np.asarray(idx[0]).tolist())) == 9   # 5 finite boxes, then 4 distinct masked ones
