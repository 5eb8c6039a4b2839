"""pure_jax.bench.tune_job's measurement: the child's own peak memory, wall time and exit status.

The numbers are set by the children themselves (an array of known size, a known sleep, a
known exit status), not read back from the code under test. The tuning job itself is
measured by ``pure-jax bench`` (minutes), not here.
"""
import sys

import numpy as np

from pure_jax.bench.tune_job import run_measured

MB = 1_000_000


def _child(code: str) -> list[str]:
    return [sys.executable, "-c", code]


def test_peak_is_the_childs_own_memory_not_its_parents():
    # The parent holds 400 MB while its children run: the kernel's ru_maxrss of a child
    # would include them (it keeps the high-water mark of the memory before exec).
    held = np.ones(400 * MB // 8)
    small = run_measured(_child("import time; time.sleep(0.3)"))
    big = run_measured(_child("import numpy as np, time; a = np.ones(300 * 10**6 // 8); time.sleep(0.3)"))
    assert held.sum() == 400 * MB // 8
    assert small["returncode"] == 0 and big["returncode"] == 0
    assert small["peak_rss_bytes"] < 100 * MB            # a bare interpreter: about 10 MB
    # 300 MB of float64 ones, every page written, plus the interpreter and numpy
    assert 300 * MB <= big["peak_rss_bytes"] < 300 * MB + 150 * MB


def test_exit_status_and_wall_time_are_the_childs():
    r = run_measured(_child("import sys, time; time.sleep(0.5); sys.exit(3)"))
    assert r["returncode"] == 3
    assert 0.5 <= r["wall_s"] < 10.0
