"""`pure-jax evaluate`: the per-trial CSV, and --compare's paired figures on the same trials."""
import csv
import io
import json

import numpy as np
import pytest

from optimise import evaluate, trials
from pure_jax import sim
from pure_jax.cli import main as cli
from pure_jax.world import course as world_course


def test_trials_csv_has_one_row_per_trial_with_the_formats_columns():
    table = trials.trial_table(2, 1, 2, (sim.MODE_NO_SC, sim.MODE_SC))
    n = len(table.rider)
    res = {k: np.arange(n, dtype=float) for k in ("Ci", "Ct", "Cm", "Tc", "failures", "intrusiveness")}
    res.update(completed=np.ones(n), fell=np.zeros(n), diverged=np.r_[np.zeros(n - 1), 1.0])
    spec = world_course.load_course("st_narrow")
    text = evaluate.trials_csv([(res, table, "tuned.yaml", ["a", "b"], ["abu", "mwcu"], [spec])])
    rows = list(csv.DictReader(io.StringIO(text)))
    assert tuple(rows[0]) == evaluate.CSV_COLUMNS and len(rows) == n
    by = {(r["rider"], r["trial"], r["mode"]): r for r in rows}
    r = by[("b", "1", "sc")]
    assert r["group"] == "mwcu" and r["course"] == "st_narrow" and r["params"] == "tuned.yaml"
    assert r["diverged"] == "1" and by[("a", "0", "no_sc")]["params"] == "none"


@pytest.mark.slow
def test_compare_pairs_two_files_on_the_same_trials(tmp_path):
    """Comparing a file with itself: every paired change is exactly zero (the same riders,
    courses and noise), and the per-trial CSV lists the three sets of trials."""
    p = tmp_path / "p.yaml"
    p.write_text("eta: 6.0\n")
    out, rows = tmp_path / "e.json", tmp_path / "e.csv"
    assert cli(["evaluate", "--compare", str(p), str(p), "--course", "zz_wide", "--group", "abu", "--riders", "3",
                "--trials", "1", "--seed", "2", "--json", str(out), "--trials-csv", str(rows)]) == 0
    d = json.loads(out.read_text())
    ch = d["paired"]["pooled"]["vs_a"]["b"]["Ci"]["change"]
    assert ch["mean"] == 0.0 and ch["low"] == 0.0 and ch["high"] == 0.0 and ch["n_riders"] == 3
    assert d["a"]["intervals"]["Ci"]["n_trials"] == 3
    assert len(rows.read_text().strip().splitlines()) == 1 + 3 * 3
