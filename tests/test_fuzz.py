"""Bad input, fuzzed (hypothesis): every loader either returns what it reads or refuses with
:class:`pure_jax.errors.InputError` (one line naming the file, the field and the problem),
never another exception; and the onboard controller never emits a non-finite number, whatever
the scan holds, in any mode, with any parameters inside the node's ranges.

The loaders: course YAML (``world.course.parse_course`` / ``load_course``), rider CSV
(``rider.profile.load_riders_csv``), parameter YAML (``params.load_params``), controller log
NPZ (``papf.replay.load_log``), rider calibration YAML (``rider.calibration.load``). Each property starts from a valid file and breaks one part of
it, or feeds text or bytes that are not a file of the kind at all.
"""
from __future__ import annotations

import io
import math
import os
import tempfile
import zipfile

import jax
import jax.numpy as jnp
import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings, strategies as st
from hypothesis.extra import numpy as hnp

from pure_jax import params as P
from pure_jax.errors import InputError
from pure_jax.papf import init_state, tick
from pure_jax.papf.replay import LOG_ARRAYS, load_log
from pure_jax.rider import profile as rider_profile
from pure_jax.world import course as world_course

FUZZ = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])

# ------------------------------------------------------------------ helpers


def _file(data: bytes | str, suffix: str) -> str:
    """A temporary file holding ``data`` (removed by the caller)."""
    fd, path = tempfile.mkstemp(suffix=suffix)
    with os.fdopen(fd, "wb") as f:
        f.write(data.encode("utf-8") if isinstance(data, str) else data)
    return path


def _reads_or_refuses(load, data: bytes | str, suffix: str):
    """``load(path)`` of a file holding ``data``: its result, or None where it refused with an
    InputError whose message is one line naming the file. Any other exception fails the test."""
    path = _file(data, suffix)
    try:
        return load(path)
    except InputError as e:
        msg = str(e)
        assert "\n" not in msg, msg
        assert msg.startswith(path + ": "), msg
        assert e.problem, msg
        return None
    finally:
        os.unlink(path)


#: any value a YAML document can hold: nulls, bools, numbers of every size (NaN, inf, integers
#: past float range), text, and lists and mappings of them
yaml_scalars = (st.none() | st.booleans() | st.integers(min_value=-10**400, max_value=10**400)
                | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=12))
yaml_values = st.recursive(yaml_scalars, lambda kids: st.lists(kids, max_size=4)
                           | st.dictionaries(st.text(max_size=8), kids, max_size=4), max_leaves=12)


def _dump(doc) -> str:
    return yaml.safe_dump(doc, allow_unicode=True, sort_keys=False)


# ------------------------------------------------------------------ course YAML

VALID_COURSE = {
    "name": "fuzz",
    "boxes": [{"center": [1.2, 0.45], "size": [0.4, 0.3], "yaw": 0.0},
              {"center": [2.5, -0.6], "size": [0.4, 0.3], "yaw": 0.3}],
    "start": [0.0, 0.0, 0.0],
    "finish": [[6.0, -1.0], [6.0, 1.0]],
    "route": [[0.0, 0.0], [2.0, 0.0], [3.0, 1.2], [6.0, 1.2]],
}

#: where in a course document a value can be replaced: a top-level key, a box's field, a
#: number inside a vector
COURSE_PLACES = ([(k,) for k in VALID_COURSE] + [("boxes", i, k) for i in range(2) for k in ("center", "size", "yaw")]
                 + [("boxes", 0, "center", 0), ("boxes", 1, "size", 1), ("start", 2), ("finish", 1),
                    ("finish", 0, 1), ("route", 0), ("route", 3, 0), ("boxes", 1)])


def _replaced(doc, place, value):
    import copy
    doc = copy.deepcopy(doc)
    node = doc
    for key in place[:-1]:
        node = node[key]
    node[place[-1]] = value
    return doc


def _check_spec(spec):
    """What a course the loader accepted holds: finite numbers of the documented shapes."""
    assert spec.boxes.ndim == 2 and spec.boxes.shape[1] == 5 and np.all(spec.boxes[:, 2:4] > 0)
    assert spec.start.shape == (3,) and spec.finish.shape == (2, 2) and spec.route.shape[1] == 2
    for a in (spec.boxes, spec.start, spec.finish, spec.route):
        assert np.all(np.isfinite(a))


def test_the_valid_course_loads():
    spec = _reads_or_refuses(world_course.load_course, _dump(VALID_COURSE), ".yaml")
    assert spec is not None and spec.n_boxes == 2 and spec.name == "fuzz"


@FUZZ
@given(place=st.sampled_from(COURSE_PLACES), value=yaml_values)
def test_a_course_with_one_part_replaced_loads_or_is_refused(place, value):
    doc = _replaced(VALID_COURSE, place, value)
    spec = _reads_or_refuses(world_course.load_course, _dump(doc), ".yaml")
    if spec is not None:
        _check_spec(spec)
    # parse_course of the document itself (no YAML between) behaves alike
    try:
        _check_spec(world_course.parse_course(doc, source="doc"))
    except InputError as e:
        assert str(e).startswith("doc")


@FUZZ
@given(drop=st.sets(st.sampled_from(list(VALID_COURSE)), min_size=1), extra=st.dictionaries(st.text(max_size=6), yaml_values, max_size=3))
def test_a_course_with_keys_missing_is_refused_naming_one(drop, extra):
    doc = {k: v for k, v in VALID_COURSE.items() if k not in drop}
    doc.update({k: v for k, v in extra.items() if k not in VALID_COURSE})
    path = _file(_dump(doc), ".yaml")
    try:
        if drop == {"name"}:
            world_course.load_course(path)   # the name is optional
        else:
            with pytest.raises(InputError, match="missing"):
                world_course.load_course(path)
    finally:
        os.unlink(path)


@FUZZ
@given(text=st.text(max_size=200))
def test_any_text_as_a_course_loads_or_is_refused(text):
    spec = _reads_or_refuses(world_course.load_course, text, ".yaml")
    if spec is not None:
        _check_spec(spec)


@FUZZ
@given(data=st.binary(max_size=200))
def test_any_bytes_as_a_course_are_refused_or_load(data):
    _reads_or_refuses(world_course.load_course, data, ".yaml")


# ------------------------------------------------------------------ rider CSV

HEADER = ",".join(rider_profile.CSV_COLUMNS)
VALID_ROW = ["r01", "abu", "70.0", "1.75", "30", "30", "40", "120", "150"]
assert len(VALID_ROW) == len(rider_profile.CSV_COLUMNS)

#: cells: numbers in and out of range, NaN, inf, text, empty, quotes and separators
csv_cells = (st.sampled_from(["", " ", "nan", "inf", "-inf", "1e400", "abu", "mwcu", "ABU", "x", '"', ",", "0", "-1",
                              "71", "70", "1e-400", "\t"])
             | st.floats(allow_nan=True, allow_infinity=True).map(repr)
             | st.text(alphabet="0123456789.e-+, \"abnuf\n", max_size=8))


def _load_riders(path):
    ids, prof = rider_profile.load_riders_csv(path)
    assert len(ids) == len(set(ids)) >= 1
    assert np.all(np.isfinite(np.asarray(prof.weight_kg))) and np.all(np.asarray(prof.weight_kg) <= 70.0)
    return ids


def test_the_valid_rider_file_loads():
    assert _reads_or_refuses(_load_riders, HEADER + "\n" + ",".join(VALID_ROW) + "\n", ".csv") == ["r01"]


@FUZZ
@given(rows=st.lists(st.tuples(st.integers(0, len(VALID_ROW) - 1), csv_cells), min_size=1, max_size=3),
       copies=st.integers(1, 3))
def test_a_rider_file_with_cells_replaced_loads_or_is_refused(rows, copies):
    lines = [HEADER]
    for r, (col, cell) in enumerate(rows * copies):
        row = list(VALID_ROW)
        row[0] = f"r{r}"
        row[col] = cell
        lines.append(",".join(row))
    _reads_or_refuses(_load_riders, "\n".join(lines) + "\n", ".csv")


@FUZZ
@given(header=st.permutations(list(rider_profile.CSV_COLUMNS)), drop=st.integers(-1, len(VALID_ROW) - 1),
       cut=st.integers(0, len(VALID_ROW)))
def test_a_rider_file_with_columns_moved_dropped_or_cut_loads_or_is_refused(header, drop, cut):
    cols = [c for i, c in enumerate(header) if i != drop]
    row = [VALID_ROW[rider_profile.CSV_COLUMNS.index(c)] for c in cols][:cut]
    ids = _reads_or_refuses(_load_riders, ",".join(cols) + "\n" + ",".join(row) + "\n", ".csv")
    if drop >= 0 or cut < len(cols):
        assert ids is None


@FUZZ
@given(data=st.binary(max_size=200) | st.text(max_size=200))
def test_any_bytes_or_text_as_a_rider_file_are_refused_or_load(data):
    _reads_or_refuses(_load_riders, data, ".csv")


# ------------------------------------------------------------------ parameter YAML


def _load_params(path):
    values = P.load_params(path)
    assert set(values) == set(P.LIVE_PARAMS)
    for name, v in values.items():
        assert P.LIVE_PARAMS[name].lo <= v <= P.LIVE_PARAMS[name].hi
    return values


@FUZZ
@given(doc=st.dictionaries(st.sampled_from(list(P.LIVE_PARAMS)) | st.text(max_size=8), yaml_values | st.floats(-20, 120),
                           max_size=6))
def test_a_parameter_file_loads_within_range_or_is_refused(doc):
    _reads_or_refuses(_load_params, _dump(doc), ".yaml")


@FUZZ
@given(doc=yaml_values)
def test_any_yaml_document_as_a_parameter_file_loads_or_is_refused(doc):
    _reads_or_refuses(_load_params, _dump(doc), ".yaml")


@FUZZ
@given(data=st.binary(max_size=200) | st.text(max_size=200))
def test_any_bytes_or_text_as_a_parameter_file_are_refused_or_load(data):
    _reads_or_refuses(_load_params, data, ".yaml")


# ------------------------------------------------------------------ rider calibration YAML

def _load_calibration(path):
    from pure_jax.rider import calibration
    f = calibration.load(path)
    for name, c in calibration.CONSTANTS.items():
        assert c.lo <= getattr(f.values, name) <= c.hi
    assert f.covariance.shape == (len(f.fitted),) * 2 and np.all(np.isfinite(f.covariance))
    return f


def _valid_calibration() -> dict:
    from pure_jax.rider import calibration
    with open(calibration.SHIPPED, encoding="utf-8") as fh:
        return yaml.safe_load(fh)


CALIBRATION_PLACES = [("format",), ("constants",), ("fitted",), ("covariance",), ("constants", "room_time"),
                      ("constants", "room_time", "value"), ("constants", "torso_wn_min", "value"),
                      ("fitted", 0), ("covariance", 0), ("covariance", 1, 1)]


@FUZZ
@given(place=st.sampled_from(CALIBRATION_PLACES), value=yaml_values | st.floats(-2, 8))
def test_a_calibration_with_one_part_replaced_loads_or_is_refused(place, value):
    _reads_or_refuses(_load_calibration, _dump(_replaced(_valid_calibration(), place, value)), ".yaml")


@FUZZ
@given(data=st.binary(max_size=200) | st.text(max_size=200) | yaml_values.map(_dump))
def test_any_bytes_or_text_as_a_calibration_are_refused_or_load(data):
    _reads_or_refuses(_load_calibration, data, ".yaml")


# ------------------------------------------------------------------ controller log NPZ

T_TICKS, N_BEAMS = 5, 8


def _valid_log() -> dict:
    return {"ranges": np.full((T_TICKS, N_BEAMS), 2.0), "angle_min": np.float64(-math.pi),
            "angle_increment": np.float64(2 * math.pi / N_BEAMS), "usr_cmd": np.zeros((T_TICKS, 3)),
            "odom_vel": np.zeros((T_TICKS, 2))}


def _npz_bytes(arrays: dict, compressed: bool) -> bytes:
    buf = io.BytesIO()
    (np.savez_compressed if compressed else np.savez)(buf, **arrays)
    return buf.getvalue()


def _load_log(path):
    out = load_log(path)
    T = out["ranges"].shape[0]
    assert out["ranges"].ndim == 2 and out["usr_cmd"].shape == (T, 3) and out["odom_vel"].shape == (T, 2)
    assert np.isfinite(out["angle_min"]) and np.isfinite(out["angle_increment"])
    return out


def test_the_valid_log_loads():
    assert _reads_or_refuses(_load_log, _npz_bytes(_valid_log(), False), ".npz") is not None


log_arrays = (hnp.arrays(st.sampled_from([np.float64, np.float32, np.int32, np.uint8, np.bool_, np.complex64, "U3"]),
                         hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=6),
                         elements=None)
              | st.just(np.zeros(0)))


@FUZZ
@given(name=st.sampled_from(LOG_ARRAYS), value=log_arrays | st.none(), compressed=st.booleans())
def test_a_log_with_one_array_replaced_or_missing_loads_or_is_refused(name, value, compressed):
    arrays = _valid_log()
    if value is None:
        del arrays[name]
    else:
        arrays[name] = value
    out = _reads_or_refuses(_load_log, _npz_bytes(arrays, compressed), ".npz")
    if value is None:
        assert out is None


@FUZZ
@given(cuts=st.lists(st.tuples(st.integers(0, 10**6), st.integers(0, 255)), min_size=1, max_size=6),
       truncate=st.none() | st.integers(0, 10**6), compressed=st.booleans())
def test_a_log_with_bytes_flipped_or_cut_is_refused_or_loads(cuts, truncate, compressed):
    data = bytearray(_npz_bytes(_valid_log(), compressed))
    for at, byte in cuts:
        data[at % len(data)] = byte
    if truncate is not None:
        data = data[: truncate % (len(data) + 1)]
    _reads_or_refuses(_load_log, bytes(data), ".npz")


@FUZZ
@given(data=st.binary(max_size=300))
def test_any_bytes_as_a_log_are_refused(data):
    # a zip archive without the log's arrays is refused too
    if data[:2] != b"PK":
        assert _reads_or_refuses(_load_log, data, ".npz") is None


def test_a_zip_of_other_files_and_a_lone_npy_are_refused():
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        z.writestr("ranges.npy", b"not an array")
    assert _reads_or_refuses(_load_log, buf.getvalue(), ".npz") is None
    buf = io.BytesIO()
    np.save(buf, np.zeros(3))
    assert _reads_or_refuses(_load_log, buf.getvalue(), ".npz") is None


# ------------------------------------------------------------------ the controller never emits NaN

N_SCAN = 360
_ANGLES = jnp.asarray(-math.pi + np.arange(N_SCAN) * (2 * math.pi / N_SCAN), jnp.float32)


@jax.jit
def _two_ticks(params, ranges, usr, odom, mode, override, temperature):
    """Two ticks from the start-up state on the same scan (the second reads the first's memory)."""
    state, out1 = tick(params, init_state(), ranges, _ANGLES, usr, odom, mode, override, temperature)
    state, out2 = tick(params, state, ranges, _ANGLES, usr, odom, mode, override, temperature)
    return state, out1, out2


#: a beam: any float32 (NaN, +-inf, negative, 0, tiny, huge), or a range near the robot
beam = (st.floats(width=32, allow_nan=True, allow_infinity=True)
        | st.floats(0.0, 3.0, width=32) | st.sampled_from([0.0, -0.0, math.nan, math.inf, -math.inf, 1e-30, 0.2, 7.0]))


@st.composite
def scans(draw):
    """360 beams: a few runs of one drawn value each (walls, gaps, dropouts), then single beams."""
    ranges = np.full(N_SCAN, draw(beam), np.float32)
    for _ in range(draw(st.integers(0, 4))):
        a = draw(st.integers(0, N_SCAN - 1))
        ranges[a: a + draw(st.integers(1, 90))] = draw(beam)
    for _ in range(draw(st.integers(0, 8))):
        ranges[draw(st.integers(0, N_SCAN - 1))] = draw(beam)
    return ranges


params_in_range = st.fixed_dictionaries({name: st.floats(spec.lo, spec.hi) | st.sampled_from([spec.lo, spec.hi])
                                         for name, spec in P.LIVE_PARAMS.items()})
commands = st.floats(-30.0, 30.0, width=32)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(ranges=scans(), values=params_in_range, usr=st.tuples(commands, commands, commands),
       odom=st.tuples(st.floats(-3.0, 3.0, width=32), st.floats(-3.0, 3.0, width=32)),
       mode=st.integers(0, 3), override=st.booleans(), temperature=st.sampled_from([0.0, 0.0, 0.02, 0.3]))
def test_the_controller_never_emits_a_non_finite_number(ranges, values, usr, odom, mode, override, temperature):
    params = P.controller_params(values)
    state, *outs = jax.device_get(_two_ticks(params, jnp.asarray(ranges), jnp.asarray(usr, jnp.float32),
                                             jnp.asarray(odom, jnp.float32), jnp.int32(mode), jnp.bool_(override),
                                             jnp.float32(temperature)))
    assert np.all(np.isfinite(state.old)), state
    for out in outs:
        for field, x in out._asdict().items():
            assert np.all(np.isfinite(x)), (field, x)
