"""The node's parameter table and its files (onboard.md, formats.md)."""
import json
import os

import pytest
import yaml

from pure_jax import params
from pure_jax.errors import InputError


def test_defaults_and_ranges_are_the_nodes():
    # Values copied by hand from onboard.md's table.
    d = params.defaults()
    assert d["eta"] == 5.0 and d["zeta"] == 1.0 and d["epsilon"] == 0.96
    assert d["FB_coef"] == 0.25 and d["LR_coef"] == 1.0 and d["max_speed"] == 1.0
    assert params.LIVE_PARAMS["hri_range_fss"][1:3] == (40.0, 100.0)
    assert params.LIVE_PARAMS["max_speed"][1:3] == (0.4, 1.2)
    assert len(params.LIVE_PARAMS) == 17
    cp = params.controller_params({"eta": 3.0})
    assert cp.eta == 3.0 and cp.zeta == 1.0 and cp.dist_thre_upper == 2.0 and cp.dist_thre_padding == 0.2


def test_subset_file_takes_defaults(tmp_path):
    p = tmp_path / "p.yaml"
    p.write_text("# comment\neta: 3.5\nzeta: 2\n")
    v = params.load_params(p)
    assert v["eta"] == 3.5 and v["zeta"] == 2.0 and v["epsilon"] == 0.96


@pytest.mark.parametrize("text, field, words", [
    ("etaa: 1.0\n", "etaa", "unknown parameter"),
    ("eta: 11\n", "eta", "outside the node's range [0, 10]"),
    ("epsilon: -0.1\n", "epsilon", "outside"),
    ("zeta: fast\n", "zeta", "expected a number"),
    ("zeta: true\n", "zeta", "expected a number"),
    ("eta: .nan\n", "eta", "outside"),
    ("- 1\n- 2\n", "", "expected a mapping"),
    ("eta: [1\n", "line", "not valid YAML"),
])
def test_bad_files_are_refused_with_file_and_field(tmp_path, text, field, words):
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    with pytest.raises(InputError) as e:
        params.load_params(p)
    msg = str(e.value)
    assert str(p) in msg and words in msg and field in msg and "\n" not in msg


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        params.load_params(tmp_path / "nope.yaml")


def test_written_file_round_trips_and_has_provenance(tmp_path):
    values = {"eta": 3.71, "zeta": 1.84, "epsilon": 0.88, "FB_coef": 0.31, "LR_coef": 0.92}
    y, j = params.write_params(tmp_path / "mwcu.yaml", values, provenance={"group": "mwcu", "seed": 0},
                               header_lines=["pure-jax tuned parameters · group mwcu"])
    text = open(y).read()
    assert text.startswith("# pure-jax tuned parameters")
    loaded = yaml.safe_load(text)
    assert loaded == values  # only the names given, exactly the values
    assert params.load_params(y)["eta"] == 3.71
    prov = json.load(open(j))
    assert prov["group"] == "mwcu" and prov["parameters"]["zeta"] == 1.84


def test_out_of_range_values_are_never_written(tmp_path):
    with pytest.raises(InputError):
        params.write_params(tmp_path / "x.yaml", {"eta": 10.5})
    assert os.listdir(tmp_path) == []
