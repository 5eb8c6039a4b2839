"""Courses: built-ins and generated ones are valid and passable; the validator; the CLI."""
import json
import os

import numpy as np
import pytest

from pure_jax import cli
from pure_jax.errors import InputError
from pure_jax.world import build_courses
from pure_jax.world.course import (BUILTIN_COURSES, STUDY_COURSES, check_course, generate_course, load_course,
                                   route_clearance, segment_box_distances, stack_courses, to_course)
from pure_jax.world.scan import MAX_RANGE

GENERATED = [(f, s) for f in build_courses.FAMILIES for s in (0, 7)]


@pytest.mark.parametrize("name", BUILTIN_COURSES)
def test_builtin_course_is_passable(name):
    spec = load_course(name)
    assert spec.name == name
    assert not check_course(spec), check_course(spec)
    assert route_clearance(spec)[0] >= 0.30
    np.testing.assert_allclose(spec.start[:2], spec.route[0])
    assert 25 <= spec.n_boxes <= 75
    # boxes are cardboard-box sized
    assert np.all((spec.boxes[:, 2] >= 0.29) & (spec.boxes[:, 2] <= 0.55))
    assert np.all(spec.boxes[:, 3] == 0.30)


def test_study_courses_have_their_widths():
    assert set(STUDY_COURSES.values()) <= set(BUILTIN_COURSES)
    # the narrowest passage (2 x route clearance, route on the centre line): ST 0.80 / 0.70,
    # ZZ narrowings 0.70 / 0.65
    widths = {n: 2 * route_clearance(load_course(n))[0] for n in STUDY_COURSES.values()}
    assert widths["st_wide"] == pytest.approx(0.80, abs=1e-3)
    assert widths["st_narrow"] == pytest.approx(0.70, abs=1e-3)
    assert widths["zz_wide"] == pytest.approx(0.70, abs=1e-3)
    assert widths["zz_narrow"] == pytest.approx(0.65, abs=1e-3)
    for n in STUDY_COURSES.values():
        assert 11.0 <= load_course(n).route_length <= 20.0
    assert load_course("STN").name == "st_narrow"


def test_builtin_files_are_what_the_builder_makes(tmp_path):
    build_courses.main([str(tmp_path)])
    for name in BUILTIN_COURSES:
        with open(tmp_path / f"{name}.yaml") as a, open(os.path.join(os.path.dirname(build_courses.__file__),
                                                                     "courses", f"{name}.yaml")) as b:
            assert a.read() == b.read(), f"{name}.yaml is stale: run python -m pure_jax.world.build_courses"


@pytest.mark.parametrize("family,seed", GENERATED)
def test_generated_course_is_valid(family, seed):
    spec = generate_course(seed, family)
    assert not check_course(spec), check_course(spec)
    assert route_clearance(spec)[0] >= 0.30
    assert 5 <= spec.n_boxes <= 120
    again = generate_course(seed, family)
    np.testing.assert_array_equal(spec.boxes, again.boxes)
    np.testing.assert_array_equal(spec.route, again.route)


def test_generated_courses_differ_and_unknown_family():
    a, b = generate_course(1, "st"), generate_course(2, "st")
    assert a.boxes.shape != b.boxes.shape or not np.allclose(a.boxes, b.boxes)
    with pytest.raises(ValueError):
        generate_course(0, "maze")


def test_segment_box_distance_exact():
    box = np.array([[0.0, 0.0, 2.0, 1.0, 0.0]])
    assert segment_box_distances(np.array([-3.0, 2.0]), np.array([3.0, 2.0]), box)[0] == pytest.approx(1.5)
    assert segment_box_distances(np.array([-3.0, 0.0]), np.array([3.0, 0.0]), box)[0] == 0.0      # through it
    assert segment_box_distances(np.array([2.0, 2.0]), np.array([3.0, 3.0]), box)[0] == pytest.approx(
        np.hypot(1.0, 1.5))                                                                        # corner
    rot = np.array([[0.0, 0.0, 2.0, 1.0, np.pi / 2]])
    assert segment_box_distances(np.array([-3.0, 0.0]), np.array([-2.0, 0.0]), rot)[0] == pytest.approx(1.5)


def test_to_course_and_stack_pad():
    a, b = load_course("training"), load_course("zz_wide")
    c = to_course(a, 80, 6)
    assert c.box_center.shape == (80, 2) and c.route.shape == (6, 2)
    assert int(c.box_mask.sum()) == a.n_boxes and int(c.route_len) == len(a.route)
    np.testing.assert_allclose(np.asarray(c.route[-1]), a.route[-1])             # padding repeats the last point
    np.testing.assert_allclose(np.asarray(c.box_half[: a.n_boxes]), a.boxes[:, 2:4] / 2, rtol=1e-6)
    s = stack_courses([a, b])
    assert s.box_center.shape == (2, max(a.n_boxes, b.n_boxes), 2)
    assert s.route.shape == (2, max(len(a.route), len(b.route)), 2)
    assert s.route_len.tolist() == [len(a.route), len(b.route)]
    assert stack_courses([a, b], n_boxes=100, n_route=10).box_mask.shape == (2, 100)


GOOD = """name: t
boxes:
  - {center: [1.0, 1.0], size: [0.4, 0.3], yaw: 0.0}
  - {center: [2.0, 1.0], size: [0.4, 0.3]}
start: [0.0, 0.0, 0.0]
finish: [[3.0, -1.0], [3.0, 1.0]]
route: [[0.0, 0.0], [4.0, 0.0]]
"""

BAD = [
    ("boxes: [\n  - {center: [1, 1]", "", "not valid YAML"),
    ("- 1\n- 2\n", "", "mapping"),
    ("just text\n", "", "mapping"),
    (GOOD.replace("route: [[0.0, 0.0], [4.0, 0.0]]\n", ""), "route", "missing"),
    (GOOD.replace("start: [0.0, 0.0, 0.0]", "start: [0.0, 0.0]"), "start", "3 numbers"),
    (GOOD.replace("start: [0.0, 0.0, 0.0]", "start: [0.0, zero, 0.0]"), "start[1]", "number"),
    (GOOD.replace("start: [0.0, 0.0, 0.0]", "start: [0.0, .nan, 0.0]"), "start[1]", "finite"),
    (GOOD.replace("start: [0.0, 0.0, 0.0]", "start: [1.05, 1.0, 0.0]"), "start", "inside boxes[0]"),
    (GOOD.replace("size: [0.4, 0.3]}", "size: [0.4, 0.0]}"), "boxes[1].size", "positive"),
    (GOOD.replace("size: [0.4, 0.3]}", "size: [0.4, -0.3]}"), "boxes[1].size", "positive"),
    (GOOD.replace("size: [0.4, 0.3]}", "size: [0.4, 0.3, 1.0]}"), "boxes[1].size", "2 numbers"),
    (GOOD.replace("{center: [2.0, 1.0], size: [0.4, 0.3]}", "{center: [2.0, 1.0]}"), "boxes[1].size", "missing"),
    (GOOD.replace("yaw: 0.0}", "yaw: .inf}"), "boxes[0].yaw", "finite"),
    (GOOD.replace("yaw: 0.0}", "yaw: [0]}"), "boxes[0].yaw", "number"),
    (GOOD.replace("center: [1.0, 1.0]", "center: [1.0, true]"), "boxes[0].center[1]", "number"),
    (GOOD.replace("  - {center: [2.0, 1.0], size: [0.4, 0.3]}", "  - 5"), "boxes[1]", "mapping"),
    (GOOD.replace("boxes:\n", "boxes: 7\n").replace("  - {center: [1.0, 1.0], size: [0.4, 0.3], yaw: 0.0}\n", "")
     .replace("  - {center: [2.0, 1.0], size: [0.4, 0.3]}\n", ""), "boxes", "list"),
    (GOOD.replace("route: [[0.0, 0.0], [4.0, 0.0]]", "route: [[0.0, 0.0]]"), "route", "at least 2"),
    (GOOD.replace("route: [[0.0, 0.0], [4.0, 0.0]]", "route: [[1.0, 0.0], [1.0, 0.0]]"), "route", "zero length"),
    (GOOD.replace("route: [[0.0, 0.0], [4.0, 0.0]]", "route: [[0.0, 0.0], [4.0]]"), "route[1]", "2 numbers"),
    (GOOD.replace("finish: [[3.0, -1.0], [3.0, 1.0]]", "finish: [[3.0, 1.0], [3.0, 1.0]]"), "finish", "degenerate"),
    (GOOD.replace("finish: [[3.0, -1.0], [3.0, 1.0]]", "finish: [[3.0, 1.0], [3.0, 1.0], [4, 4]]"), "finish", "2 points"),
    (GOOD.replace("finish: [[3.0, -1.0], [3.0, 1.0]]", "finish: 3"), "finish", "list"),
]


def test_good_course_loads(tmp_path):
    p = tmp_path / "good.yaml"
    p.write_text(GOOD)
    spec = load_course(str(p))
    assert spec.n_boxes == 2 and spec.boxes[1, 4] == 0.0 and spec.source == str(p)


@pytest.mark.parametrize("text,field,problem", BAD, ids=[f"{i}:{b[1] or 'file'}" for i, b in enumerate(BAD)])
def test_validator_refuses(tmp_path, text, field, problem):
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    with pytest.raises(InputError) as e:
        load_course(str(p))
    assert e.value.source == str(p)
    assert e.value.field == field
    assert problem in e.value.problem
    assert "\n" not in str(e.value)


def test_missing_file():
    with pytest.raises(InputError) as e:
        load_course("/nonexistent/course.yaml")
    assert "no such course file" in str(e.value)


def test_cli_scan(tmp_path):
    out = tmp_path / "scan.json"
    assert cli.main(["scan", "--course", "st_wide", "--pose", "0", "0", "0", "--beams", "90", "--json", str(out)]) == 0
    d = json.loads(out.read_text())
    assert d["angle_min"] == pytest.approx(-np.pi) and d["angle_increment"] == pytest.approx(2 * np.pi / 90)
    r = np.array(d["ranges"])
    assert r.shape == (90,) and np.all((r > 0) & (r <= MAX_RANGE))
    assert r[67] == pytest.approx(0.4 / np.sin(np.radians(88)), abs=1e-5)   # beam 67 at +88 deg: the left wall
    assert r[0] == MAX_RANGE                             # straight back out of the open start


def test_cli_courses_plot(tmp_path, capsys):
    out = tmp_path / "c.png"
    assert cli.main(["courses", "--plot", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = capsys.readouterr().out
    for name in BUILTIN_COURSES:
        assert name in text
    out2 = tmp_path / "one.png"
    assert cli.main(["courses", "--course", "zz_narrow", "--plot", str(out2)]) == 0 and out2.exists()


def test_cli_bad_course_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(BAD[8][0])
    out = tmp_path / "scan.json"
    assert cli.main(["scan", "--course", str(bad), "--pose", "0", "0", "0", "--json", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and str(bad) in err and "boxes[1].size" in err
    assert not out.exists()
    png = tmp_path / "c.png"
    assert cli.main(["courses", "--course", str(bad), "--plot", str(png)]) == 2
    assert not png.exists()
    assert cli.main(["scan", "--course", "st_wide", "--pose", "0", "0", "0", "--beams", "0", "--json", str(out)]) == 2
    assert not out.exists()
    assert [f for f in os.listdir(tmp_path) if f.startswith(".")] == []   # no temporary files left
