"""The tuning job's training, validation and test sets share no rider, course or noise key:
checked on the actual rider trait vectors, course geometry and trial keys."""
import jax
import numpy as np
import pytest

from optimise import sets, tune
from pure_jax import sim
from pure_jax.errors import InputError
from pure_jax.rider import profile as rider_profile


@pytest.fixture(scope="module")
def job():
    return tune.group_sets(tune.TuneConfig.quick(), "all", seed=0)


def _rider_rows(profiles):
    fields = [np.asarray(getattr(profiles, f), np.float64) for f in rider_profile.RiderProfile._fields]
    return {tuple(np.round(row, 6)) for row in np.stack(fields, -1)}


def _course_rows(specs):
    return {np.asarray(s.boxes, np.float64).round(6).tobytes() for s in specs}


def _keys(s):
    return {tuple(np.asarray(jax.random.key_data(k)).ravel()) for k in s.keys(s.table(sim.MODE_SC))}


def test_sets_share_no_rider_course_or_noise_key(job):
    names = (sets.TRAIN, sets.VALIDATION, sets.TEST)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            assert not _rider_rows(job[a].profiles) & _rider_rows(job[b].profiles), (a, b)
            assert not _course_rows(job[a].specs) & _course_rows(job[b].specs), (a, b)
            assert not _keys(job[a]) & _keys(job[b]), (a, b)
    # every trial of a set has its own key
    for s in job.values():
        assert len(_keys(s)) == s.size


def test_test_courses_are_the_study_and_families_training_never_uses(job):
    test = job[sets.TEST]
    assert [s.name for s in test.specs[:4]] == ["st_wide", "st_narrow", "zz_wide", "zz_narrow"]
    assert set(test.blocks[4:]) <= set(sets.TEST_FAMILIES)
    for name in (sets.TRAIN, sets.VALIDATION):
        assert set(job[name].blocks) <= set(sets.TRAIN_FAMILIES)
        assert not {s.name for s in job[name].specs} & {s.name for s in test.specs}


def test_noise_does_not_depend_on_the_parameters_or_the_mode(job):
    """Common random numbers: the key of a trial is a function of (seed, stream, rider, course,
    trial) alone, so a no-shared-control table and a shared-control table get the same keys."""
    s = job[sets.VALIDATION]
    a = s.keys(s.table(sim.MODE_SC))
    b = s.keys(s.table(sim.MODE_NO_SC))
    assert np.array_equal(np.asarray(jax.random.key_data(a)), np.asarray(jax.random.key_data(b)))


def test_the_default_job_meets_the_sizes():
    cfg = tune.TuneConfig()
    job = tune.group_sets(cfg, "abu", seed=0)
    assert job[sets.VALIDATION].n_riders >= 100 and job[sets.TEST].n_riders >= 100
    assert job[sets.VALIDATION].size >= 1000 and job[sets.TEST].size >= 2000
    assert cfg.riders_per_step * cfg.courses_per_step >= 128


def test_a_rider_file_is_split_into_disjoint_folds():
    ids = tuple(f"r{i}" for i in range(7))
    profiles = rider_profile.sample_population(jax.random.key(3), "abu", 7)
    folds = sets.split_riders(ids, profiles, seed=0, source="r.csv")
    got = [set(f[0]) for f in folds]
    assert set().union(*got) == set(ids) and sum(len(g) for g in got) == 7
    assert all(len(g) >= 2 for g in got)
    with pytest.raises(InputError, match="cannot be split into 3 folds"):
        sets.split_riders(ids[:5], profiles, seed=0, source="r.csv")
