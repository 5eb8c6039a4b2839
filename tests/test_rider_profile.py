"""Rider profiles: Table I populations, the rider CSV validator, TES ranges, RiderBody."""
import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from pure_jax.errors import InputError
from pure_jax.params import LIVE_PARAMS
from pure_jax.rider import (GROUPS, TABLE_I, RiderProfile, load_riders_csv, rider_body,
                            sample_population, tes_ranges)

N = 2000


@pytest.fixture(scope="module")
def populations():
    return {g: sample_population(jax.random.PRNGKey(i), g, N) for i, g in enumerate(GROUPS)}


@pytest.mark.parametrize("group", GROUPS)
@pytest.mark.slow
def test_population_matches_table_one(populations, group):
    p = populations[group]
    assert p.weight_kg.shape == (N,)
    assert np.all(np.asarray(p.group) == GROUPS.index(group))
    for name, (mean, se) in TABLE_I[group].items():
        x = np.asarray(getattr(p, name), np.float64)
        sd = se * math.sqrt(10)
        # the sample mean is within 3 SE of the table's mean (plus its own tiny sampling error)
        assert abs(x.mean() - mean) < 3 * se + 3 * sd / math.sqrt(N), (name, x.mean(), mean)
        assert 0.75 * sd < x.std() < 1.25 * sd, (name, x.std(), sd)
        assert np.all(x > 0), name
    assert float(jnp.max(p.weight_kg)) <= 70.0
    assert np.all(np.isfinite(np.stack([np.asarray(v, np.float64) for v in p])))


@pytest.mark.slow
def test_population_correlations(populations):
    p = populations["abu"]
    c = lambda a, b: np.corrcoef(np.asarray(a), np.asarray(b))[0, 1]
    assert c(p.weight_kg, p.height_m) > 0.4
    assert c(p.moment_sagittal_Nm, p.weight_kg) > 0.3
    assert c(p.rom_frontal_deg, p.rom_sagittal_deg) > 0.4


def test_traits_follow_capacity(populations):
    a, m = populations["abu"], populations["mwcu"]
    # less ROM and strength -> more jitter, slower reactions (from the profiles, not the group)
    assert float(jnp.mean(m.jitter)) > 1.3 * float(jnp.mean(a.jitter))
    assert float(jnp.mean(m.reaction_delay)) > float(jnp.mean(a.reaction_delay))
    assert float(jnp.min(a.compliance)) >= 0 and float(jnp.max(a.compliance)) <= 1


@pytest.mark.slow
def test_population_all_is_half_each():
    p = sample_population(jax.random.PRNGKey(3), "all", 11)
    assert p.group.shape == (11,)
    assert int(jnp.sum(p.group == 0)) == 6 and int(jnp.sum(p.group == 1)) == 5
    with pytest.raises(InputError):
        sample_population(jax.random.PRNGKey(3), "elite", 4)


HEADER = "id,group,weight_kg,height_m,rom_frontal_deg,rom_sagittal_deg,rom_transverse_deg,moment_frontal_Nm,moment_sagittal_Nm"


def _write(tmp_path, text, name="riders.csv"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_csv_valid_file_loads(tmp_path):
    text = (HEADER + ",age\n"
            "r01,abu,60.5,1.70,62,58,90,105,112,24\n"
            "r02,mwcu,48,1.55,40,35,60,70,80,30\n")
    path = _write(tmp_path, text)
    ids, p = load_riders_csv(path)
    assert ids == ["r01", "r02"]
    assert isinstance(p, RiderProfile)
    np.testing.assert_allclose(np.asarray(p.weight_kg), [60.5, 48.0])
    np.testing.assert_allclose(np.asarray(p.moment_sagittal_Nm), [112.0, 80.0])
    np.testing.assert_array_equal(np.asarray(p.group), [0, 1])
    # traits are deterministic per id
    ids2, p2 = load_riders_csv(path)
    np.testing.assert_array_equal(np.asarray(p.jitter), np.asarray(p2.jitter))
    # column order does not matter
    cols = HEADER.split(",")
    rev = ",".join(reversed(cols)) + "\n" + ",".join(reversed("r01,abu,60.5,1.70,62,58,90,105,112".split(","))) + "\n"
    _, p3 = load_riders_csv(_write(tmp_path, rev, "rev.csv"))
    assert float(p3.weight_kg[0]) == pytest.approx(60.5)
    assert float(p3.jitter[0]) == pytest.approx(float(p.jitter[0]))


GOOD = "r01,abu,60,1.70,62,58,90,105,112"


@pytest.mark.parametrize("row,column,words", [
    ("r02,abu,,1.70,62,58,90,105,112", "weight_kg", "missing"),
    ("r02,abu,60,tall,62,58,90,105,112", "height_m", "not a number"),
    ("r02,abu,60,1.70,nan,58,90,105,112", "rom_frontal_deg", "finite"),
    ("r02,abu,60,1.70,62,-5,90,105,112", "rom_sagittal_deg", "outside"),
    ("r02,abu,60,1.70,62,58,90,105,9000", "moment_sagittal_Nm", "outside"),
    ("r02,elite,60,1.70,62,58,90,105,112", "group", "unknown group"),
    ("r02,abu,75,1.70,62,58,90,105,112", "weight_kg", "payload"),
    ("r01,abu,60,1.70,62,58,90,105,112", "id", "duplicate"),
    ("r02,abu,60,1.70,62,58,90,105", "moment_sagittal_Nm", "missing"),
])
def test_csv_refuses_bad_values(tmp_path, row, column, words):
    path = _write(tmp_path, HEADER + "\n" + GOOD + "\n" + row + "\n")
    with pytest.raises(InputError) as e:
        load_riders_csv(path)
    assert e.value.source == path
    assert e.value.field == f"row 2, column {column}"
    assert words in e.value.problem
    assert path in str(e.value) and "row 2" in str(e.value)


def test_csv_refuses_missing_column_and_files(tmp_path):
    header = HEADER.replace(",rom_transverse_deg", "")
    path = _write(tmp_path, header + "\nr01,abu,60,1.70,62,58,105,112\n")
    with pytest.raises(InputError) as e:
        load_riders_csv(path)
    assert e.value.field == "column rom_transverse_deg" and "missing column" in e.value.problem
    with pytest.raises(InputError):
        load_riders_csv(str(tmp_path / "nope.csv"))
    with pytest.raises(InputError):
        load_riders_csv(_write(tmp_path, "", "empty.csv"))
    with pytest.raises(InputError):
        load_riders_csv(_write(tmp_path, HEADER + "\n", "header_only.csv"))


def test_rider_body_and_tes_ranges(populations):
    p = populations["mwcu"]
    body = rider_body(p)
    np.testing.assert_allclose(np.asarray(body.mass), np.asarray(p.weight_kg))
    assert body.max_moment.shape == (N, 2)
    np.testing.assert_allclose(np.asarray(body.max_moment[:, 0]), np.asarray(p.moment_sagittal_Nm))
    np.testing.assert_allclose(np.asarray(body.max_moment[:, 1]), np.asarray(p.moment_frontal_Nm))
    for group in GROUPS:
        r = tes_ranges(populations[group])
        for field, name in [("imu_deg", "hri_range_imu"), ("yaw_right_deg", "hri_range_yaw_right"),
                            ("yaw_left_deg", "hri_range_yaw_left"), ("fss_Nm", "hri_range_fss"),
                            ("cmd_fuse", "cmd_fuse")]:
            v = np.asarray(getattr(r, field))
            spec = LIVE_PARAMS[name]
            assert np.all((v >= spec.lo) & (v <= spec.hi)), field
        assert np.all(np.asarray(r.imu_deg) > 0) and np.all(np.asarray(r.yaw_left_deg) > 0)
    # less ROM -> a smaller lean for a full command
    assert float(jnp.mean(tes_ranges(populations["mwcu"]).imu_deg)) < float(jnp.mean(tes_ranges(populations["abu"]).imu_deg))


@pytest.mark.slow
def test_trunk_model_matches_the_physics():
    robot = pytest.importorskip("pure_jax.dynamics.robot")
    from pure_jax.rider import profile as P
    assert P.TORSO_MASS_FRACTION == robot.TORSO_FRACTION
    assert P.TORSO_COM_FRACTION == robot.TORSO_COM
    assert P.TORSO_GYRATION == robot.TORSO_GYR
    assert P.TRUNK_STIFFNESS_RATIO == robot.TRUNK_STIFFNESS_RATIO
    assert P.TRUNK_DAMPING_RATIO == robot.TRUNK_DAMPING_RATIO
    p = sample_population(jax.random.PRNGKey(9), "abu", 3)
    tm = P.trunk_model(p)
    rp = jax.vmap(robot.rider_params)(rider_body(p))
    np.testing.assert_allclose(np.asarray(tm.stiffness), np.asarray(rp.trunk_stiffness), rtol=1e-3)
    np.testing.assert_allclose(np.asarray(tm.damping), np.asarray(rp.trunk_damping), rtol=1e-3)
